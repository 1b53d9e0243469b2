#include "room_prism.h"

#include <algorithm>
#include <map>
#include <tuple>

#include "error.h"
#include "triangulate.h"

namespace holo {
namespace {

// The mesh under construction: vertices shared by their exact coordinates.
class Builder {
 public:
  uint32_t vertex(const V2& xz, double y) {
    const auto key = std::make_tuple(xz.x(), y, xz.y());
    const auto [it, fresh] = index_.emplace(key, uint32_t(m.vertices.size()));
    if (fresh) m.vertices.emplace_back(float(xz.x()), float(y), float(xz.y()));
    return it->second;
  }
  uint32_t group(const std::string& name) {
    auto it = std::find(m.group_names.begin(), m.group_names.end(), name);
    if (it != m.group_names.end()) return uint32_t(it - m.group_names.begin());
    m.group_names.push_back(name);
    return uint32_t(m.group_names.size() - 1);
  }
  void triangle(uint32_t a, uint32_t b, uint32_t c, uint32_t g) {
    m.triangles.push_back({a, b, c});
    m.triangle_group.push_back(g);
  }
  Mesh m;

 private:
  std::map<std::tuple<double, double, double>, uint32_t> index_;
};

// A point along edge i at t metres from its first corner; the corners exactly.
V2 along(const Ring& poly, size_t i, double t) {
  const V2 a = poly[i], b = poly[(i + 1) % poly.size()];
  const double len = (b - a).norm();
  if (t <= 0) return a;
  if (t >= len) return b;
  return a + (b - a) * (t / len);
}

// The floor (or ceiling) ring: the corners and, on each edge, the ends of the
// openings that touch this level.
Ring level_ring(const Ring& poly, const std::vector<PrismOpening>& ops, bool at_floor,
                double height) {
  Ring r;
  for (size_t i = 0; i < poly.size(); ++i) {
    r.push_back(poly[i]);
    std::vector<double> ts;
    for (const auto& o : ops)
      if (o.edge == i && (at_floor ? o.sill <= 0 : o.head >= height)) {
        ts.push_back(o.offset);
        ts.push_back(o.offset + o.width);
      }
    std::sort(ts.begin(), ts.end());
    for (double t : ts) r.push_back(along(poly, i, t));
  }
  return r;
}

void cap(Builder& b, const Ring& ring, double y, bool floor) {
  const Triangulation2 t = triangulate_rings({ring});
  if (t.points.size() != ring.size()) throw Error("the floor polygon crosses itself");
  const uint32_t g = b.group(floor ? "floor" : "ceiling");
  for (const auto& tri : t.triangles) {
    const uint32_t p = b.vertex(t.points[tri[0]], y), q = b.vertex(t.points[tri[1]], y),
                   r = b.vertex(t.points[tri[2]], y);
    // Counter-clockwise in (x, z) faces down (-y): right for the floor seen from outside.
    if (floor)
      b.triangle(p, q, r, g);
    else
      b.triangle(p, r, q, g);
  }
}

// One wall: the rectangle [0, len] x [y0, y1] in (t, y), openings cut out of
// it (a door touching the floor notches its outline, a window is a hole),
// triangulated; then each opening's own rectangle.
void wall(Builder& b, const Ring& poly, size_t i, const std::string& label,
          const std::vector<PrismOpening>& ops, double y0, double y1) {
  const double len = (poly[(i + 1) % poly.size()] - poly[i]).norm(), h = y1 - y0;
  std::vector<PrismOpening> mine;
  for (const auto& o : ops)
    if (o.edge == i) mine.push_back(o);
  std::sort(mine.begin(), mine.end(), [](auto& a, auto& c) { return a.offset < c.offset; });
  Ring outer = {V2(0, 0)};
  std::vector<Ring> rings;
  for (const auto& o : mine) {
    const double s = std::max(0.0, o.sill), t = std::min(h, o.head);
    const Ring rect = {V2(o.offset, s), V2(o.offset + o.width, s), V2(o.offset + o.width, t),
                       V2(o.offset, t)};
    if (s <= 0) {  // a door: the wall's outline goes round it
      for (const V2& p :
           {V2(o.offset, 0), V2(o.offset, t), V2(o.offset + o.width, t), V2(o.offset + o.width, 0)})
        outer.push_back(p);
    } else {
      rings.push_back(rect);
    }
  }
  for (const V2& p : {V2(len, 0), V2(len, h), V2(0, h)}) outer.push_back(p);
  rings.insert(rings.begin(), outer);
  auto put = [&](const Triangulation2& t, uint32_t g) {
    for (const auto& tri : t.triangles) {
      uint32_t v[3];
      for (int k = 0; k < 3; ++k) {
        const V2 q = t.points[tri[k]];  // exact: the ceiling's own height at the top
        v[k] = b.vertex(along(poly, i, q.x()), q.y() >= h ? y1 : y0 + q.y());
      }
      b.triangle(v[0], v[2], v[1], g);  // clockwise in (t, y): facing out of the room
    }
  };
  put(triangulate_rings(rings), b.group(label));
  for (const auto& o : mine) {
    const double s = std::max(0.0, o.sill), t = std::min(h, o.head);
    put(triangulate_rings({{V2(o.offset, s), V2(o.offset + o.width, s), V2(o.offset + o.width, t),
                            V2(o.offset, t)}}),
        b.group(o.id));
  }
}

}  // namespace

Mesh room_prism(const Ring& polygon, const std::vector<std::string>& edge_labels, double y0,
                double y1, const std::vector<PrismOpening>& openings) {
  Builder b;
  cap(b, level_ring(polygon, openings, true, y1 - y0), y0, true);
  cap(b, level_ring(polygon, openings, false, y1 - y0), y1, false);
  for (size_t i = 0; i < polygon.size(); ++i) wall(b, polygon, i, edge_labels[i], openings, y0, y1);
  return b.m;
}

}  // namespace holo
