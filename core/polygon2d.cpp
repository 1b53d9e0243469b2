#include "polygon2d.h"

#include <algorithm>
#include <cmath>

namespace holo {

double signed_area(const Ring& r) {
  double a = 0;
  for (size_t i = 0; i < r.size(); ++i) {
    const V2& u = r[i];
    const V2& v = r[(i + 1) % r.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * a;
}

V2 vertex_mean(const Ring& ring) {
  V2 c = V2::Zero();
  for (const V2& p : ring) c += p;
  return ring.empty() ? c : V2(c / double(ring.size()));
}

bool point_in_ring(const Ring& r, const V2& q) {
  bool in = false;
  for (size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
    const V2 &a = r[i], &b = r[j];
    if ((a.y() > q.y()) != (b.y() > q.y()) &&
        q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

double distance_to_segment(const V2& q, const V2& a, const V2& b) {
  const V2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - q).norm();
}

double distance_to_ring(const Ring& r, const V2& q) {
  double best = INFINITY;
  for (size_t i = 0; i < r.size(); ++i)
    best = std::min(best, distance_to_segment(q, r[i], r[(i + 1) % r.size()]));
  return best;
}

namespace {
void dp(const Ring& r, size_t i, size_t j, double tol, std::vector<bool>& keep) {
  double worst = -1;
  size_t at = i;
  for (size_t k = i + 1; k < j; ++k) {
    const double e = distance_to_segment(r[k], r[i], r[j % r.size()]);
    if (e > worst) worst = e, at = k;
  }
  if (worst > tol) {
    keep[at] = true;
    dp(r, i, at, tol, keep);
    dp(r, at, j, tol, keep);
  }
}
}  // namespace

Ring simplify_ring(const Ring& r, double tol) {
  if (r.size() <= 3) return r;
  // Split the closed ring at its vertex farthest from vertex 0.
  size_t far = 0;
  for (size_t k = 1; k < r.size(); ++k)
    if ((r[k] - r[0]).squaredNorm() > (r[far] - r[0]).squaredNorm()) far = k;
  std::vector<bool> keep(r.size(), false);
  keep[0] = keep[far] = true;
  dp(r, 0, far, tol, keep);
  dp(r, far, r.size(), tol, keep);
  Ring out;
  for (size_t k = 0; k < r.size(); ++k)
    if (keep[k]) out.push_back(r[k]);
  return out.size() >= 3 ? out : r;
}

Ring remove_collinear(const Ring& r, double tol) {
  Ring out = r;
  bool changed = true;
  while (changed && out.size() > 3) {
    changed = false;
    for (size_t i = 0; i < out.size() && out.size() > 3; ++i) {
      const V2& a = out[(i + out.size() - 1) % out.size()];
      const V2& b = out[(i + 1) % out.size()];
      if (distance_to_segment(out[i], a, b) < tol || (out[i] - a).norm() < tol) {
        out.erase(out.begin() + long(i));
        changed = true;
        --i;
      }
    }
  }
  return out;
}

Ring to_ring(const std::vector<Eigen::Vector2f>& pts) {
  Ring r;
  r.reserve(pts.size());
  for (const auto& p : pts) r.emplace_back(p.x(), p.y());
  return r;
}

Ring offset_ring(const Ring& ring, double d) {
  return offset_ring(ring, std::vector<double>(ring.size(), d));
}

Ring offset_ring(const Ring& ring, const std::vector<double>& d) {
  const size_t n = ring.size();
  Ring out(n);
  for (size_t i = 0; i < n; ++i) {
    const size_t h = (i + n - 1) % n;
    const V2& at = ring[i];
    const V2 d0 = (at - ring[h]).normalized(), d1 = (ring[(i + 1) % n] - at).normalized();
    // Outward normals of a counter-clockwise ring point right of each edge.
    const V2 n0(d0.y(), -d0.x()), n1(d1.y(), -d1.x());
    const double cross = d0.x() * d1.y() - d0.y() * d1.x();
    if (std::abs(cross) < 1e-6) {  // straight on: no corner to meet at
      out[i] = at + d[i] * n1;
      continue;
    }
    // prev + d[h] n0 + s d0 = at + d[i] n1 + t d1, solved for the point on the first offset line.
    const V2 p0 = at + d[h] * n0, p1 = at + d[i] * n1;
    const double s = ((p1 - p0).x() * d1.y() - (p1 - p0).y() * d1.x()) / cross;
    out[i] = p0 + s * d0;
  }
  return out;
}

}  // namespace holo
