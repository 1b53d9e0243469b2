#include "room_polygon.h"

#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <unordered_map>

#include "error.h"

namespace holo {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Traits = CGAL::Arr_segment_traits_2<K>;
using Dcel = CGAL::Arr_face_extended_dcel<Traits, int>;  // face data: 1 = in the room
using Arr = CGAL::Arrangement_2<Traits, Dcel>;

V2 to_v2(const K::Point_2& p) {
  return V2(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
}
K::Point_2 to_point(const V2& p) {
  return K::Point_2(p.x(), p.y());
}
double line_distance(const WallLine& w, const V2& q) {
  const V2 r = q - w.point;
  return std::abs(r.x() * w.dir.y() - r.y() * w.dir.x());
}

// The footprint on a raster, grown by the margin: what "covered" means.
struct Raster {
  V2 origin;
  double cell;
  int nx, ny;
  std::vector<uint8_t> in;
  bool at(int i, int j) const {
    return i >= 0 && j >= 0 && i < nx && j < ny && in[size_t(j * nx + i)];
  }
  V2 centre(int i, int j) const { return origin + cell * V2(i + 0.5, j + 0.5); }
};

Raster rasterize(const Ring& fp, const V2& lo, const V2& hi, double cell, double margin) {
  Raster r{lo,
           cell,
           int(std::ceil((hi.x() - lo.x()) / cell)),
           int(std::ceil((hi.y() - lo.y()) / cell)),
           {}};
  r.in.assign(size_t(r.nx) * size_t(r.ny), 0);
  for (int j = 0; j < r.ny; ++j)
    for (int i = 0; i < r.nx; ++i) r.in[size_t(j * r.nx + i)] = point_in_ring(fp, r.centre(i, j));
  // Square dilation, separable: rows, then columns.
  const int k = int(std::ceil(margin / cell));
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<uint8_t> out(r.in.size(), 0);
    for (int j = 0; j < r.ny; ++j)
      for (int i = 0; i < r.nx; ++i) {
        bool any = false;
        for (int s = -k; s <= k && !any; ++s) any = pass == 0 ? r.at(i + s, j) : r.at(i, j + s);
        out[size_t(j * r.nx + i)] = any;
      }
    r.in.swap(out);
  }
  return r;
}

Ring face_ring(Arr::Face_const_handle f) {
  Ring ring;
  auto c = f->outer_ccb(), e = c;
  do ring.push_back(to_v2(e->source()->point()));
  while (++e != c);
  return ring;
}

// A footprint edge from near one wall's line to near another's, whose lines
// meet close by: the alpha shape cut the corner where the two walls meet.
bool cuts_corner(const std::vector<WallLine>& walls, const V2& a, const V2& b, double near) {
  const double len = (b - a).norm();
  if (len > 2.0) return false;
  for (const WallLine& u : walls)
    for (const WallLine& w : walls) {
      if (&u == &w || line_distance(u, a) > near || line_distance(w, b) > near) continue;
      const double den = u.dir.x() * w.dir.y() - u.dir.y() * w.dir.x();
      if (std::abs(den) < 0.2) continue;  // nearly parallel: no corner
      const V2 r = w.point - u.point;
      const double t = (r.x() * w.dir.y() - r.y() * w.dir.x()) / den;
      const V2 corner = u.point + t * u.dir;
      if ((corner - 0.5 * (a + b)).norm() < 0.75 * len) return true;
    }
  return false;
}

using Faces = std::unordered_map<const void*, double>;  // face -> area

struct Box2 {
  V2 lo, hi;
};

// The footprint's box, a metre larger on every side: it closes every cell near the room.
Box2 room_box(const Ring& footprint) {
  V2 lo = footprint[0], hi = footprint[0];
  for (const V2& p : footprint) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  return {lo - V2(1, 1), hi + V2(1, 1)};
}

// Footprint edges that no wall explains: a wall the scan barely saw. Each
// becomes a gap wall, extended a little so it meets its neighbours. Returns
// the gap lines; is_gap[i] marks fp's edge i -> i+1.
std::vector<WallLine> gap_walls(const std::vector<WallLine>& walls, const Ring& fp,
                                const RoomPolygonOptions& o, std::vector<bool>& is_gap,
                                RoomPolygon& out, std::vector<Traits::Segment_2>& segs) {
  std::vector<WallLine> gap_lines;
  is_gap.assign(fp.size(), false);
  for (size_t i = 0; i < fp.size(); ++i) {
    const V2 a = fp[i], b = fp[(i + 1) % fp.size()];
    // Explained when every point along it lies near some wall's line: along a
    // wall, or cutting a corner (the footprint's alpha shape rounds concave
    // corners). Along a wall the scan missed, its middle is far from all lines.
    bool explained = true;
    const int steps = std::max(2, int((b - a).norm() / 0.1));
    for (int k = 0; k <= steps && explained; ++k) {
      const V2 q = a + (b - a) * (double(k) / steps);
      double nearest = INFINITY;
      for (const WallLine& w : walls) nearest = std::min(nearest, line_distance(w, q));
      explained = nearest < o.gap_distance;
    }
    if (explained || cuts_corner(walls, a, b, o.gap_distance)) continue;
    const V2 dir = (b - a).normalized();
    gap_lines.push_back({"gap-" + std::to_string(gap_lines.size() + 1), a, dir});
    out.gaps.push_back({a, b});
    is_gap[i] = true;
    segs.emplace_back(to_point(a - o.gap_distance * dir), to_point(b + o.gap_distance * dir));
  }
  return gap_lines;
}

// Where the footprint passes from a gap to a stretch a wall explains, ties the
// vertex to the nearby wall lines, so the gap walls and the walls close the
// room between them even when they meet at a shallow angle.
void tie_gap_ends(const std::vector<WallLine>& walls, const Ring& fp,
                  const std::vector<bool>& is_gap, const RoomPolygonOptions& o,
                  std::vector<Traits::Segment_2>& segs) {
  for (size_t i = 0; i < fp.size(); ++i) {
    const bool in_gap = is_gap[(i + fp.size() - 1) % fp.size()], out_gap = is_gap[i];
    if (in_gap == out_gap) continue;
    const V2 v = fp[i];
    for (const WallLine& w : walls) {
      const double dist = line_distance(w, v);
      if (dist > 1.5 * o.gap_distance || dist < 1e-9) continue;
      const V2 foot = w.point + (v - w.point).dot(w.dir) * w.dir;
      segs.emplace_back(to_point(v), to_point(foot + 0.05 * (foot - v) / dist));
    }
  }
}

// The share of a cell the grown footprint covers, measured on its raster.
double cover_of(const Ring& ring, const Raster& ras) {
  V2 flo = ring[0], fhi = ring[0];
  for (const V2& p : ring) flo = flo.cwiseMin(p), fhi = fhi.cwiseMax(p);
  size_t total = 0, covered = 0;
  const int i0 = std::max(0, int((flo.x() - ras.origin.x()) / ras.cell)),
            i1 = std::min(ras.nx - 1, int((fhi.x() - ras.origin.x()) / ras.cell));
  const int j0 = std::max(0, int((flo.y() - ras.origin.y()) / ras.cell)),
            j1 = std::min(ras.ny - 1, int((fhi.y() - ras.origin.y()) / ras.cell));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      if (point_in_ring(ring, ras.centre(i, j))) {
        ++total;
        covered += ras.at(i, j);
      }
  if (total == 0) {  // thinner than a raster cell: its centroid decides
    V2 c = V2::Zero();
    for (const V2& p : ring) c += p;
    c /= double(ring.size());
    return ras.at(int((c.x() - ras.origin.x()) / ras.cell),
                  int((c.y() - ras.origin.y()) / ras.cell))
               ? 1.0
               : 0.0;
  }
  return double(covered) / double(total);
}

// Marks (data 1) the bounded cells covered more than min_cover; their areas.
Faces mark_room_cells(Arr& arr, const Raster& ras, double min_cover, RoomPolygon& out) {
  Faces area;
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    f->set_data(0);
    if (f->is_unbounded()) continue;
    ++out.cells;
    const Ring ring = face_ring(f);
    area[&*f] = std::abs(signed_area(ring));
    if (cover_of(ring, ras) > min_cover) f->set_data(1);
  }
  return area;
}

// Keeps only the largest connected group of room cells.
void keep_largest_group(Arr& arr, const Faces& area, RoomPolygon& out) {
  std::unordered_map<const void*, int> comp;
  std::vector<double> comp_area;
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    if (f->data() != 1 || comp.count(&*f)) continue;
    const int id = int(comp_area.size());
    comp_area.push_back(0);
    std::deque<Arr::Face_handle> q{f};
    comp[&*f] = id;
    while (!q.empty()) {
      auto g = q.front();
      q.pop_front();
      comp_area[size_t(id)] += area.at(&*g);
      auto c = g->outer_ccb(), e = c;
      do {
        auto n = e->twin()->face();
        if (n->data() == 1 && !comp.count(&*n)) {
          comp[&*n] = id;
          q.push_back(n);
        }
      } while (++e != c);
    }
  }
  if (comp_area.empty()) throw Error("no cell of the wall arrangement lies inside the footprint");
  const int best = int(std::max_element(comp_area.begin(), comp_area.end()) - comp_area.begin());
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    if (f->data() == 1 && comp[&*f] != best) f->set_data(0);
    out.cells_kept += f->data() == 1;
  }
}

// The room's boundary: loops of halfedges with the room on their side and not
// on the other. The largest loop, counter-clockwise, without collinear corners.
Ring boundary(Arr& arr) {
  std::unordered_map<const void*, std::vector<Arr::Halfedge_handle>> from;
  for (auto h = arr.halfedges_begin(); h != arr.halfedges_end(); ++h)
    if (h->face()->data() == 1 && h->twin()->face()->data() != 1) from[&*h->source()].push_back(h);
  std::vector<Ring> loops;
  std::unordered_map<const void*, bool> used;
  for (auto& [v, list] : from)
    for (auto h0 : list) {
      if (used[&*h0]) continue;
      Ring loop;
      auto h = h0;
      for (size_t guard = 0; guard < 100000; ++guard) {
        used[&*h] = true;
        loop.push_back(to_v2(h->source()->point()));
        auto it = from.find(&*h->target());
        if (it == from.end()) break;
        auto next = std::find_if(it->second.begin(), it->second.end(),
                                 [&](const Arr::Halfedge_handle& c) { return !used[&*c]; });
        if (next == it->second.end()) break;
        h = *next;
      }
      if (loop.size() >= 3) loops.push_back(std::move(loop));
    }
  if (loops.empty()) throw Error("the room's cells have no closed boundary");
  const auto largest =
      std::max_element(loops.begin(), loops.end(), [](const Ring& a, const Ring& b) {
        return std::abs(signed_area(a)) < std::abs(signed_area(b));
      });
  Ring polygon = remove_collinear(*largest, 1e-6);
  if (signed_area(polygon) < 0) std::reverse(polygon.begin(), polygon.end());
  return polygon;
}

// Each edge's label: the wall (or gap) line it lies on.
std::vector<std::string> edge_labels(const Ring& polygon, const std::vector<WallLine>& walls,
                                     const std::vector<WallLine>& gaps) {
  std::vector<std::string> labels;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const V2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    std::string label = "boundary";
    double best_d = 1e-4;
    for (const auto* lines : {&walls, &gaps})
      for (const WallLine& w : *lines) {
        const double dd = std::max(line_distance(w, a), line_distance(w, b));
        if (dd < best_d) best_d = dd, label = w.id;
      }
    labels.push_back(label);
  }
  return labels;
}

}  // namespace

RoomPolygon room_polygon(const std::vector<WallLine>& walls, const Ring& footprint,
                         const RoomPolygonOptions& o) {
  if (footprint.size() < 3) throw Error("no footprint to choose the room's cells from");
  const Box2 box = room_box(footprint);
  const double reach = (box.hi - box.lo).norm();
  RoomPolygon out;
  std::vector<Traits::Segment_2> segs;
  const V2 corners[4] = {box.lo, V2(box.hi.x(), box.lo.y()), box.hi, V2(box.lo.x(), box.hi.y())};
  for (int k = 0; k < 4; ++k)
    segs.emplace_back(to_point(corners[k]), to_point(corners[(k + 1) % 4]));
  for (const WallLine& w : walls)
    segs.emplace_back(to_point(w.point - reach * w.dir), to_point(w.point + reach * w.dir));
  const Ring fp = simplify_ring(footprint, 0.1);
  std::vector<bool> is_gap;
  const std::vector<WallLine> gap_lines = gap_walls(walls, fp, o, is_gap, out, segs);
  tie_gap_ends(walls, fp, is_gap, o, segs);
  Arr arr;
  CGAL::insert(arr, segs.begin(), segs.end());
  const Raster ras = rasterize(footprint, box.lo, box.hi, o.cell, o.margin);
  const Faces area = mark_room_cells(arr, ras, o.min_cover, out);
  keep_largest_group(arr, area, out);
  out.polygon = boundary(arr);
  out.labels = edge_labels(out.polygon, walls, gap_lines);
  return out;
}

}  // namespace holo
