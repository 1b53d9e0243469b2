#include "outline_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace holo::testing {

double polygon_iou(const Ring& a, const Ring& b) {
  V2 lo = a[0], hi = a[0];
  for (const Ring* r : {&a, &b})
    for (const V2& p : *r) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double cell = 0.01;
  size_t both = 0, either = 0;
  for (double y = lo.y() + cell / 2; y < hi.y(); y += cell)
    for (double x = lo.x() + cell / 2; x < hi.x(); x += cell) {
      const bool ia = point_in_ring(a, V2(x, y)), ib = point_in_ring(b, V2(x, y));
      both += ia && ib;
      either += ia || ib;
    }
  return either ? double(both) / double(either) : 0;
}

Ring corners_of(const Ring& r, double min_turn_deg) {
  Ring out;
  const double c = std::cos(min_turn_deg * 3.14159265358979323846 / 180);
  for (size_t i = 0; i < r.size(); ++i) {
    const V2 p = r[(i + r.size() - 1) % r.size()], q = r[i], n = r[(i + 1) % r.size()];
    if ((q - p).normalized().dot((n - q).normalized()) < c) out.push_back(q);
  }
  return out;
}

OutlineScore score_outline(const Ring& found, const Ring& truth, double radius) {
  OutlineScore s;
  s.iou = polygon_iou(found, truth);
  const Ring f = corners_of(found), t = corners_of(truth);
  s.corners = f.size();
  s.true_corners = t.size();
  std::vector<bool> used(t.size(), false);
  for (const V2& c : f) {
    size_t best = t.size();
    for (size_t k = 0; k < t.size(); ++k)
      if (!used[k] && (t[k] - c).norm() < radius &&
          (best == t.size() || (t[k] - c).norm() < (t[best] - c).norm()))
        best = k;
    if (best < t.size()) {
      used[best] = true;
      ++s.matched;
    }
  }
  return s;
}

std::string OutlineScore::describe() const {
  char b[160];
  std::snprintf(b, sizeof b, "IoU %.3f, corners %zu found / %zu true / %zu matched (F1 %.2f)", iou,
                corners, true_corners, matched, f1());
  return b;
}

}  // namespace holo::testing
