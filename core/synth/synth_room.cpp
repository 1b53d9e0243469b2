// Synthetic room generator. A room is laid out first (footprint, height,
// furniture, pillars, holes, fragments) from one random stream; the surfaces
// are then cut into triangles and disturbed (noise, warp) from a second
// stream, so changing the triangle size keeps the same room.
#include "synth_room.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <stdexcept>

#include "ids.h"
#include "polygon2d.h"

namespace holo {
namespace {

constexpr double kPi = 3.14159265358979323846;

double polygon_area(const std::vector<V2>& p) {
  return std::abs(signed_area(p));
}

bool inside_polygon(const std::vector<V2>& poly, const V2& q) {
  return point_in_ring(poly, q);
}

double distance_to_boundary(const std::vector<V2>& poly, const V2& q) {
  return distance_to_ring(poly, q);
}

// A box turned by `yaw` about the vertical, from y0 to y1.
struct OrientedBox {
  V2 centre;
  V2 half;  // half extents along its own axes
  double yaw = 0;
  double y0 = 0, y1 = 0;
  V2 axis_u() const { return {std::cos(yaw), std::sin(yaw)}; }
  V2 axis_v() const { return {-std::sin(yaw), std::cos(yaw)}; }
  std::array<V2, 4> corners() const {
    const V2 u = axis_u() * half.x(), v = axis_v() * half.y();
    return {centre - u - v, centre + u - v, centre + u + v, centre - u + v};
  }
  bool contains(const V2& q, double margin = 0) const {
    const V2 d = q - centre;
    return std::abs(d.dot(axis_u())) <= half.x() + margin &&
           std::abs(d.dot(axis_v())) <= half.y() + margin;
  }
  double radius() const { return half.norm(); }
};

struct Circle {
  V2 c;
  double r;
};

struct FurnitureItem {
  std::string what;  // table, desk, cabinet, pillar
  OrientedBox bounds;
  std::vector<OrientedBox> boxes;  // the parts
  std::vector<int> hidden_face;    // per part: face index not seen (-1 none), see emit_box
  bool hides_floor = false;        // floor under it was never seen
};

// A door in wall `wall` onto a corridor running along the wall outside.
struct Door {
  size_t wall = 0;
  double t = 0, width = 0.9, height = 2.05;  // along the wall from its first corner
  double thickness = 0.15, corridor = 1.5;   // wall thickness, corridor width
  double before = 2, after = 2;              // corridor length on each side of the door
};

struct Window {
  size_t wall = 0;
  double t = 0, width = 1.2, sill = 0.9, head = 2.0;
};

struct Layout {
  std::vector<V2> footprint;
  double height = 2.7;
  std::vector<Door> doors;
  std::vector<Window> windows;
  std::vector<FurnitureItem> items;
  std::vector<std::vector<Circle>> wall_holes;  // per wall, in (u, v) of the wall
  std::vector<Circle> floor_holes, ceiling_holes;
  struct Fragment {
    Vec3d centre, u, v;
    double size;
  };
  std::vector<Fragment> fragments;
};

std::vector<V2> make_footprint(const std::string& layout, std::mt19937_64& rng) {
  auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  if (layout == "rect") {
    const double w = U(4.5, 7.0), d = U(3.5, 5.5);
    return {{0, 0}, {w, 0}, {w, d}, {0, d}};
  }
  if (layout == "l-shape") {
    const double w = U(6.0, 8.0), d = U(5.0, 6.5);
    const double cw = U(2.2, 3.2), cd = U(2.0, 2.8);
    return {{0, 0}, {w, 0}, {w, d - cd}, {w - cw, d - cd}, {w - cw, d}, {0, d}};
  }
  if (layout == "angled") {
    // One wall at 60-75 degrees to its neighbour.
    const double w = U(5.0, 7.0), d = U(4.0, 5.5);
    const double s = d / std::tan(U(60, 75) * kPi / 180);
    return {{0, 0}, {w, 0}, {w, d}, {s, d}};
  }
  if (layout == "pillars") {
    const double w = U(7.0, 9.0), d = U(5.5, 7.0);
    return {{0, 0}, {w, 0}, {w, d}, {0, d}};
  }
  // The hard rooms: one wall drifts 1-2 degrees off parallel (its far corner moves).
  const double drift = std::tan(U(1.0, 2.0) * kPi / 180) * (U(0, 1) < 0.5 ? -1 : 1);
  if (layout == "office") {
    const double w = U(3.2, 4.4), d = U(2.7, 3.5);
    return {{0, 0}, {w, 0}, {w + drift * d, d}, {0, d}};
  }
  if (layout == "corridor") {
    const double w = U(4.5, 6.0), d = U(3.6, 4.8);
    return {{0, 0}, {w, 0}, {w + drift * d, d}, {0, d}};
  }
  if (layout == "alcove") {
    // An alcove joined to the room by a wide opening in the far wall.
    const double w = U(5.0, 6.5), d = U(3.8, 5.0);
    const double aw = U(1.8, 2.6), ad = U(1.1, 1.7), ax = U(0.8, w - aw - 0.8);
    return {{0, 0},  {w, 0}, {w + drift * d, d}, {ax + aw, d}, {ax + aw, d + ad}, {ax, d + ad},
            {ax, d}, {0, d}};
  }
  throw std::invalid_argument("unknown layout '" + layout +
                              "' (expected rect, l-shape, angled, pillars, office, corridor, "
                              "alcove)");
}

class LayoutBuilder {
 public:
  LayoutBuilder(const SynthOptions& o, std::mt19937_64& rng) : opt_(o), rng_(rng) {}

  Layout build() {
    Layout L;
    L.footprint = make_footprint(opt_.layout, rng_);
    L.height = U(2.5, 3.0);
    layout_ = &L;
    if (opt_.layout == "pillars") {
      const int n = 3 + int(U(0, 2));
      for (int i = 0; i < n; ++i) place_pillar();
    }
    if (hard()) L.height = U(2.5, 2.8);
    if (opt_.furniture && !hard()) {
      const int tables = 1 + int(U(0, 2));
      for (int i = 0; i < tables; ++i) place_table(i % 2 ? "desk" : "table");
      const int cabinets = 1 + int(U(0, 2));
      for (int i = 0; i < cabinets; ++i) place_cabinet();
    }
    if (hard()) build_hard();
    if (opt_.holes) make_holes();
    if (opt_.hallucinations) make_fragments();
    return L;
  }

  bool hard() const {
    return opt_.layout == "office" || opt_.layout == "corridor" || opt_.layout == "alcove";
  }

 private:
  double U(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }

  bool free_spot(const OrientedBox& b, double wall_margin, double gap) const {
    for (const V2& c : b.corners()) {
      if (!inside_polygon(layout_->footprint, c)) return false;
      if (distance_to_boundary(layout_->footprint, c) < wall_margin) return false;
    }
    for (const auto& it : layout_->items)
      if ((it.bounds.centre - b.centre).norm() < it.bounds.radius() + b.radius() + gap)
        return false;
    return true;
  }

  V2 random_point() {
    const auto [mn, mx] = extent();
    return {U(mn.x(), mx.x()), U(mn.y(), mx.y())};
  }
  std::pair<V2, V2> extent() const {
    V2 mn(1e30, 1e30), mx(-1e30, -1e30);
    for (const V2& p : layout_->footprint) {
      mn = mn.cwiseMin(p);
      mx = mx.cwiseMax(p);
    }
    return {mn, mx};
  }

  void place_pillar() {
    for (int attempt = 0; attempt < 200; ++attempt) {
      OrientedBox b;
      b.centre = random_point();
      const double s = U(0.3, 0.5) / 2;
      b.half = {s, s};
      b.y0 = 0;
      b.y1 = layout_->height;
      if (!free_spot(b, 1.0, 1.0)) continue;
      layout_->items.push_back({"pillar", b, {b}, {-1}, true});
      return;
    }
  }

  void place_table(const std::string& what) {
    for (int attempt = 0; attempt < 200; ++attempt) {
      OrientedBox b;
      b.centre = random_point();
      b.half = what == "desk" ? V2(U(0.6, 0.8), U(0.3, 0.4)) : V2(U(0.6, 0.9), U(0.35, 0.45));
      b.yaw = U(0, kPi);
      b.y0 = 0;
      b.y1 = U(0.70, 0.78);
      if (!free_spot(b, 0.4, 0.5)) continue;
      FurnitureItem it{what, b, {}, {}, false};
      OrientedBox top = b;
      top.y0 = b.y1 - 0.04;
      it.boxes.push_back(top);
      it.hidden_face.push_back(-1);
      const double leg = 0.025;
      for (int sx : {-1, 1})
        for (int sz : {-1, 1}) {
          OrientedBox l = b;
          l.centre = b.centre + b.axis_u() * sx * (b.half.x() - 0.06) +
                     b.axis_v() * sz * (b.half.y() - 0.06);
          l.half = {leg, leg};
          l.y1 = top.y0;
          it.boxes.push_back(l);
          it.hidden_face.push_back(-2);  // legs: sides only
        }
      layout_->items.push_back(it);
      return;
    }
  }

  void place_cabinet() {
    const auto& fp = layout_->footprint;
    for (int attempt = 0; attempt < 200; ++attempt) {
      const size_t e = size_t(U(0, double(fp.size())));
      const V2 a = fp[e], b = fp[(e + 1) % fp.size()];
      const double len = (b - a).norm();
      const double w = U(0.8, 1.2), depth = U(0.45, 0.6);
      if (len < w + 1.2) continue;
      const V2 u = (b - a) / len;
      V2 n(-u.y(), u.x());
      if (!inside_polygon(fp, (a + b) / 2 + n * 0.05)) n = -n;
      const double t = U(0.6, len - 0.6 - w);
      OrientedBox box;
      box.centre = a + u * (t + w / 2) + n * (depth / 2 + 0.01);
      box.half = {w / 2, depth / 2};
      box.yaw = std::atan2(u.y(), u.x());
      box.y0 = 0;
      box.y1 = U(0.9, 2.1);  // up to wardrobe height: only the behind test tells it from a wall
      if (!free_spot(box, 0.0, 0.4)) continue;
      // Its back (face -v or +v, whichever faces the wall) was never seen.
      const int back = n.dot(box.axis_v()) > 0 ? 5 : 4;
      layout_->items.push_back({"cabinet", box, {box}, {back}, true});
      return;
    }
  }

  // The difficulties of real scans: furniture runs against the walls (one wall
  // hidden up to 1.8-2.0 m over its whole length: seen only in an upper band),
  // desks, a door onto a corridor, a window, and floors seen only in part.
  void build_hard() {
    const auto& fp = layout_->footprint;
    const size_t n = fp.size();
    const size_t band = size_t(U(0, double(n)));  // seen only above its furniture
    const size_t door = opt_.layout == "corridor" ? (band + 2) % n : n;
    if (door < n) place_door(door);
    if (opt_.layout == "alcove") place_window((band + 2) % n);
    for (size_t e = 0; e < n; ++e) {
      const double len = (fp[(e + 1) % n] - fp[e]).norm();
      if (len < 1.5 || e == door) continue;
      if (e == band)
        place_run(e, 0.05, len - 0.05, U(1.8, 2.0), "wardrobe");
      else if (U(0, 1) < 0.6)
        place_run(e, U(0.1, 0.4), len * U(0.55, 0.85), U(0.8, 2.3), "cabinet");
    }
    const int desks = opt_.layout == "office" ? 2 : 1 + int(U(0, 2));
    for (int i = 0; i < desks; ++i) place_table(i % 2 ? "desk" : "table");
    // Floors seen only in part: large unseen patches (under rugs, clutter, never
    // looked at). The office's floor is barely seen: far less than its ceiling.
    const int patches = opt_.layout == "office" ? 9 : 2;
    const double r0 = opt_.layout == "office" ? 0.6 : 0.4, r1 = opt_.layout == "office" ? 1.0 : 0.8;
    for (int i = 0; i < patches; ++i) layout_->floor_holes.push_back({random_point(), U(r0, r1)});
  }

  // Cabinets or wardrobes along wall e from t0 to t1 (m along it), one box per
  // 0.6-1.2 m: their fronts are seen, the wall behind them is not.
  void place_run(size_t e, double t0, double t1, double height, const std::string& what) {
    const auto& fp = layout_->footprint;
    const V2 a = fp[e], b = fp[(e + 1) % fp.size()];
    const double len = (b - a).norm();
    const V2 u = (b - a) / len;
    V2 nrm(-u.y(), u.x());
    if (!inside_polygon(fp, (a + b) / 2 + nrm * 0.05)) nrm = -nrm;
    const double depth = what == "wardrobe" ? U(0.5, 0.65) : U(0.45, 0.6);
    for (double t = t0; t < t1 - 0.3;) {
      const double w = std::min(U(0.6, 1.2), t1 - t);
      OrientedBox box;
      box.centre = a + u * (t + w / 2) + nrm * (depth / 2 + 0.01);
      box.half = {w / 2, depth / 2};
      box.yaw = std::atan2(u.y(), u.x());
      box.y1 = height;
      t += w;
      if (!free_spot(box, 0.0, -0.3)) continue;  // runs touch each other, not other furniture
      const int back = nrm.dot(box.axis_v()) > 0 ? 5 : 4;
      layout_->items.push_back({"cabinet", box, {box}, {back}, true});
    }
  }

  void place_door(size_t e) {
    const auto& fp = layout_->footprint;
    const double len = (fp[(e + 1) % fp.size()] - fp[e]).norm();
    Door d;
    d.wall = e;
    d.width = U(0.8, 1.0);
    d.height = U(2.0, 2.1);
    d.t = U(0.7, len - 0.7 - d.width);
    d.corridor = U(1.3, 1.8);
    d.before = U(1.5, 3.0);
    d.after = U(1.5, 3.0);
    layout_->doors.push_back(d);
  }

  void place_window(size_t e) {
    const auto& fp = layout_->footprint;
    const double len = (fp[(e + 1) % fp.size()] - fp[e]).norm();
    Window w;
    w.wall = e;
    w.width = std::min(U(1.0, 1.6), len - 1.0);
    w.t = U(0.5, len - 0.5 - w.width);
    w.sill = U(0.8, 1.0);
    w.head = U(1.9, 2.1);
    layout_->windows.push_back(w);
  }

  void make_holes() {
    const auto& fp = layout_->footprint;
    const double H = layout_->height;
    for (size_t e = 0; e < fp.size(); ++e) {
      const double len = (fp[(e + 1) % fp.size()] - fp[e]).norm();
      std::vector<Circle> holes;
      if (U(0, 1) < 0.6) {
        const int n = 1 + int(U(0, 2));
        for (int i = 0; i < n; ++i)
          holes.push_back({{U(0.3, len - 0.3), U(0.4, H - 0.4)}, U(0.15, 0.4)});
      }
      layout_->wall_holes.push_back(holes);
    }
    const auto [mn, mx] = extent();
    const V2 size = mx - mn;
    for (int i = 0, n = 1 + int(U(0, 2)); i < n; ++i)
      layout_->floor_holes.push_back({random_point(), U(0.15, 0.35)});
    // Large unseen areas of the ceiling: HoloLens users rarely look up. (In
    // the office they did, and hardly at the floor behind the furniture.)
    // (Drawn in this order to keep every other room's random stream as it was.)
    const double ay = U(0.2, 0.8), ax = U(0.2, 0.8);  // GCC drew the arguments right to left
    const V2 at = mn + V2(ax * size.x(), ay * size.y());
    const double big = U(0.2, 0.3) * size.minCoeff();
    if (opt_.layout != "office") layout_->ceiling_holes.push_back({at, big});
    for (int i = 0, n = 1 + int(U(0, 3)); i < n; ++i)
      layout_->ceiling_holes.push_back({random_point(), U(0.3, 0.7)});
  }

  void make_fragments() {
    const int n = 3 + int(U(0, 3));
    for (int i = 0, attempt = 0; i < n && attempt < 500; ++attempt) {
      const V2 q = random_point();
      if (!inside_polygon(layout_->footprint, q)) continue;
      if (distance_to_boundary(layout_->footprint, q) < 0.6) continue;
      bool near = false;
      for (const auto& it : layout_->items)
        if ((it.bounds.centre - q).norm() < it.bounds.radius() + 0.6) near = true;
      if (near) continue;
      const double y = U(0.8, layout_->height - 0.6);
      Vec3d nrm(U(-1, 1), U(-1, 1), U(-1, 1));
      if (nrm.norm() < 0.1) continue;
      nrm.normalize();
      Vec3d u = nrm.unitOrthogonal();
      Vec3d v = nrm.cross(u);
      layout_->fragments.push_back({Vec3d(q.x(), y, q.y()), u, v, U(0.12, 0.22)});
      ++i;
    }
  }

  const SynthOptions& opt_;
  std::mt19937_64& rng_;
  Layout* layout_ = nullptr;
};

// Cuts planar rectangles into jittered grids of triangles with noise and warp.
class SurfaceEmitter {
 public:
  SurfaceEmitter(const SynthOptions& o, double step, std::mt19937_64& rng)
      : opt_(o), step_(step), rng_(rng) {}

  using Keep = std::function<bool(const Vec3d& centroid, double u, double v)>;

  // Emits the rectangle origin + [0, lu] * u + [0, lv] * v, facing `normal`.
  void rect(const Vec3d& origin, const Vec3d& u, const Vec3d& v, double lu, double lv,
            const Vec3d& normal, const Keep& keep = nullptr) {
    const int nu = std::max(1, int(std::ceil(lu / step_)));
    const int nv = std::max(1, int(std::ceil(lv / step_)));
    const double du = lu / nu, dv = lv / nv;
    // Bias: a low-frequency warp along the normal of 1-2 cm amplitude (scaled
    // by opt_.bias), so the surface is locally that far off, with a constant
    // part of at most a quarter of it (which no fit can undo).
    const double amp = opt_.bias * U(0.67, 1.33);
    const double c0 = amp * U(-0.25, 0.25);
    const double lambda = U(1.5, 3.0), theta = U(0, 2 * kPi), phase = U(0, 2 * kPi);
    std::normal_distribution<double> gauss(0.0, opt_.noise);
    const uint32_t base = uint32_t(verts_.size());
    std::vector<Vec3d> clean;
    clean.reserve(size_t(nu + 1) * (nv + 1));
    for (int j = 0; j <= nv; ++j)
      for (int i = 0; i <= nu; ++i) {
        double a = i * du, b = j * dv;
        const Vec3d exact = origin + a * u + b * v;
        if (i > 0 && i < nu) a += du * U(-0.3, 0.3);
        if (j > 0 && j < nv) b += dv * U(-0.3, 0.3);
        const double off =
            c0 +
            amp * std::sin(2 * kPi * (a * std::cos(theta) + b * std::sin(theta)) / lambda + phase) +
            gauss(rng_);
        clean.push_back(exact);
        verts_.push_back(origin + a * u + b * v + off * normal);
      }
    const bool flip = u.cross(v).dot(normal) < 0;
    auto id = [&](int i, int j) { return uint32_t(j * (nu + 1) + i); };
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i) {
        const uint32_t q[4] = {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)};
        const bool diag = (i + j) % 2 == 0;
        const uint32_t t[2][3] = {{q[0], q[1], diag ? q[2] : q[3]},
                                  {diag ? q[0] : q[1], q[2], q[3]}};
        for (const auto& tri : t) {
          if (keep) {
            const Vec3d c = (clean[tri[0]] + clean[tri[1]] + clean[tri[2]]) / 3;
            if (!keep(c, (c - origin).dot(u), (c - origin).dot(v))) continue;
          }
          Tri f{base + tri[0], base + tri[1], base + tri[2]};
          if (flip) std::swap(f[1], f[2]);
          tris_.push_back(f);
        }
      }
  }

  // Faces: 0 +u, 1 -u, 2 +y (top), 3 -y (bottom), 4 +v, 5 -v. `skip` = face not seen;
  // -2 means sides only.
  void box(const OrientedBox& b, int skip) {
    const Vec3d up(0, 1, 0);
    const Vec3d u(b.axis_u().x(), 0, b.axis_u().y()), v(b.axis_v().x(), 0, b.axis_v().y());
    const Vec3d c(b.centre.x(), b.y0, b.centre.y());
    const double hu = b.half.x(), hv = b.half.y(), h = b.y1 - b.y0;
    auto want = [&](int f) { return f != skip && !(skip == -2 && (f == 2 || f == 3)); };
    if (want(0)) rect(c + hu * u - hv * v, v, up, 2 * hv, h, u);
    if (want(1)) rect(c - hu * u - hv * v, v, up, 2 * hv, h, -u);
    if (want(4)) rect(c + hv * v - hu * u, u, up, 2 * hu, h, v);
    if (want(5)) rect(c - hv * v - hu * u, u, up, 2 * hu, h, -v);
    if (want(2)) rect(c + h * up - hu * u - hv * v, u, v, 2 * hu, 2 * hv, up);
    if (want(3)) rect(c - hu * u - hv * v, u, v, 2 * hu, 2 * hv, -up);
  }

  std::vector<Vec3d> verts_;
  std::vector<Tri> tris_;

 private:
  double U(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  const SynthOptions& opt_;
  double step_;
  std::mt19937_64& rng_;
};

// True when the point (room frame) is seen from the head through the door:
// the sight line crosses the wall's plane inside the door opening.
bool through_door(const Layout& L, const Door& d, const Vec3d& head, const Vec3d& p) {
  const auto& fp = L.footprint;
  const V2 a = fp[d.wall], b = fp[(d.wall + 1) % fp.size()];
  const V2 u = (b - a).normalized();
  const V2 n(-u.y(), u.x());
  const double sh = n.dot(V2(head.x(), head.z()) - a), sp = n.dot(V2(p.x(), p.z()) - a);
  if (sh * sp >= 0) return false;  // both on the same side of the wall
  const double f = sh / (sh - sp);
  const Vec3d q = head + f * (p - head);
  const double t = u.dot(V2(q.x(), q.z()) - a);
  return t > d.t && t < d.t + d.width && q.y() > 0 && q.y() < d.height;
}

// The corridor behind a door: its floor and far wall where seen through the
// door, and the door's jambs and lintel.
void emit_corridor(const Layout& L, const Door& d, const Vec3d& head, SurfaceEmitter& em) {
  const auto& fp = L.footprint;
  const V2 a = fp[d.wall], b = fp[(d.wall + 1) % fp.size()];
  const V2 u2 = (b - a).normalized();
  V2 n2(-u2.y(), u2.x());
  if (inside_polygon(fp, (a + b) / 2 + n2 * 0.05)) n2 = -n2;  // outward
  const Vec3d u(u2.x(), 0, u2.y()), n(n2.x(), 0, n2.y()), up(0, 1, 0);
  const Vec3d door0 = Vec3d(a.x(), 0, a.y()) + d.t * u;
  const Vec3d start = door0 - d.before * u + d.thickness * n;
  const double length = d.before + d.width + d.after;
  auto seen = [&](const Vec3d& c, double, double) { return through_door(L, d, head, c); };
  em.rect(start, u, n, length, d.corridor, up, seen);                  // floor
  em.rect(start + d.corridor * n, u, up, length, L.height, -n, seen);  // far wall
  em.rect(door0, n, up, d.thickness, d.height, u);                     // jambs
  em.rect(door0 + d.width * u, n, up, d.thickness, d.height, -u);
  em.rect(door0 + d.height * up, u, n, d.width, d.thickness, -up);  // lintel
}

// The walls, less what furniture hides, doors, windows and holes.
void emit_walls(const Layout& L, SurfaceEmitter& em) {
  const auto& fp = L.footprint;
  const double H = L.height;
  const Vec3d up(0, 1, 0);
  auto in_holes = [](const std::vector<Circle>& holes, const V2& q) {
    for (const auto& h : holes)
      if ((h.c - q).norm() < h.r) return true;
    return false;
  };
  for (size_t e = 0; e < fp.size(); ++e) {
    const V2 a = fp[e], b = fp[(e + 1) % fp.size()];
    const double len = (b - a).norm();
    const V2 u2 = (b - a) / len;
    V2 n2(-u2.y(), u2.x());
    if (!inside_polygon(fp, (a + b) / 2 + n2 * 0.01)) n2 = -n2;
    const auto& holes = e < L.wall_holes.size() ? L.wall_holes[e] : std::vector<Circle>{};
    em.rect(Vec3d(a.x(), 0, a.y()), Vec3d(u2.x(), 0, u2.y()), up, len, H, Vec3d(n2.x(), 0, n2.y()),
            [&](const Vec3d& c, double u, double v) {
              // The wall behind a cabinet was never seen (only above it).
              for (const auto& it : L.items)
                if (it.what == "cabinet" && c.y() < it.bounds.y1 &&
                    it.bounds.contains(V2(c.x(), c.z()), 0.05))
                  return false;
              for (const Door& d : L.doors)
                if (d.wall == e && u > d.t && u < d.t + d.width && v < d.height) return false;
              for (const Window& w : L.windows)
                if (w.wall == e && u > w.t && u < w.t + w.width && v > w.sill && v < w.head)
                  return false;
              return !in_holes(holes, V2(u, v));
            });
  }
}

void emit_room(const Layout& L, const SynthOptions& opt, double step, SurfaceEmitter& em,
               const Vec3d& head) {
  const auto& fp = L.footprint;
  const double H = L.height;
  V2 mn(1e30, 1e30), mx(-1e30, -1e30);
  for (const V2& p : fp) {
    mn = mn.cwiseMin(p);
    mx = mx.cwiseMax(p);
  }
  auto covered = [&](const V2& q) {
    for (const auto& it : L.items)
      if (it.hides_floor && it.bounds.contains(q)) return true;
    return false;
  };
  auto in_holes = [](const std::vector<Circle>& holes, const V2& q) {
    for (const auto& h : holes)
      if ((h.c - q).norm() < h.r) return true;
    return false;
  };
  const Vec3d ex(1, 0, 0), ez(0, 0, 1), up(0, 1, 0);
  const V2 size = mx - mn;
  em.rect(Vec3d(mn.x(), 0, mn.y()), ex, ez, size.x(), size.y(), up,
          [&](const Vec3d& c, double, double) {
            const V2 q(c.x(), c.z());
            return inside_polygon(fp, q) && !covered(q) && !in_holes(L.floor_holes, q);
          });
  em.rect(Vec3d(mn.x(), H, mn.y()), ex, ez, size.x(), size.y(), -up,
          [&](const Vec3d& c, double, double) {
            const V2 q(c.x(), c.z());
            bool pillar = false;
            for (const auto& it : L.items)
              if (it.what == "pillar" && it.bounds.contains(q)) pillar = true;
            return inside_polygon(fp, q) && !pillar && !in_holes(L.ceiling_holes, q);
          });
  emit_walls(L, em);
  for (const Door& d : L.doors) emit_corridor(L, d, head, em);
  for (const auto& it : L.items)
    for (size_t k = 0; k < it.boxes.size(); ++k) em.box(it.boxes[k], it.hidden_face[k]);
  for (const auto& f : L.fragments) {
    const Vec3d n = f.u.cross(f.v);
    em.rect(f.centre - 0.5 * f.size * (f.u + f.v), f.u, f.v, f.size, f.size, n);
  }
  (void)opt;
  (void)step;
}

// Cuts the mesh into chunks (one group per cube of chunk_size) and gives each
// chunk its own copy of the vertices it uses, as HoloLens surfaces do.
Mesh chunk_mesh(const std::vector<Vec3d>& verts, const std::vector<Tri>& tris, double chunk,
                const Eigen::Matrix3d& R, const Vec3d& head) {
  std::map<std::array<int, 3>, std::vector<uint32_t>> cells;
  for (uint32_t t = 0; t < tris.size(); ++t) {
    const Vec3d c = (verts[tris[t][0]] + verts[tris[t][1]] + verts[tris[t][2]]) / 3;
    cells[{int(std::floor(c.x() / chunk)), int(std::floor(c.y() / chunk)),
           int(std::floor(c.z() / chunk))}]
        .push_back(t);
  }
  Mesh m;
  std::vector<uint32_t> remap(verts.size(), UINT32_MAX);
  std::vector<uint32_t> touched;
  for (const auto& [key, list] : cells) {
    const uint32_t g = uint32_t(m.group_names.size());
    m.group_names.push_back("Object." + std::to_string(g));
    for (uint32_t t : list) {
      Tri f;
      for (int k = 0; k < 3; ++k) {
        uint32_t& r = remap[tris[t][k]];
        if (r == UINT32_MAX) {
          r = uint32_t(m.vertices.size());
          touched.push_back(tris[t][k]);
          m.vertices.push_back((R * (verts[tris[t][k]] - head)).cast<float>());
        }
        f[k] = r;
      }
      m.triangles.push_back(f);
      m.triangle_group.push_back(g);
    }
    for (uint32_t v : touched) remap[v] = UINT32_MAX;
    touched.clear();
  }
  return m;
}

Plane to_scan(const Vec3d& n_room, double d_room, const Eigen::Matrix3d& R, const Vec3d& head) {
  Plane p;
  p.normal = R * n_room;
  p.d = n_room.dot(head) + d_room;
  return p;
}

// Where the wearer's head was: somewhere inside the room at 1.5-1.7 m, with a
// random yaw and a slight tilt. The rotation takes room axes to the scan's.
struct HeadPose {
  Vec3d head;
  Eigen::Matrix3d R;
};

HeadPose head_pose(const Layout& L, const SynthOptions& opt, std::mt19937_64& rng) {
  auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  V2 c = V2::Zero();
  for (const V2& p : L.footprint) c += p;
  c /= double(L.footprint.size());
  V2 h2 = c;
  for (int i = 0; i < 50; ++i) {
    const V2 q = c + V2(U(-0.8, 0.8), U(-0.8, 0.8));
    if (inside_polygon(L.footprint, q)) {
      h2 = q;
      break;
    }
  }
  HeadPose hp;
  hp.head = Vec3d(h2.x(), U(1.5, 1.7), h2.y());
  const double yaw = U(0, 2 * kPi);
  const double tilt = U(0, opt.max_tilt_deg) * kPi / 180, tilt_dir = U(0, 2 * kPi);
  hp.R = (Eigen::AngleAxisd(tilt, Vec3d(std::cos(tilt_dir), 0, std::sin(tilt_dir))) *
          Eigen::AngleAxisd(yaw, Vec3d::UnitY()))
             .toRotationMatrix();
  return hp;
}

// One true wall per footprint edge, normal into the room; returns the perimeter.
double truth_walls(const Layout& L, const HeadPose& hp, GroundTruth& gt) {
  const auto& fp = L.footprint;
  double perimeter = 0;
  for (size_t e = 0; e < fp.size(); ++e) {
    const V2 a = fp[e], b = fp[(e + 1) % fp.size()];
    const V2 u2 = (b - a).normalized();
    V2 n2(-u2.y(), u2.x());
    if (!inside_polygon(fp, (a + b) / 2 + n2 * 0.01)) n2 = -n2;
    const Vec3d n(n2.x(), 0, n2.y());
    GtWall w;
    w.id = make_id(IdKind::kWall, e + 1);
    w.plane = to_scan(n, -n.dot(Vec3d(a.x(), 0, a.y())), hp.R, hp.head);
    w.a = hp.R * (Vec3d(a.x(), 0, a.y()) - hp.head);
    w.b = hp.R * (Vec3d(b.x(), 0, b.y()) - hp.head);
    w.length = (b - a).norm();
    perimeter += w.length;
    gt.walls.push_back(w);
  }
  return perimeter;
}

// The furniture and pillars; returns the pillars' floor area.
double truth_objects(const Layout& L, const HeadPose& hp, GroundTruth& gt) {
  double pillar_area = 0;
  int obj = 0;
  for (const auto& it : L.items) {
    GtObject o;
    o.id = make_id(IdKind::kObject, ++obj);
    o.what = it.what;
    o.kind = it.what == "pillar" ? "pillar" : "furniture";
    o.decision = o.kind == "pillar" ? "keep" : "discard";
    Box3 box;
    for (const V2& q : it.bounds.corners())
      for (double y : {it.bounds.y0, it.bounds.y1})
        box.extend((hp.R * (Vec3d(q.x(), y, q.y()) - hp.head)).cast<float>());
    o.bbox_min = box.min.cast<double>();
    o.bbox_max = box.max.cast<double>();
    const Vec3d centre(it.bounds.centre.x(), (it.bounds.y0 + it.bounds.y1) / 2,
                       it.bounds.centre.y());
    o.centroid = hp.R * (centre - hp.head);
    if (it.what == "pillar") pillar_area += 4 * it.bounds.half.x() * it.bounds.half.y();
    gt.objects.push_back(o);
  }
  return pillar_area;
}

SynthRoom build(const SynthOptions& opt, double step) {
  std::mt19937_64 layout_rng(opt.seed * 7919ull + 17);
  std::mt19937_64 surface_rng(opt.seed * 104729ull + 3);
  LayoutBuilder lb(opt, layout_rng);
  const Layout L = lb.build();
  const HeadPose hp = head_pose(L, opt, layout_rng);
  SurfaceEmitter em(opt, step, surface_rng);
  emit_room(L, opt, step, em, hp.head);

  SynthRoom out;
  out.mesh = chunk_mesh(em.verts_, em.tris_, opt.chunk_size, hp.R, hp.head);
  GroundTruth& gt = out.truth;
  gt.layout = opt.layout;
  gt.seed = opt.seed;
  gt.rotation = hp.R;
  gt.head = hp.head;
  gt.footprint = L.footprint;
  gt.up = hp.R * Vec3d::UnitY();
  gt.floor = to_scan(Vec3d::UnitY(), 0, hp.R, hp.head);
  gt.ceiling = to_scan(-Vec3d::UnitY(), L.height, hp.R, hp.head);
  const double perimeter = truth_walls(L, hp, gt);
  const double pillar_area = truth_objects(L, hp, gt);
  for (const auto& f : L.fragments) gt.hallucinations.push_back(hp.R * (f.centre - hp.head));
  for (const Door& d : L.doors) gt.openings.push_back({"door", d.wall, d.t, d.width, 0, d.height});
  for (const Window& w : L.windows)
    gt.openings.push_back({"window", w.wall, w.t, w.width, w.sill, w.head});
  gt.ceiling_height = L.height;
  gt.floor_area = polygon_area(L.footprint) - pillar_area;
  gt.volume = gt.floor_area * L.height;
  gt.wall_area = perimeter * L.height;
  return out;
}

}  // namespace

std::vector<std::string> synth_layouts() {
  return {"rect", "l-shape", "angled", "pillars"};
}

std::vector<std::string> synth_hard_layouts() {
  return {"office", "corridor", "alcove"};
}

std::vector<Vec3d> GroundTruth::footprint_in_scan() const {
  std::vector<Vec3d> out;
  for (const auto& p : footprint) out.push_back(rotation * (Vec3d(p.x(), 0, p.y()) - head));
  return out;
}

SynthRoom synth_room(const SynthOptions& options) {
  double step = options.triangle_size;
  if (options.target_triangles > 0) {
    // Triangle count scales with 1 / step^2: one trial build gives the factor.
    const SynthRoom trial = build(options, step);
    step *= std::sqrt(double(trial.mesh.triangle_count()) / double(options.target_triangles));
  }
  return build(options, step);
}

}  // namespace holo
