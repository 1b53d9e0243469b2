// Written by hand: a few passes over the triangles (areas, normals, a
// histogram); no library detects a mesh's winding or axis convention.
#include "scan_frame_guess.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace holo {
namespace {

// One triangle as the guesses read it (float, as they were once kept: 28
// bytes a triangle), made afresh in each of two passes over the triangles:
// kept for all of them it was the import's peak (83 MB at 3 million).
struct Face {
  Vec3 n, c;  // unit normal, centroid
  float area;
};

// The guesses read every k-th triangle, at most this many: they are shares
// of the surface and its largest flat parts, which half a million triangles
// give as well as 3 million (the same ones whichever way the scan is turned
// or moved; mesh_plan_frame samples its faces so too). 90 -> 15 ms at 3 M.
constexpr size_t kMaxFaces = 500000;

template <class Fn>
void for_each_face(const Mesh& m, Fn&& fn) {
  const size_t step = std::max<size_t>(1, m.triangles.size() / kMaxFaces);
  for (size_t i = 0; i < m.triangles.size(); i += step) {
    const Tri& t = m.triangles[i];
    const Vec3d a = m.vertices[t[0]].cast<double>(), b = m.vertices[t[1]].cast<double>(),
                c = m.vertices[t[2]].cast<double>();
    const Vec3d x = (b - a).cross(c - a);
    const double n = x.norm();
    if (n > 0 && std::isfinite(n))
      fn(Face{(x / n).cast<float>(), ((a + b + c) / 3).cast<float>(), float(n / 2)});
  }
}

constexpr int kSlices = 200;  // of the scan's extent along each axis

// What the guesses need of the triangles, summed in one pass: per axis k,
// the area of the triangles facing along it (within 18 deg) in each slice;
// the surfaces facing along +k less those facing against it in the band from
// 15 % to 60 % of the way up the extent (tops[k][0]) or down it (tops[k][1]);
// all of those facing along +k less against (facing[k]); and the area-weighted
// centre.
struct FaceSums {
  std::array<std::array<double, kSlices>, 3> flat{};
  double tops[3][2] = {}, facing[3] = {};
  Vec3d centre = Vec3d::Zero();
  double total = 0;

  void add(const Face& x, const Vec3d& lo, const Vec3d& hi) {
    centre += double(x.area) * x.c.cast<double>(), total += x.area;
    for (int k = 0; k < 3; ++k) {
      if (std::abs(x.n[k]) <= 0.95) continue;
      const double span = std::max(hi[k] - lo[k], 1e-9);
      flat[size_t(k)][size_t(std::clamp(int((x.c[k] - lo[k]) / span * kSlices), 0, kSlices - 1))] +=
          x.area;
      const double up = (x.c[k] - lo[k]) / span, down = (hi[k] - x.c[k]) / span;
      if (up > 0.15 && up < 0.6) tops[k][0] += x.n[k] > 0 ? x.area : -x.area;
      if (down > 0.15 && down < 0.6) tops[k][1] += -x.n[k] > 0 ? x.area : -x.area;
      facing[k] += x.n[k] > 0 ? x.area : -x.area;
    }
  }
  // As the triangles face once turned: along each axis the other way.
  void reverse() {
    for (int k = 0; k < 3; ++k) tops[k][0] = -tops[k][0], tops[k][1] = -tops[k][1];
    for (double& f : facing) f = -f;
  }
};

// The share of the surface that faces the scan's centre (area-weighted,
// -1 .. 1): HoloLens meshes face the sensor, which was inside the room.
double inward_share(const Mesh& m, const FaceSums& sums) {
  if (sums.total <= 0) return 0;
  const Vec3d centre = sums.centre / sums.total;
  double in = 0;
  for_each_face(m, [&](const Face& x) {
    const Vec3d d = centre - x.c.cast<double>();
    const double len = d.norm();
    if (len > 0) in += x.area * x.n.cast<double>().dot(d) / len;
  });
  return in / sums.total;
}

// The largest flat surface across axis k: the area facing along it in the
// fullest two neighbouring slices.
double largest_flat(const FaceSums& sums, int k) {
  const auto& area = sums.flat[size_t(k)];
  double best = 0;
  for (int i = 0; i + 1 < kSlices; ++i)
    best = std::max(best, area[size_t(i)] + area[size_t(i + 1)]);
  return best;
}

// Surfaces facing along +axis k, less those facing against it, in the band
// from 15 % to 60 % of the way up its extent: where furniture tops, seats
// and shelves face up when k is up (HoloLens rarely meshes their undersides).
// Across a wall's axis, furniture sides face both ways alike.
// `sign`: up is +k (1) or -k (-1).
double tops_facing(const FaceSums& sums, int k, double sign) {
  return sums.tops[k][sign > 0 ? 0 : 1];
}

// The rotation taking the file's up (axis, sign) to +Y.
Eigen::Matrix3d to_y_up(FrameGuessOptions::Up up) {
  using U = FrameGuessOptions::Up;
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  if (up == U::kZ) r << 1, 0, 0, 0, 0, 1, 0, -1, 0;       // (x, y, z) -> (x, z, -y)
  if (up == U::kMinusZ) r << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // (x, y, z) -> (x, -z, y)
  if (up == U::kX) r << 0, -1, 0, 1, 0, 0, 0, 0, 1;       // (x, y, z) -> (-y, x, z)
  if (up == U::kMinusX) r << 0, 1, 0, -1, 0, 0, 0, 0, 1;  // (x, y, z) -> (y, -x, z)
  return r;
}

const char* up_name(FrameGuessOptions::Up up) {
  using U = FrameGuessOptions::Up;
  return up == U::kZ        ? "z"
         : up == U::kMinusZ ? "-z"
         : up == U::kX      ? "x"
         : up == U::kMinusX ? "-x"
                            : "y";
}

// Another axis up, when two things agree: its largest flat surface far
// outweighs Y's (a floor outweighs a wall), and more of the surfaces a
// fifth to half way up face up along it than along Y (furniture tops). One
// alone is not enough: a patchy scan that saw one wall well and little floor
// has the first, a long room the second. A flat surface that outweighs Y's
// many times over (`ratio_alone`: a whole floor against a sliver) decides
// alone: closed boxes and inner walls blur the tops. Its sign: the way those
// tops face, or the floor's when there are none (the winding already right).
FrameGuessOptions::Up guess_up(const FaceSums& f, double ratio, double ratio_alone) {
  using U = FrameGuessOptions::Up;
  double flat[3];
  for (int k = 0; k < 3; ++k) flat[k] = largest_flat(f, k);
  // A wall alone (or two) says nothing about which way is up: the file's.
  if (flat[0] <= 0 || flat[1] <= 0 || flat[2] <= 0) return U::kY;
  const int k = flat[2] >= flat[0] ? 2 : 0;
  if (flat[k] < ratio * flat[1]) return U::kY;
  const double plus = tops_facing(f, k, 1), minus = tops_facing(f, k, -1);
  if (flat[k] < ratio_alone * flat[1] && std::max(plus, minus) < tops_facing(f, 1, 1)) return U::kY;
  // An empty room has no tops: its floor then says (seen more than a ceiling).
  double facing = plus - minus;
  if (facing == 0) facing = f.facing[k];
  const double sign = facing >= 0 ? 1 : -1;
  if (k == 2) return sign > 0 ? U::kZ : U::kMinusZ;
  return sign > 0 ? U::kX : U::kMinusX;
}

// A room's height in the file's units: metres (up to 20), centimetres (100 to
// 1000: a room of 1 to 10 m) or millimetres (over 1000). Between 20 and 100
// nothing is sure: left as it is.
double guess_scale(std::vector<float>& h, double& tall) {
  tall = 0;
  if (h.size() < 2) return 1;
  const size_t a = h.size() / 100, b = h.size() - 1 - h.size() / 100;
  std::nth_element(h.begin(), h.begin() + long(a), h.end());
  const double low = h[a];
  std::nth_element(h.begin(), h.begin() + long(b), h.end());
  tall = h[b] - low;
  return tall > 1000 ? 0.001 : tall > 100 ? 0.01 : 1;
}

void transform_scan(Scan& s, const Eigen::Matrix3d& r, double scale) {
  const Eigen::Matrix3f rf = (r * scale).cast<float>();
  for (Vec3& v : s.mesh.vertices) v = rf * v;
  for (Vec3& v : s.points.positions) v = rf * v;
  const Eigen::Matrix3f rn = r.cast<float>();
  for (Vec3& n : s.points.normals) n = rn * n;
  s.offset = r * s.offset * scale;
  // Recentred in file units (a room in millimetres is "far" at 1000 mm):
  // in metres it is near after all, and its origin (the wearer's head) is
  // where the file put it.
  if (s.offset.cwiseAbs().maxCoeff() < Recentre::kFar) {
    const Vec3 back = s.offset.cast<float>();
    for (Vec3& v : s.mesh.vertices) v += back;
    for (Vec3& v : s.points.positions) v += back;
    s.offset.setZero();
  }
}

// The file's up, and the warning when it is not y.
FrameGuessOptions::Up find_up(const Mesh& m, const FaceSums& f, const FrameGuessOptions& o,
                              FrameGuess& g) {
  using U = FrameGuessOptions::Up;
  if (o.up != U::kAuto) return o.up;
  if (m.empty()) return U::kY;
  const U up = guess_up(f, o.up_ratio, o.up_ratio_alone);
  if (up != U::kY)
    g.warnings.push_back(std::string("the scan looks ") + up_name(up) +
                         " up (its largest flat surface, the floor, lies across that axis): "
                         "turned Y up (--set import.up=y keeps it)");
  return up;
}

}  // namespace

FrameGuess guess_scan_frame(const Scan& s, const FrameGuessOptions& o) {
  using O = FrameGuessOptions;
  FrameGuess g;
  Vec3d lo = Vec3d::Constant(1e300), hi = Vec3d::Constant(-1e300);
  for (const Vec3& v : s.mesh.vertices)
    lo = lo.cwiseMin(v.cast<double>()), hi = hi.cwiseMax(v.cast<double>());
  FaceSums sums;
  for_each_face(s.mesh, [&](const Face& x) { sums.add(x, lo, hi); });
  g.reversed = o.winding == O::Winding::kReverse ||
               (o.winding == O::Winding::kAuto && inward_share(s.mesh, sums) < -0.1);
  if (g.reversed) {
    sums.reverse();  // as the turned triangles face
    if (o.winding == O::Winding::kAuto)
      g.warnings.push_back(
          "the scan's surfaces face away from the space they enclose (its triangles are wound "
          "the other way): turned them (--set import.winding=keep keeps them)");
  }
  g.up = find_up(s.mesh, sums, o, g);
  g.up_axis = up_name(g.up);
  const Eigen::Matrix3d r = to_y_up(g.up);
  std::vector<float> heights;
  const auto& vs = s.mesh.empty() ? s.points.positions : s.mesh.vertices;
  heights.reserve(vs.size());
  for (const Vec3& v : vs) heights.push_back(float(r.row(1).dot(v.cast<double>())));
  double tall = 0;
  g.scale = o.scale > 0 ? o.scale : guess_scale(heights, tall);
  if (o.scale <= 0 && g.scale != 1) {
    char b[240];
    std::snprintf(b, sizeof b,
                  "the scan looks like %s (a room %.0f units tall): scaled by %g to metres "
                  "(--set import.scale=1 keeps it)",
                  g.scale == 0.001 ? "millimetres" : "centimetres", tall, g.scale);
    g.warnings.push_back(b);
  }
  return g;
}

void apply_scan_frame(Scan& s, const FrameGuess& g) {
  if (g.reversed)
    for (Tri& t : s.mesh.triangles) std::swap(t[1], t[2]);
  if (g.up != FrameGuessOptions::Up::kY || g.scale != 1) transform_scan(s, to_y_up(g.up), g.scale);
}

}  // namespace holo
