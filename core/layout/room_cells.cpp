// The room cells: the arrangement of the candidate lines built and
// measured, its inside cells grouped into rooms and walked into outlines.
// The raster (cell_raster.*), the sight marking (cell_sight.*), the labelling
// (cell_moves.cpp) and the outline's tidying (room_shape.*) have files of
// their own.
#include "room_cells.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "cell_arrangement.h"
#include "error.h"

namespace holo {
namespace cells {

// The part of a line inside the box [lo, hi], or false.
bool clip(const LayoutLine& l, const V2& lo, const V2& hi, V2& a, V2& b) {
  double t0 = -1e9, t1 = 1e9;
  for (int k = 0; k < 2; ++k) {
    if (std::abs(l.dir[k]) < 1e-12) {
      if (l.point[k] < lo[k] || l.point[k] > hi[k]) return false;
      continue;
    }
    double ta = (lo[k] - l.point[k]) / l.dir[k], tb = (hi[k] - l.point[k]) / l.dir[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t1 - t0 < 1e-6) return false;
  a = l.point + t0 * l.dir;
  b = l.point + t1 * l.dir;
  return true;
}

Cells::Cells(const std::vector<LayoutLine>& lines, const Ring& footprint, const CellOptions& o,
             const std::optional<V2>& viewpoint, const std::vector<ExtentBand>& extent,
             const FeetOutline& feet)
    : lines_(lines), o_(o), sight_(lines, o, viewpoint, extent, footprint) {
  V2 lo = footprint[0], hi = footprint[0];
  for (const V2& p : footprint) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  lo_ = lo - V2(1, 1);
  hi_ = hi + V2(1, 1);
  build_arrangement();
  Raster ras = rasterize(footprint, lo_, hi_, o.cell, o.margin);
  sight_.mark_shadows(ras);
  if (feet && sight_.mark_seen_over(ras)) mark_feet(ras, feet(), o.margin, o.overhead_cover);
  sight_.mark_enclosed(ras);
  measure_cells(ras);
  measure_edges();
}

// Inside cells grouped into rooms, parted along walls seen up to the ceiling.
std::vector<std::vector<int>> Cells::rooms(const std::vector<bool>& in) const {
  std::vector<int> room(count(), -1);
  std::vector<std::vector<int>> out;
  for (size_t s = 0; s < count(); ++s) {
    if (!in[s] || room[s] >= 0) continue;
    out.emplace_back();
    std::deque<int> q{int(s)};
    room[s] = int(out.size() - 1);
    while (!q.empty()) {
      const int c = q.front();
      q.pop_front();
      out.back().push_back(c);
      for (int e : cell_edges_[size_t(c)]) {
        const Edge& ed = edges_[size_t(e)];
        const int n = ed.a == c ? ed.b : ed.a;
        if (n < 0 || !in[size_t(n)] || room[size_t(n)] >= 0 || parts(ed)) continue;
        room[size_t(n)] = room[s];
        q.push_back(n);
      }
    }
  }
  return out;
}

void Cells::build_arrangement() {
  std::vector<Traits::X_monotone_curve_2> segs;
  const V2 box[4] = {lo_, V2(hi_.x(), lo_.y()), hi_, V2(lo_.x(), hi_.y())};
  for (int k = 0; k < 4; ++k) segs.emplace_back(to_point(box[k]), to_point(box[(k + 1) % 4]));
  for (const LayoutLine& l : lines_) {
    V2 a, b;
    if (clip(l, lo_, hi_, a, b)) segs.emplace_back(to_point(a), to_point(b));
  }
  CGAL::insert(arr_, segs.begin(), segs.end());
  // Each edge's line: the one it lies on (box edges have their own ids).
  for (auto e = arr_.edges_begin(); e != arr_.edges_end(); ++e) {
    const V2 p = to_v2(e->source()->point()), q = to_v2(e->target()->point());
    const V2 m = (p + q) / 2, d = (q - p).normalized();
    int id = -1;
    for (size_t i = 0; i < lines_.size() && id < 0; ++i)
      if (std::abs(lines_[i].offset_of(m)) < 1e-6 && std::abs(lines_[i].dir.dot(d)) > 1 - 1e-9)
        id = int(i);
    if (id < 0) {
      for (int k = 0; k < 4 && id < 0; ++k) {
        const V2 a = box[k], b = box[(k + 1) % 4];
        if (distance_to_segment(m, a, b) < 1e-9) id = -2 - k;
      }
    }
    e->set_data(id);
    e->twin()->set_data(id);
  }
}

void Cells::measure_cells(const Raster& ras) {
  for (auto f = arr_.faces_begin(); f != arr_.faces_end(); ++f) {
    f->set_data(-1);
    if (f->is_unbounded()) continue;
    f->set_data(int(face_.size()));
    face_.push_back(f);
    const Ring ring = face_ring(f);
    area_.push_back(std::abs(signed_area(ring)));
    centre_.push_back(vertex_mean(ring));
    cover_.push_back(cover_of(ring, ras));
  }
}

void Cells::measure_edges() {
  cell_edges_.assign(count(), {});
  for (auto h = arr_.edges_begin(); h != arr_.edges_end(); ++h) {
    Edge e;
    e.a = h->face()->data();
    e.b = h->twin()->face()->data();
    e.line = h->data();
    e.p = to_v2(h->source()->point());
    e.q = to_v2(h->target()->point());
    e.length = (e.q - e.p).norm();
    if (e.line >= 0) {
      const LayoutLine& l = lines_[size_t(e.line)];
      const double ta = l.t_of(e.p), tb = l.t_of(e.q);
      e.seen = l.seen_share(std::min(ta, tb), std::max(ta, tb));
    }
    e.w = e.length * (o_.length_cost + o_.boundary_cost * (1 - e.seen));
    const int id = int(edges_.size());
    edge_of_[&*h] = id;
    edge_of_[&*h->twin()] = id;
    if (e.a >= 0) cell_edges_[size_t(e.a)].push_back(id);
    if (e.b >= 0 && e.b != e.a) cell_edges_[size_t(e.b)].push_back(id);
    edges_.push_back(e);
  }
}

RoomShape Cells::shape(const std::vector<int>& cells) const {
  std::set<int> mine(cells.begin(), cells.end());
  auto in_room = [&](int c) { return c >= 0 && mine.count(c); };
  std::map<const void*, std::vector<Arr::Halfedge_const_handle>> from;
  for (auto h = arr_.halfedges_begin(); h != arr_.halfedges_end(); ++h)
    if (in_room(h->face()->data()) && !in_room(h->twin()->face()->data()))
      from[&*h->source()].push_back(h);
  std::vector<Ring> loops;
  std::set<const void*> used;
  for (auto& [v, list] : from)
    for (auto h0 : list) {
      if (used.count(&*h0)) continue;
      Ring loop;
      auto h = h0;
      for (size_t guard = 0; guard < 100000; ++guard) {
        used.insert(&*h);
        loop.push_back(to_v2(h->source()->point()));
        auto it = from.find(&*h->target());
        if (it == from.end()) break;
        auto next =
            std::find_if(it->second.begin(), it->second.end(),
                         [&](const Arr::Halfedge_const_handle& c) { return !used.count(&*c); });
        if (next == it->second.end()) break;
        h = *next;
      }
      if (loop.size() >= 3) loops.push_back(std::move(loop));
    }
  if (loops.empty()) throw Error("a room's cells have no closed boundary");
  const auto largest =
      std::max_element(loops.begin(), loops.end(), [](const Ring& a, const Ring& b) {
        return std::abs(signed_area(a)) < std::abs(signed_area(b));
      });
  RoomShape s;
  s.polygon = remove_collinear(*largest, 1e-6);
  if (signed_area(s.polygon) < 0) std::reverse(s.polygon.begin(), s.polygon.end());
  // Starting at the lowest-leftmost corner, not wherever the walk began (the
  // order of vertices in memory): the walls' labels stay the same from run to
  // run and build to build.
  std::rotate(s.polygon.begin(),
              std::min_element(s.polygon.begin(), s.polygon.end(),
                               [](const V2& a, const V2& b) {
                                 return a.x() < b.x() - 1e-9 ||
                                        (std::abs(a.x() - b.x()) <= 1e-9 && a.y() < b.y());
                               }),
              s.polygon.end());
  for (size_t i = 0; i < s.polygon.size(); ++i) {
    const V2 a = s.polygon[i], b = s.polygon[(i + 1) % s.polygon.size()];
    int id = -1;
    for (size_t k = 0; k < lines_.size() && id < 0; ++k)
      if (std::abs(lines_[k].offset_of(a)) < 1e-6 && std::abs(lines_[k].offset_of(b)) < 1e-6)
        id = int(k);
    s.line.push_back(id);
  }
  straighten(s, o_.kink_angle, o_.kink_offset);
  remove_jogs(s, o_.min_step, o_.parallel_angle);
  s.area = signed_area(s.polygon);
  return s;
}

}  // namespace cells

CellRooms choose_rooms(const std::vector<LayoutLine>& lines, const Ring& footprint,
                       const CellOptions& o, const std::optional<V2>& viewpoint,
                       const std::vector<ExtentBand>& extent, const FeetOutline& feet) {
  if (footprint.size() < 3) throw Error("no footprint to choose the room's cells from");
  cells::Cells cells(lines, footprint, o, viewpoint, extent, feet);
  CellRooms out;
  out.cells = cells.count();
  const std::vector<bool> in = cells.label(out.flips);
  for (const auto& r : cells.rooms(in)) {
    RoomShape s = cells.shape(r);
    if (s.area < o.min_room_area) continue;
    out.inside += r.size();
    out.rooms.push_back(std::move(s));
  }
  if (out.rooms.empty()) throw Error("no cell of the wall arrangement lies inside the footprint");
  std::sort(out.rooms.begin(), out.rooms.end(),
            [](const RoomShape& a, const RoomShape& b) { return a.area > b.area; });
  return out;
}

}  // namespace holo
