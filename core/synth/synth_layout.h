// A synthetic room's layout, drawn from one random stream before any surface
// is cut: footprint, height, furniture, pillars, doors, windows, holes and
// floating fragments, in the room frame (floor at y = 0, footprint in x, z).
// Internal to synth/: synth_room.h is the interface.
#pragma once

#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "geometry.h"
#include "polygon2d.h"
#include "synth_room.h"

namespace holo::synth {

constexpr double kPi = 3.14159265358979323846;

inline double polygon_area(const std::vector<V2>& p) {
  return std::abs(signed_area(p));
}

inline bool inside_polygon(const std::vector<V2>& poly, const V2& q) {
  return point_in_ring(poly, q);
}

inline double distance_to_boundary(const std::vector<V2>& poly, const V2& q) {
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

// A uniform draw in [a, b) from the layout's stream.
using Draw = std::function<double(double a, double b)>;

// What makes each layout what it is: one row per name (synth_layout.cpp).
struct LayoutKind {
  const char* name;
  std::vector<V2> (*footprint)(const Draw& U);
  // Rooms as real scans show them: furniture runs hiding walls, desks,
  // floors seen in part (the rest have tables and cabinets instead).
  bool hard = false;
  bool pillars = false;                   // 3-4 pillars
  bool door = false;                      // a door onto a corridor seen through it
  bool window = false;                    // a window in the wall across from the furniture band
  int desks = 0;                          // hard rooms' desks; 0: one or two at random
  int floor_patches = 2;                  // hard rooms' large unseen floor patches...
  double patch_r0 = 0.4, patch_r1 = 0.8;  // ...of these radii, m
  bool big_ceiling_hole = true;           // a large unseen area of the ceiling
  // In the suites' lists (synth_layouts, synth_hard_layouts): the hall is not
  // yet, as the layout misses its pilasters (issue 26); `synth` makes it.
  bool in_suites = true;
};

// Throws std::invalid_argument naming the layouts for an unknown name.
const LayoutKind& layout_kind(const std::string& name);
std::vector<std::string> layout_names(bool hard);
std::vector<std::string> all_layout_names();  // every layout, in the suites or not

Layout build_layout(const SynthOptions& opt, std::mt19937_64& rng);
// The random stream a room's layout is drawn from (synth_room's, and a
// test's that rebuilds the layout alone).
inline std::mt19937_64 layout_stream(const SynthOptions& opt) {
  return std::mt19937_64(opt.seed * 7919ull + 17);
}

// Another session's coverage of the same room: its unseen patches (walls,
// floor, ceiling; a hard room's large floor patches) and its fragments drawn
// anew from `rng`; the room itself (footprint, furniture, openings) kept.
void redraw_coverage(Layout& L, const SynthOptions& opt, std::mt19937_64& rng);

}  // namespace holo::synth
