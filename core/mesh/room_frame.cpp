#include "room_frame.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace holo {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
// A surface is vertical when its normal is within this of horizontal (as sin).
constexpr double kVerticalSin = 0.3;

// A vertical surface's normal: its angle (from +x towards +z), the sine and
// cosine of four times it, and its horizontal length (the weight).
struct Heading {
  double phi, s4, c4, h;
};

std::vector<Heading> headings(const PointCloud& pc) {
  std::vector<Heading> out;
  for (const Vec3& n : pc.normals) {
    const double h = std::hypot(double(n.x()), double(n.z()));
    if (std::abs(n.y()) > kVerticalSin || h <= 0) continue;
    const double phi = std::atan2(double(n.z()), double(n.x()));
    out.push_back({phi, std::sin(4 * phi), std::cos(4 * phi), h});
  }
  return out;
}

// The circular mean of 4 phi over the headings within `window` of `around`
// (modulo 90 deg): radians.
double quarter_mean(const std::vector<Heading>& hs, double around, double window) {
  double s = 0, c = 0;
  for (const Heading& k : hs) {
    if (std::abs(std::remainder(4 * (k.phi - around), 2 * M_PI)) > 4 * window) continue;
    s += k.h * k.s4, c += k.h * k.c4;
  }
  return s == 0 && c == 0 ? around : std::atan2(s, c) / 4;
}

}  // namespace

Vec3d mean_position(const std::vector<Vec3>& points) {
  Vec3d sum = Vec3d::Zero();
  for (const Vec3& p : points) sum += p.cast<double>();
  return points.empty() ? sum : Vec3d(sum / double(points.size()));
}

double wall_yaw_deg(const PointCloud& levelled) {
  // The whole circle first (a window of 45 deg takes every normal), then
  // narrowing so furniture at other angles stops pulling.
  const std::vector<Heading> hs = headings(levelled);
  double theta = 0;
  for (const double window_deg : {45.0, 20.0, 10.0, 5.0})
    theta = quarter_mean(hs, theta, window_deg * kDeg);
  const Vec3d c = mean_position(levelled.positions);
  // Along the quarter turns k = 0..3 the coordinate is x0, z0, -x0, -z0.
  const double ca = std::cos(theta), sa = std::sin(theta);
  double mx = 0, mz = 0;
  for (const Vec3& p : levelled.positions) {
    const double dx = p.x() - c.x(), dz = p.z() - c.z();
    const double x = dx * ca + dz * sa, z = dz * ca - dx * sa;
    mx += x * x * x, mz += z * z * z;
  }
  const std::array<double, 4> m3{mx, mz, -mx, -mz};
  int best = 0;
  for (int k = 1; k < 4; ++k)
    if (m3[size_t(k)] > m3[size_t(best)]) best = k;
  return std::remainder(theta + best * M_PI / 2, 2 * M_PI) / kDeg;
}

PlanFrame::Turn PlanFrame::turn() const {
  const double a = yaw_deg * kDeg;
  return {anchor, float(std::cos(a)), float(std::sin(a))};
}

PlanFrame mesh_plan_frame(const Mesh& m) {
  PlanFrame f;
  f.anchor = mean_position(m.vertices);
  f.anchor.y() = 0;
  // Faces as oriented points; at most ~200 thousand of them, every k-th (the
  // same ones whichever way the scan is turned).
  const size_t step = std::max<size_t>(1, m.triangles.size() / 200000);
  PointCloud faces;
  for (size_t t = 0; t < m.triangles.size(); t += step) {
    const Vec3 c = m.face_cross(t);
    if (c.squaredNorm() <= 0) continue;
    const Tri& tr = m.triangles[t];
    const Vec3 mid = (m.vertices[tr[0]] + m.vertices[tr[1]] + m.vertices[tr[2]]) / 3;
    faces.push_back((mid.cast<double>() - f.anchor).cast<float>(), c.normalized());
  }
  f.yaw_deg = wall_yaw_deg(faces);
  return f;
}

}  // namespace holo
