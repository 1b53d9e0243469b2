#include "plan_snap.h"

#include <algorithm>
#include <cmath>

namespace holo {
namespace {

V2 perpendicular(const V2& d) {
  return V2(-d.y(), d.x());
}

double distance_to_line(const V2& p, const SnapLine& l) {
  return std::abs(perpendicular(l.dir).dot(p - l.point));
}

V2 project(const V2& p, const SnapLine& l) {
  return l.point + l.dir * l.dir.dot(p - l.point);
}

double cross(const V2& a, const V2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

std::vector<SnapLine> corner_snap_lines(const Ring& outline, size_t corner,
                                        const std::vector<V2>& directions,
                                        const std::vector<SnapLine>& walls) {
  std::vector<SnapLine> out;
  const size_t n = outline.size();
  if (n < 3 || corner >= n) return walls;
  const std::pair<size_t, const char*> neighbours[] = {{(corner + n - 1) % n, "previous"},
                                                       {(corner + 1) % n, "next"}};
  for (const auto& [k, name] : neighbours)
    for (const V2& d0 : directions) {
      if (d0.norm() < 1e-9) continue;
      const V2 d = d0.normalized();
      out.push_back({outline[k], d, std::string("in line with the ") + name + " corner"});
      out.push_back(
          {outline[k], perpendicular(d), std::string("square to the ") + name + " corner"});
    }
  out.insert(out.end(), walls.begin(), walls.end());
  return out;
}

Snapped snap_point(const V2& p, const std::vector<SnapLine>& lines, double reach) {
  std::vector<std::pair<double, size_t>> near;
  for (size_t i = 0; i < lines.size(); ++i)
    if (const double d = distance_to_line(p, lines[i]); d <= reach) near.emplace_back(d, i);
  std::sort(near.begin(), near.end());
  if (near.empty()) return {p, {}};
  const SnapLine& a = lines[near[0].second];
  for (size_t k = 1; k < near.size(); ++k) {
    const SnapLine& b = lines[near[k].second];
    const double s = cross(a.dir, b.dir);
    if (std::abs(s) < std::sin(20 * M_PI / 180)) continue;  // about parallel: no corner there
    const V2 meet = a.point + a.dir * (cross(b.point - a.point, b.dir) / s);
    if ((meet - p).norm() <= reach) return {meet, {a.what, b.what}};
    break;
  }
  return {project(p, a), {a.what}};
}

V2 snap_direction(const V2& from, const V2& to, const std::vector<V2>& directions, double max_deg) {
  const V2 v = to - from;
  const double len = v.norm();
  if (len < 1e-9) return to;
  double best = max_deg * M_PI / 180;
  V2 out = to;
  for (const V2& d0 : directions) {
    if (d0.norm() < 1e-9) continue;
    for (const V2& d : {d0.normalized(), perpendicular(d0.normalized())}) {
      const V2 u = d.dot(v) >= 0 ? d : V2(-d);
      const double angle = std::acos(std::clamp(u.dot(v) / len, -1.0, 1.0));
      if (angle <= best) best = angle, out = from + u * len;
    }
  }
  return out;
}

}  // namespace holo
