#include "short_walls.h"

#include <cmath>
#include <optional>

#include "polygon2d.h"

namespace holo {
namespace {

double cross(const V2& a, const V2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Where the line through a, b meets the line through c, d; none when they are
// (nearly) parallel or either has no length.
std::optional<V2> meet(const V2& a, const V2& b, const V2& c, const V2& d) {
  const V2 u = b - a, v = d - c;
  const double den = cross(u, v);
  if (u.norm() < 1e-9 || v.norm() < 1e-9 || std::abs(den) < 1e-9 * u.norm() * v.norm())
    return std::nullopt;
  return a + u * (cross(c - a, v) / den);
}

bool segments_cross(const V2& a, const V2& b, const V2& c, const V2& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 &&
         d4 != 0;
}

// No two edges that do not share a corner cross, and it still turns the same way.
bool simple(const Ring& r, double area_before) {
  const size_t n = r.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      if (segments_cross(r[i], r[(i + 1) % n], r[j], r[(j + 1) % n])) return false;
    }
  const double a = signed_area(r);
  return std::isfinite(a) && (a > 0) == (area_before > 0) && a != 0;
}

// The shortest edge under min_wall not already found unmergeable, or n.
size_t shortest(const Ring& r, double min_wall, const std::vector<bool>& stays) {
  size_t best = r.size();
  double len = min_wall;
  for (size_t i = 0; i < r.size(); ++i) {
    const double l = (r[(i + 1) % r.size()] - r[i]).norm();
    if (l < len && !stays[i]) len = l, best = i;
  }
  return best;
}

}  // namespace

void merge_short_walls(RoomShape& s, double min_wall) {
  std::vector<bool> stays(s.polygon.size(), false);
  while (min_wall > 0 && s.polygon.size() > 3) {
    Ring& r = s.polygon;
    const size_t n = r.size(), i = shortest(r, min_wall, stays);
    if (i == n) return;
    const size_t j = (i + 1) % n, before = (i + n - 1) % n, after = (j + 1) % n;
    const V2 mid = (r[i] + r[j]) / 2;
    const auto m = meet(r[before], r[i], r[j], r[after]);
    Ring next = r;
    // The merged corner takes edge i's end's place, edge i and its start go.
    next[j] = m && (*m - mid).norm() <= min_wall ? *m : mid;
    next.erase(next.begin() + long(i));
    if (!simple(next, signed_area(r))) {
      stays[i] = true;
      continue;
    }
    r = std::move(next);
    s.line.erase(s.line.begin() + long(i));
    stays.erase(stays.begin() + long(i));
    s.area = std::abs(signed_area(r));
  }
}

}  // namespace holo
