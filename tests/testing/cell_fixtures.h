// Small outlines and the wall lines along them that the geometry and
// room-cell tests draw on.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "layout/layout_lines.h"
#include "polygon2d.h"

namespace holo::testing {

// The axis-aligned rectangle [x0, x1] x [y0, y1], counter-clockwise.
inline Ring rect(double x0, double y0, double x1, double y1) {
  return {V2(x0, y0), V2(x1, y0), V2(x1, y1), V2(x0, y1)};
}

// An L: a 4 x 4 square without its 2 x 2 top-right quarter (area 12).
inline Ring l_shape() {
  return {V2(0, 0), V2(4, 0), V2(4, 2), V2(2, 2), V2(2, 4), V2(0, 4)};
}

// Lines along the edges of a ring, seen over their whole length (wall-1 ...).
inline std::vector<LayoutLine> walls_along(const Ring& r, std::vector<size_t> skip = {},
                                           bool high = true) {
  std::vector<LayoutLine> out;
  for (size_t i = 0; i < r.size(); ++i) {
    if (std::find(skip.begin(), skip.end(), i) != skip.end()) continue;
    const V2 a = r[i], b = r[(i + 1) % r.size()];
    LayoutLine l;
    l.source = LayoutLine::Source::kWall;
    l.wall = "wall-" + std::to_string(i + 1);
    l.point = a;
    l.dir = (b - a).normalized();
    l.t0 = 0;
    const size_t n = size_t(std::round((b - a).norm() / l.step));
    l.seen.assign(n, 1);
    l.high.assign(n, high ? 1 : 0);
    out.push_back(l);
  }
  return out;
}

// The footprint as a scan sees it: a few centimetres inside the walls.
inline Ring shrunk(const Ring& r, double by) {
  Ring out;
  for (size_t i = 0; i < r.size(); ++i) {
    const V2 p = r[(i + r.size() - 1) % r.size()], q = r[i], n = r[(i + 1) % r.size()];
    auto inward = [](V2 d) { return V2(-d.y(), d.x()).normalized(); };  // left of a CCW edge
    const V2 u = inward(q - p), v = inward(n - q);
    const V2 bis = (u + v).normalized();
    out.push_back(q + bis * (by / std::max(0.2, bis.dot(u))));
  }
  return out;
}

// Walls seen from inside (their front the ring's inside, CCW) and above eye height.
inline std::vector<LayoutLine> seen_from_inside(std::vector<LayoutLine> lines, double top = 2.4) {
  for (LayoutLine& l : lines) {
    l.front = l.normal();
    l.top = top;
    l.tall = top;
    l.support = double(std::count(l.seen.begin(), l.seen.end(), 1)) * l.step;
  }
  return lines;
}

}  // namespace holo::testing
