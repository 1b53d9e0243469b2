// Written by hand: a small occupancy grid per wall (along x height) and runs
// of empty columns in it; no library does this.
#include "openings.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "ids.h"

namespace holo {
namespace {

// Where one wall was seen: cells of OpeningOptions::cell along it and up it.
struct WallGrid {
  double step = 0.05;  // m
  int nt = 0, nh = 0;
  std::vector<uint8_t> seen;
  bool at(int t, int h) const {
    return t >= 0 && h >= 0 && t < nt && h < nh && seen[size_t(h * nt + t)];
  }
  // Any seen cell in column t between heights h0 and h1 (m).
  bool any(int t, double h0, double h1) const {
    for (int h = int(h0 / step); h < int(h1 / step); ++h)
      if (at(t, h)) return true;
    return false;
  }
};

struct EdgeFrame {
  V2 a, dir, inward;
  double length;
};

EdgeFrame frame(const Ring& poly, size_t i) {
  const V2 a = poly[i], b = poly[(i + 1) % poly.size()];
  const V2 dir = (b - a).normalized();
  return {a, dir, V2(-dir.y(), dir.x()), (b - a).norm()};  // counter-clockwise: left is in
}

WallGrid grid_of(const EdgeFrame& f, const std::vector<WallPoint>& pts, double height, double near,
                 double step, double facing) {
  WallGrid g;
  g.step = step;
  g.nt = int(std::ceil(f.length / step));
  g.nh = int(std::ceil(height / step));
  g.seen.assign(size_t(g.nt) * size_t(g.nh), 0);
  for (const WallPoint& w : pts) {
    if (std::abs((w.p - f.a).dot(f.inward)) > near || std::abs(w.n.dot(f.inward)) < facing)
      continue;
    const int t = int(std::floor((w.p - f.a).dot(f.dir) / step)), h = int(std::floor(w.h / step));
    if (t >= 0 && h >= 0 && t < g.nt && h < g.nh) g.seen[size_t(h * g.nt + t)] = 1;
  }
  return g;
}

// Something tall standing in front of the wall over [t0, t1] (a wardrobe, not
// a table): vertical points front_near-front_far inside the room facing like
// the wall, between front_low and front_high, over front_tall of height (1 m:
// ten 10 cm bands).
bool occluded(const EdgeFrame& f, const std::vector<WallPoint>& pts, double t0, double t1,
              const OpeningOptions& o) {
  const double facing = o.facing();
  std::set<int> heights;  // bands of front_band
  for (const WallPoint& w : pts) {
    const double d = (w.p - f.a).dot(f.inward), t = (w.p - f.a).dot(f.dir);
    if (d > o.front_near && d < o.front_far && t > t0 && t < t1 && w.h > o.front_low &&
        w.h < o.front_high && std::abs(w.n.dot(f.inward)) > facing)
      heights.insert(int(w.h / o.front_band));
  }
  return double(heights.size()) >= std::round(o.front_tall / o.front_band);
}

// Doors: runs of columns empty from the floor to the clear height, between
// the door widths, with the wall seen beside them.
void find_doors(const EdgeFrame& f, const WallGrid& g, const std::vector<WallPoint>& pts,
                double height, const OpeningOptions& o, size_t edge, const std::string& wall,
                std::vector<Opening>& out) {
  const double clear = o.door_clear_height, step = g.step, low = o.door_floor;
  const int jamb = int(std::lround(o.door_jamb / step));  // cells past the gap's last empty one
  for (int t = 0; t < g.nt;) {
    if (g.any(t, low, clear)) {
      ++t;
      continue;
    }
    int e = t;
    while (e < g.nt && !g.any(e, low, clear)) ++e;
    const double w = (e - t) * step;
    const bool jambs = g.any(std::max(0, t - jamb - 1), low, clear) &&
                       g.any(std::min(g.nt - 1, e + jamb), low, clear);
    if (w >= o.door_min_width && w <= o.door_max_width && jambs &&
        !occluded(f, pts, t * step, e * step, o)) {
      // The head: the lowest wall seen above the gap (the lintel), else the ceiling.
      double head = height;
      for (int c = t; c < e; ++c)
        for (int h = int(clear / step); h < g.nh; ++h)
          if (g.at(c, h)) {
            head = std::min(head, h * step);
            break;
          }
      // The jambs' own cells are half seen: the door spans half a cell into each.
      out.push_back({"", OpeningKind::kDoor, wall, edge, (t - 0.5) * step, w + step, 0.0, head});
    }
    t = e;
  }
}

// The longest run of unseen cells in column t with seen wall below it (above
// the lowest sill) and above it, as (sill, head) heights; false when none is
// as tall as a window. The longest, not the first: a sparse scan leaves
// single unseen cells in the wall below a window, which the first run would
// take for the hole.
bool hole_in(const WallGrid& g, const OpeningOptions& o, int t, double& sill, double& head) {
  int h = int(o.window_min_sill / g.step);
  while (h < g.nh && !g.at(t, h)) ++h;  // the wall below the hole
  int best = 0, best_start = 0;
  while (h < g.nh) {
    while (h < g.nh && g.at(t, h)) ++h;
    const int s = h;
    while (h < g.nh && !g.at(t, h)) ++h;
    if (h < g.nh && h - s > best) best = h - s, best_start = s;  // seen above it too
  }
  if (best < int(o.window_min_height / g.step)) return false;
  sill = best_start * g.step;
  head = (best_start + best) * g.step;
  return true;
}

// The share of cells [t0, t1) x [k0, k1) seen (the ranges clipped to the grid).
double seen_share(const WallGrid& g, int t0, int t1, int k0, int k1) {
  int cells = 0, seen = 0;
  for (int t = std::max(0, t0); t < std::min(g.nt, t1); ++t)
    for (int k = std::max(0, k0); k < std::min(g.nh, k1); ++k) ++cells, seen += g.at(t, k);
  return cells ? double(seen) / cells : 0.0;
}

int cell_of(const WallGrid& g, double height) {
  return int(std::lround(height / g.step));
}

// A window is a rectangle: nearly all of it unseen, its corners too (about
// pi / 4 of a round patch's box is unseen, its corners seen), and the wall
// seen in the columns beside it and the rows under its sill and over its head
// (round a patch's middle the patch goes on, narrower). HoloLens leaves round
// unseen patches in walls, up to window_patch across: these tell them apart.
bool window_shaped(const WallGrid& g, const OpeningOptions& o, int t0, int t1, double sill,
                   double head) {
  const int k0 = cell_of(g, sill), k1 = cell_of(g, head);
  if (1 - seen_share(g, t0, t1, k0, k1) < o.window_glass) return false;
  const int b = std::max(1, int(std::lround(o.window_frame_band / g.step)));  // 2 cells
  std::array<double, 4> sides = {
      seen_share(g, t0 - b, t0, k0 + b, k1 - b), seen_share(g, t1, t1 + b, k0 + b, k1 - b),
      seen_share(g, t0 + 1, t1 - 1, k0 - b, k0), seen_share(g, t0 + 1, t1 - 1, k1, k1 + b)};
  std::sort(sides.begin(), sides.end());
  // A hole larger than any round patch is no patch: one of its sides may
  // have a patch (or the shadow of furniture under the sill) run into it.
  const bool large = std::max(t1 - t0, k1 - k0) * g.step > o.window_patch;
  const bool frame = large ? sides[1] >= o.window_frame && sides[0] >= o.window_open_side
                           : sides[0] >= o.window_frame;
  const double corners =
      (seen_share(g, t0, t0 + b, k0, k0 + b) + seen_share(g, t1 - b, t1, k0, k0 + b) +
       seen_share(g, t0, t0 + b, k1 - b, k1) + seen_share(g, t1 - b, t1, k1 - b, k1)) /
      4;
  return frame && corners <= o.window_corners;
}

struct Hole {
  bool any = false;
  double sill = 0, head = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The run [t, e)'s window: sill and head the medians of its columns' holes,
// or, where that rectangle is not window-shaped (a patch run into the top of
// a few columns lifts the median head), the tallest pair of the columns' own
// sills and heads that is, of rectangles larger than a patch (a small one has
// its own medians or nothing). False when none is.
bool window_over(const WallGrid& g, const OpeningOptions& o, int t, int e,
                 const std::vector<Hole>& holes, double& sill, double& head) {
  std::vector<double> sills, heads;
  for (int k = t; k < e; ++k)
    if (holes[size_t(k)].any)
      sills.push_back(holes[size_t(k)].sill), heads.push_back(holes[size_t(k)].head);
  sill = median(sills), head = median(heads);
  if (window_shaped(g, o, t, e, sill, head)) return true;
  for (auto* v : {&sills, &heads}) {  // each height once
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  std::vector<std::pair<double, double>> pairs;
  for (double s : sills)
    for (double h : heads)
      if (h - s >= o.window_min_height && std::max(h - s, (e - t) * g.step) > o.window_patch)
        pairs.push_back({s, h});
  std::sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) {
    return std::pair(a.second - a.first, a.first) > std::pair(b.second - b.first, b.first);
  });
  for (const auto& [s, h] : pairs)
    if (window_shaped(g, o, t, e, s, h)) {
      sill = s, head = h;
      return true;
    }
  return false;
}

// Windows: from each column with a hole (its sill above the lowest), the run
// grows while the next column is empty over the first one's hole (less a cell
// at each end: a hole's ends are ragged on a sparse scan); kept when a
// window-shaped rectangle spans it (window_over).
void find_windows(const WallGrid& g, const OpeningOptions& o, size_t edge, const std::string& wall,
                  std::vector<Opening>& out) {
  std::vector<Hole> holes(size_t(g.nt));
  for (int t = 0; t < g.nt; ++t) {
    Hole& c = holes[size_t(t)];
    c.any = hole_in(g, o, t, c.sill, c.head) && c.sill >= o.window_min_sill;
  }
  for (int t = 0; t < g.nt;) {
    if (!holes[size_t(t)].any) {
      ++t;
      continue;
    }
    const int k0 = cell_of(g, holes[size_t(t)].sill) + 1,
              k1 = cell_of(g, holes[size_t(t)].head) - 1;
    int e = t + 1;
    while (e < g.nt && seen_share(g, e, e + 1, k0, k1) <= o.window_column) ++e;
    double sill = 0, head = 0;
    if ((e - t) * g.step >= o.window_min_width && window_over(g, o, t, e, holes, sill, head))
      out.push_back(
          {"", OpeningKind::kWindow, wall, edge, t * g.step, (e - t) * g.step, sill, head});
    t = e;
  }
}

}  // namespace

std::vector<Opening> find_openings(const Ring& polygon, const std::vector<OutlineEdge>& edges,
                                   const std::vector<WallPoint>& pts, double room_height,
                                   double near, const OpeningOptions& o) {
  std::vector<Opening> out;
  for (size_t i = 0; i < polygon.size(); ++i) {
    if (edges[i].kind == EdgeKind::kGap) continue;
    const EdgeFrame f = frame(polygon, i);
    const WallGrid g = grid_of(f, pts, room_height, near, o.cell, o.facing());
    find_doors(f, g, pts, room_height, o, i, edges[i].label, out);
    find_windows(g, o, i, edges[i].label, out);
  }
  size_t doors = 0, windows = 0;
  for (Opening& o : out)
    o.id = o.door() ? make_id(IdKind::kDoor, ++doors) : make_id(IdKind::kWindow, ++windows);
  return out;
}

}  // namespace holo
