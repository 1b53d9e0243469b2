#include "wall_ids.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "align_stage.h"
#include "ids.h"

namespace holo {
namespace {

using V2 = Eigen::Vector2d;

double cross(const V2& a, const V2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

struct Flat {
  V2 a, b;  // aligned (x, z)
};

Flat flat(const WallHint& h, const AlignOut& al) {
  const Vec3d a = al.to_aligned_frame(h.start), b = al.to_aligned_frame(h.end);
  return {{a.x(), a.z()}, {b.x(), b.z()}};
}

// How far apart two walls are (m, the smaller the better), or -1 when they
// are not one wall: another facing, another line or side by side.
double mismatch(const Flat& p, const Flat& q, const WallIdOptions& o) {
  const V2 dp = p.b - p.a, dq = q.b - q.a;
  const double lp = dp.norm(), lq = dq.norm();
  if (!std::isfinite(lp) || !std::isfinite(lq) || lp < 1e-9 || lq < 1e-9) return -1;
  const V2 up = dp / lp, uq = dq / lq;
  if (up.dot(uq) < std::cos(o.angle * std::numbers::pi / 180)) return -1;
  const double d1 = std::abs(cross(uq, (p.a + p.b) / 2 - q.a));
  const double d2 = std::abs(cross(up, (q.a + q.b) / 2 - p.a));
  if (std::max(d1, d2) > o.distance) return -1;
  const double s0 = uq.dot(p.a - q.a), s1 = uq.dot(p.b - q.a);
  const double shared = std::min(std::max(s0, s1), lq) - std::max(std::min(s0, s1), 0.0);
  const double shorter = std::min(lp, lq);
  if (shared < o.overlap * shorter) return -1;
  return (d1 + d2) / 2 + o.distance * (1 - shared / shorter);
}

}  // namespace

WallHint wall_hint(const Segment& wall, const AlignOut& al) {
  V2 a = wall.start, b = wall.end;
  if (cross(b - a, V2(wall.plane.normal.x(), wall.plane.normal.z())) < 0) std::swap(a, b);
  return {wall.id, al.to_scan(Vec3d(a.x(), 0, a.y())), al.to_scan(Vec3d(b.x(), 0, b.y()))};
}

std::vector<WallHint> assign_wall_ids(std::vector<Segment>& walls,
                                      const std::vector<WallHint>& known, const AlignOut& al,
                                      const WallIdOptions& o) {
  struct Pair {
    double score;
    size_t now, then;
  };
  std::vector<Pair> pairs;
  for (size_t i = 0; i < walls.size(); ++i) {
    const Flat now = flat(wall_hint(walls[i], al), al);
    for (size_t j = 0; j < known.size(); ++j) {
      const double m = mismatch(now, flat(known[j], al), o);
      if (m >= 0) pairs.push_back({m, i, j});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.score != b.score ? a.score < b.score
           : a.now != b.now   ? a.now < b.now
                              : a.then < b.then;
  });
  for (Segment& w : walls) w.id.clear();
  std::vector<bool> taken(known.size(), false);
  for (const Pair& p : pairs)
    if (walls[p.now].id.empty() && !taken[p.then]) {
      walls[p.now].id = known[p.then].id;
      taken[p.then] = true;
    }
  size_t next = 1;
  for (const WallHint& h : known) next = std::max(next, size_t(id_number(h.id)) + 1);
  std::vector<WallHint> now = known;
  for (Segment& w : walls) {
    if (w.id.empty()) w.id = make_id(IdKind::kWall, next++);
    keep_hint(now, wall_hint(w, al));
  }
  return now;
}

}  // namespace holo
