#include "room_shape.h"

#include <cmath>
#include <numbers>

namespace holo {

// Two nearly parallel lines meeting at a shallow kink (a wall found twice, a
// degree apart) make one edge: the corner is dropped when it lies within 3 cm
// of the straight edge past it; the longer part's line stays.
void straighten(RoomShape& s, double angle_deg, double offset) {
  const double kink = std::cos(angle_deg * std::numbers::pi / 180);
  for (bool changed = true; changed && s.polygon.size() > 3;) {
    changed = false;
    for (size_t i = 0; i < s.polygon.size() && s.polygon.size() > 3; ++i) {
      const size_t n = s.polygon.size(), prev = (i + n - 1) % n, next = (i + 1) % n;
      const V2 a = s.polygon[prev], c = s.polygon[i], b = s.polygon[next];
      if ((c - a).normalized().dot((b - c).normalized()) < kink ||
          distance_to_segment(c, a, b) > offset)
        continue;
      s.line[prev] = (c - a).norm() >= (b - c).norm() ? s.line[prev] : s.line[i];
      s.polygon.erase(s.polygon.begin() + long(i));
      s.line.erase(s.line.begin() + long(i));
      changed = true;
    }
  }
}

// A jog shorter than min_step between two parallel walls (a wall found
// twice a centimetre apart, its two parts ending on a common cross line) is
// no step a person would draw: the shorter wall moves onto the longer's line,
// carried along the wall beyond it (which must run along the jog, so it
// stays straight). Both of the jog's corners go.
static bool remove_one_jog(RoomShape& s, double min_step, double parallel) {
  const size_t n = s.polygon.size();
  for (size_t i = 0; i < n && n > 5; ++i) {
    const size_t a = (i + n - 1) % n, b = (i + 1) % n, c = (i + 2) % n, d = (i + 3) % n;
    const V2 v = s.polygon[b] - s.polygon[i];  // the jog, edge i
    const V2 before = s.polygon[i] - s.polygon[a], after = s.polygon[c] - s.polygon[b];
    if (v.norm() >= min_step || v.norm() < 1e-12 || before.norm() < 1e-9 || after.norm() < 1e-9 ||
        before.normalized().dot(after.normalized()) < parallel)
      continue;
    const bool keep_before = before.norm() >= after.norm();
    // The wall carried along: past the shorter one, away from the jog.
    const V2 beyond =
        keep_before ? s.polygon[d] - s.polygon[c] : s.polygon[a] - s.polygon[(i + n - 2) % n];
    if (beyond.norm() < 1e-9 || std::abs(beyond.normalized().dot(v.normalized())) < parallel)
      continue;
    if (keep_before) {
      s.polygon[c] -= v;  // edge i+1 shifted onto edge i-1's line
      s.line[b] = s.line[a];
    } else {
      s.polygon[a] += v;  // edge i-1 shifted onto edge i+1's line
      s.line[a] = s.line[b];
    }
    const size_t lo = std::min(i, b), hi = std::max(i, b);
    s.polygon.erase(s.polygon.begin() + long(hi)), s.line.erase(s.line.begin() + long(hi));
    s.polygon.erase(s.polygon.begin() + long(lo)), s.line.erase(s.line.begin() + long(lo));
    return true;
  }
  return false;
}

void remove_jogs(RoomShape& s, double min_step, double parallel_deg) {
  const double parallel = std::cos(parallel_deg * std::numbers::pi / 180);
  while (min_step > 0 && remove_one_jog(s, min_step, parallel)) {
  }
}

}  // namespace holo
