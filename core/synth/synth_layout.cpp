#include "synth_layout.h"

#include <algorithm>
#include <stdexcept>

namespace holo::synth {
namespace {

// The narrowest window the generator places (m).
constexpr double kMinWindow = 0.5;

// Each layout's footprint, in the order its random numbers are drawn.
std::vector<V2> rect_footprint(const Draw& U) {
  const double w = U(4.5, 7.0), d = U(3.5, 5.5);
  return {{0, 0}, {w, 0}, {w, d}, {0, d}};
}

std::vector<V2> l_footprint(const Draw& U) {
  const double w = U(6.0, 8.0), d = U(5.0, 6.5);
  const double cw = U(2.2, 3.2), cd = U(2.0, 2.8);
  return {{0, 0}, {w, 0}, {w, d - cd}, {w - cw, d - cd}, {w - cw, d}, {0, d}};
}

// One wall at 60-75 degrees to its neighbour.
std::vector<V2> angled_footprint(const Draw& U) {
  const double w = U(5.0, 7.0), d = U(4.0, 5.5);
  const double s = d / std::tan(U(60, 75) * kPi / 180);
  return {{0, 0}, {w, 0}, {w, d}, {s, d}};
}

std::vector<V2> pillars_footprint(const Draw& U) {
  const double w = U(7.0, 9.0), d = U(5.5, 7.0);
  return {{0, 0}, {w, 0}, {w, d}, {0, d}};
}

// The hard rooms: one wall drifts 1-2 degrees off parallel (its far corner moves).
double drift(const Draw& U) {
  // (One expression, as it always was: the compiler's order of its two draws
  // is part of every hard room's random stream.)
  return std::tan(U(1.0, 2.0) * kPi / 180) * (U(0, 1) < 0.5 ? -1 : 1);
}

std::vector<V2> office_footprint(const Draw& U) {
  const double drift_ = drift(U);
  const double w = U(3.2, 4.4), d = U(2.7, 3.5);
  return {{0, 0}, {w, 0}, {w + drift_ * d, d}, {0, d}};
}

std::vector<V2> corridor_footprint(const Draw& U) {
  const double drift_ = drift(U);
  const double w = U(4.5, 6.0), d = U(3.6, 4.8);
  return {{0, 0}, {w, 0}, {w + drift_ * d, d}, {0, d}};
}

// An alcove joined to the room by a wide opening in the far wall.
std::vector<V2> alcove_footprint(const Draw& U) {
  const double drift_ = drift(U);
  const double w = U(5.0, 6.5), d = U(3.8, 5.0);
  const double aw = U(1.8, 2.6), ad = U(1.1, 1.7), ax = U(0.8, w - aw - 0.8);
  return {{0, 0},  {w, 0}, {w + drift_ * d, d}, {ax + aw, d}, {ax + aw, d + ad}, {ax, d + ad},
          {ax, d}, {0, d}};
}

// A hall of 9-10 x 14-16 m, as real scans show it, with two pilasters
// (0.25-0.35 m deep, 0.4-0.6 m wide) along one long wall: long walls, small
// real steps, and the clutter of short pieces a scan this size makes.
std::vector<V2> hall_footprint(const Draw& U) {
  const double w = U(9.0, 10.0), d = U(14.0, 16.0);
  std::vector<V2> f = {{0, 0}, {w, 0}};
  for (double z0 : {U(3.5, 5.0), U(9.0, 11.0)}) {
    const double deep = U(0.25, 0.35), wide = U(0.4, 0.6);
    for (const V2& p : {V2(w, z0), V2(w - deep, z0), V2(w - deep, z0 + wide), V2(w, z0 + wide)})
      f.push_back(p);
  }
  f.push_back({w, d});
  f.push_back({0, d});
  return f;
}

// rect, l-shape, angled, pillars: fully seen rooms; office, corridor,
// alcove: rooms as real scans show them (LayoutKind::hard).
const LayoutKind kKinds[] = {
    {"rect", rect_footprint},
    {"l-shape", l_footprint},
    {"angled", angled_footprint},
    {"pillars", pillars_footprint, false, true},
    {"office", office_footprint, true, false, false, false, 2, 9, 0.6, 1.0, false},
    {"corridor", corridor_footprint, true, false, true},
    {"alcove", alcove_footprint, true, false, false, true},
    {"hall", hall_footprint, true, false, false, false, 4, 4, 0.4, 0.8, true, false},
};

class LayoutBuilder {
 public:
  LayoutBuilder(const SynthOptions& o, std::mt19937_64& rng)
      : opt_(o), kind_(layout_kind(o.layout)), rng_(rng) {}

  Layout build() {
    Layout L;
    L.footprint = kind_.footprint([this](double a, double c) { return U(a, c); });
    L.height = U(2.5, 3.0);
    layout_ = &L;
    if (kind_.pillars) {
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

  void redraw_coverage(Layout& L) {
    layout_ = &L;
    L.wall_holes.clear();
    L.floor_holes.clear();
    L.ceiling_holes.clear();
    L.fragments.clear();
    if (hard()) floor_patches();
    if (opt_.holes) make_holes();
    if (opt_.hallucinations) make_fragments();
  }

 private:
  bool hard() const { return kind_.hard; }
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
    const size_t door = kind_.door ? (band + 2) % n : n;
    if (door < n) place_door(door);
    if (kind_.window) place_window(window_wall(band, door));
    for (size_t e = 0; e < n; ++e) {
      const double len = (fp[(e + 1) % n] - fp[e]).norm();
      if (len < 1.5 || e == door) continue;
      if (e == band)
        place_run(e, 0.05, len - 0.05, U(1.8, 2.0), "wardrobe");
      else if (U(0, 1) < 0.6)
        place_run(e, U(0.1, 0.4), len * U(0.55, 0.85), under_window(e, U(0.8, 2.3)), "cabinet");
    }
    const int desks = kind_.desks > 0 ? kind_.desks : 1 + int(U(0, 2));
    for (int i = 0; i < desks; ++i) place_table(i % 2 ? "desk" : "table");
    floor_patches();
  }

  // Floors seen only in part: large unseen patches (under rugs, clutter, never
  // looked at). The office's floor is barely seen: far less than its ceiling.
  void floor_patches() {
    for (int i = 0; i < kind_.floor_patches; ++i)
      layout_->floor_holes.push_back({random_point(), U(kind_.patch_r0, kind_.patch_r1)});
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

  // The window's wall: two on from the furniture band, or the next one on
  // long enough for a window of kMinWindow with 0.5 m of wall either side.
  size_t window_wall(size_t band, size_t door) const {
    const auto& fp = layout_->footprint;
    const size_t n = fp.size();
    for (size_t k = 0; k < n; ++k) {
      const size_t e = (band + 2 + k) % n;
      if (e != band && e != door && (fp[(e + 1) % n] - fp[e]).norm() >= kMinWindow + 1.0) return e;
    }
    return (band + 2) % n;
  }

  // A window 1.0-1.6 m wide (narrower on a short wall, none on a wall too
  // short for kMinWindow: a slit is no window a person would draw).
  void place_window(size_t e) {
    const auto& fp = layout_->footprint;
    const double len = (fp[(e + 1) % fp.size()] - fp[e]).norm();
    Window w;
    w.wall = e;
    w.width = std::min(U(1.0, 1.6), len - 1.0);
    w.t = U(0.5, len - 0.5 - w.width);
    w.sill = U(0.8, 1.0);
    w.head = U(1.9, 2.1);
    if (w.width >= kMinWindow) layout_->windows.push_back(w);
  }

  // Furniture against a window's wall stands under its sill (a sideboard, not
  // a wardrobe in front of the glass): a window hidden whole is no window a
  // scan, or a person reading it, could find.
  double under_window(size_t e, double height) const {
    for (const Window& w : layout_->windows)
      if (w.wall == e) height = std::min(height, w.sill - 0.1);
    return height;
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
    if (kind_.big_ceiling_hole) layout_->ceiling_holes.push_back({at, big});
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
  const LayoutKind& kind_;
  std::mt19937_64& rng_;
  Layout* layout_ = nullptr;
};

}  // namespace

const LayoutKind& layout_kind(const std::string& name) {
  for (const LayoutKind& k : kKinds)
    if (name == k.name) return k;
  std::string names;
  for (const LayoutKind& k : kKinds) names += std::string(names.empty() ? "" : ", ") + k.name;
  throw std::invalid_argument("unknown layout '" + name + "' (expected " + names + ")");
}

std::vector<std::string> layout_names(bool hard) {
  std::vector<std::string> out;
  for (const LayoutKind& k : kKinds)
    if (k.hard == hard && k.in_suites) out.push_back(k.name);
  return out;
}

std::vector<std::string> all_layout_names() {
  std::vector<std::string> out;
  for (const LayoutKind& k : kKinds) out.push_back(k.name);
  return out;
}

Layout build_layout(const SynthOptions& opt, std::mt19937_64& rng) {
  return LayoutBuilder(opt, rng).build();
}

void redraw_coverage(Layout& L, const SynthOptions& opt, std::mt19937_64& rng) {
  LayoutBuilder(opt, rng).redraw_coverage(L);
}

}  // namespace holo::synth
