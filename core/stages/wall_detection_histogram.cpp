// Walls without random draws: the directions the vertical surfaces face, from
// a histogram of their normals' angles, and along each direction the offsets
// where its points pile up, from a histogram of their positions. A small
// change of the input (a scan moved, turned, sampled anew) moves the peaks a
// little instead of drawing other hypotheses, as RANSAC's index-based samples
// do (the walls of a real scan moved 30 m changed with PCL's loop).
// Written by hand: neither PCL nor CGAL has a deterministic detector of
// vertical planes (Hough transforms in PCL are for 2-D lines in images).
#include <algorithm>
#include <cmath>

#include "wall_detection.h"

namespace holo {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kAngleBins = 180;  // 1 deg bins over the half circle (a wall faces either way)

double angle_of(const Vec3& n) {  // [0, pi): the horizontal normal's direction, either way
  double a = std::atan2(double(n.z()), double(n.x()));
  if (a < 0) a += kPi;
  return a >= kPi ? a - kPi : a;
}

// The directions the candidates face: peaks of the smoothed angle histogram
// (each refined by the mean angle round it), the strongest first; a peak
// needs min_points of support.
std::vector<double> directions(const PointCloud& pc, const std::vector<uint32_t>& cand,
                               size_t min_points) {
  std::vector<double> h(kAngleBins, 0);
  for (uint32_t i : cand) h[size_t(angle_of(pc.normals[i]) / kPi * kAngleBins) % kAngleBins] += 1;
  std::vector<double> s(kAngleBins, 0);  // smoothed over +-2 bins
  for (int b = 0; b < kAngleBins; ++b)
    for (int d = -2; d <= 2; ++d) s[size_t(b)] += h[size_t((b + d + kAngleBins) % kAngleBins)];
  std::vector<std::pair<double, double>> peaks;  // support, angle
  for (int b = 0; b < kAngleBins; ++b) {
    const double v = s[size_t(b)];
    if (v < double(min_points) || v < s[size_t((b + 1) % kAngleBins)] ||
        v <= s[size_t((b + kAngleBins - 1) % kAngleBins)])
      continue;
    // The mean of the doubled angles within 3 deg (doubled: 0 and 180 are one).
    double sx = 0, sz = 0;
    const double centre = (b + 0.5) * kPi / kAngleBins;
    for (uint32_t i : cand) {
      const double a = angle_of(pc.normals[i]);
      if (std::abs(std::remainder(2 * (a - centre), 2 * kPi)) <= 2 * 3 * kPi / 180)
        sx += std::cos(2 * a), sz += std::sin(2 * a);
    }
    peaks.emplace_back(v, std::atan2(sz, sx) / 2);
  }
  std::sort(peaks.begin(), peaks.end(), [](const auto& a, const auto& b) { return a > b; });
  std::vector<double> out;
  for (const auto& p : peaks) out.push_back(p.second);
  return out;
}

// Along one direction: the offsets where the unused points facing it pile up,
// largest first, each taking the points within `distance` of its mean.
void planes_along(const PointCloud& pc, const std::vector<uint32_t>& cand, double angle,
                  const WallDetectionParams& p, std::vector<char>& used, InlierSets& out) {
  const Vec3d n(std::cos(angle), 0, std::sin(angle));
  std::vector<std::pair<double, uint32_t>> at;  // offset, point
  for (uint32_t i : cand)
    if (!used[i] && std::abs(pc.normals[i].cast<double>().dot(n)) >= p.cos_normal)
      at.emplace_back(pc.positions[i].cast<double>().dot(n), i);
  const double bin = p.distance / 2;
  while (at.size() >= p.min_points && int(out.size()) < p.max_planes) {
    double lo = 1e300, hi = -1e300;
    for (const auto& [t, i] : at) lo = std::min(lo, t), hi = std::max(hi, t);
    std::vector<double> h(size_t((hi - lo) / bin) + 2, 0);
    for (const auto& [t, i] : at) h[size_t((t - lo) / bin)] += 1;
    // The densest window of 2 * distance (4 bins): where the wall is.
    size_t best = 0;
    double most = -1;
    for (size_t b = 0; b + 3 < h.size() || b == 0; ++b) {
      double v = 0;
      for (size_t k = b; k < std::min(h.size(), b + 4); ++k) v += h[k];
      if (v > most) most = v, best = b;
    }
    if (most < double(p.min_points)) break;
    // Its points' mean offset, then everything within `distance` of it.
    const double w0 = lo + double(best) * bin, w1 = w0 + 4 * bin;
    double sum = 0;
    size_t n_in = 0;
    for (const auto& [t, i] : at)
      if (t >= w0 && t < w1) sum += t, ++n_in;
    const double mid = sum / double(std::max<size_t>(1, n_in));
    std::vector<uint32_t> set;
    for (const auto& [t, i] : at)
      if (std::abs(t - mid) <= p.distance) set.push_back(i), used[i] = 1;
    std::erase_if(at, [&](const auto& e) { return used[e.second] != 0; });
    if (set.size() < p.min_points) break;
    out.push_back(std::move(set));
  }
}

}  // namespace

InlierSets detect_walls_histogram(const PointCloud& cloud, const std::vector<uint32_t>& cand,
                                  const WallDetectionParams& p, const DetectionStep& step) {
  InlierSets out;
  std::vector<char> used(cloud.size(), 0);
  const std::vector<double> dirs = directions(cloud, cand, p.min_points);
  for (size_t d = 0; d < dirs.size() && int(out.size()) < p.max_planes; ++d) {
    step(double(d) / double(dirs.size()));
    planes_along(cloud, cand, dirs[d], p, used, out);
  }
  return out;
}

}  // namespace holo
