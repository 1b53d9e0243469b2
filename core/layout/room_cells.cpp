#include "room_cells.h"

#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <numbers>
#include <set>

#include "error.h"
#include "min_cut.h"

namespace holo {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Traits = CGAL::Arr_segment_traits_2<K>;
// Halfedges carry their line's index (box edges -2 .. -5); faces their cell's (-1 outside the box).
using Dcel = CGAL::Arr_extended_dcel<Traits, int, int, int>;
using Arr = CGAL::Arrangement_2<Traits, Dcel>;

V2 to_v2(const K::Point_2& p) {
  return V2(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
}
K::Point_2 to_point(const V2& p) {
  return K::Point_2(p.x(), p.y());
}

// The footprint on a raster, grown by the margin: what "covered" means.
struct Raster {
  V2 origin;
  double cell;
  int nx, ny;
  std::vector<uint8_t> in;
  // Pixels off the footprint but between two seen walls, and what they count for.
  std::vector<uint8_t> enclosed;
  double enclosed_cover = 0;
  // Pixels behind a seen wall: uncovered whatever the footprint says.
  std::vector<uint8_t> shadow;
  bool at(int i, int j) const {
    return i >= 0 && j >= 0 && i < nx && j < ny && in[size_t(j * nx + i)];
  }
  double value(int i, int j) const {
    if (!shadow.empty() && i >= 0 && j >= 0 && i < nx && j < ny && shadow[size_t(j * nx + i)])
      return 0;
    if (at(i, j)) return 1;
    const bool e =
        !enclosed.empty() && i >= 0 && j >= 0 && i < nx && j < ny && enclosed[size_t(j * nx + i)];
    return e ? enclosed_cover : 0;
  }
  V2 centre(int i, int j) const { return origin + cell * V2(i + 0.5, j + 0.5); }
};

// The raster's work budget: a room at 5 cm is well under a million pixels; a
// huge (or mis-scaled) scan gets coarser pixels instead of gigabytes.
constexpr double kMaxRasterPixels = 4e6;

Raster rasterize(const Ring& fp, const V2& lo, const V2& hi, double cell, double margin) {
  cell = std::max(cell, std::sqrt((hi.x() - lo.x()) * (hi.y() - lo.y()) / kMaxRasterPixels));
  Raster r{lo,
           cell,
           int(std::ceil((hi.x() - lo.x()) / cell)),
           int(std::ceil((hi.y() - lo.y()) / cell)),
           {},
           {},
           0,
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

// The share of a cell the grown footprint covers, measured on its raster.
double cover_of(const Ring& ring, const Raster& ras) {
  V2 lo = ring[0], hi = ring[0];
  for (const V2& p : ring) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  size_t total = 0;
  double covered = 0;
  const int i0 = std::max(0, int((lo.x() - ras.origin.x()) / ras.cell)),
            i1 = std::min(ras.nx - 1, int((hi.x() - ras.origin.x()) / ras.cell));
  const int j0 = std::max(0, int((lo.y() - ras.origin.y()) / ras.cell)),
            j1 = std::min(ras.ny - 1, int((hi.y() - ras.origin.y()) / ras.cell));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      if (point_in_ring(ring, ras.centre(i, j))) {
        ++total;
        covered += ras.value(i, j);
      }
  if (total > 0) return covered / double(total);
  const V2 c = vertex_mean(ring);  // thinner than a raster cell: its centre decides
  return ras.value(int((c.x() - ras.origin.x()) / ras.cell),
                   int((c.y() - ras.origin.y()) / ras.cell));
}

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

// An arrangement edge between two cells (-1: outside the box).
struct Edge {
  int a = -1, b = -1, line = -1;
  double length = 0, w = 0;  // w: what a boundary along it costs
  V2 p, q;                   // its ends
};

class Cells {
 public:
  Cells(const std::vector<LayoutLine>& lines, const Ring& footprint, const CellOptions& o,
        const std::optional<V2>& viewpoint, const std::vector<ExtentBand>& extent)
      : lines_(lines), o_(o), viewpoint_(viewpoint), room_extent_(extent) {
    V2 lo = footprint[0], hi = footprint[0];
    for (const V2& p : footprint) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    lo_ = lo - V2(1, 1);
    hi_ = hi + V2(1, 1);
    build_arrangement();
    mark_parting();
    for (const LayoutLine& l : lines_) {
      Extent e;
      for (const V2& q : footprint) {
        e.t = {std::min(e.t.first, l.t_of(q)), std::max(e.t.second, l.t_of(q))};
        e.off = {std::min(e.off.first, l.offset_of(q)), std::max(e.off.second, l.offset_of(q))};
      }
      extent_.push_back(e);
    }
    Raster ras = rasterize(footprint, lo_, hi_, o.cell, o.margin);
    mark_shadows(ras);
    mark_enclosed(ras);
    measure_cells(ras);
    measure_edges();
  }

  size_t count() const { return area_.size(); }

  // The minimum cut, then single-cell flips that lower the energy with corners.
  std::vector<bool> label(size_t& flips) {
    std::vector<double> cin(count()), cout(count());
    for (size_t i = 0; i < count(); ++i) {
      cin[i] = area_[i] * (1 - cover_[i]);
      cout[i] = area_[i] * cover_[i];
    }
    std::vector<Pair> pairs;
    for (const Edge& e : edges_) {
      if (e.a >= 0 && e.b >= 0) pairs.push_back({e.a, e.b, e.w});
      if (e.a >= 0 && e.b < 0) cin[size_t(e.a)] += e.w;
      if (e.b >= 0 && e.a < 0) cin[size_t(e.b)] += e.w;
    }
    std::vector<bool> in = min_cut_labels(cin, cout, pairs);
    flips = reduce_corners(in);
    flips += fill_notches(in);
    flips += trim_sides(in);
    if (flips) flips += reduce_corners(in);
    return in;
  }

  // Inside cells grouped into rooms, parted along walls seen up to the ceiling.
  std::vector<std::vector<int>> rooms(const std::vector<bool>& in) const {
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

  RoomShape shape(const std::vector<int>& cells) const;

 private:
  void build_arrangement();
  void straighten(RoomShape& s) const;
  void measure_cells(const Raster& ras);
  void measure_edges();
  bool enclosed(const V2& p, std::vector<std::pair<V2, double>>& sides) const;
  void mark_enclosed(Raster& ras) const;
  void mark_shadows(Raster& ras) const;
  void mark_parting();
  bool in_sight(const V2& p) const;
  bool blocked(const V2& p, const V2& foot, size_t wall) const;
  size_t reduce_corners(std::vector<bool>& in) const;
  size_t fill_notches(std::vector<bool>& in) const;
  size_t trim_sides(std::vector<bool>& in) const;
  double energy(const std::vector<bool>& in) const;
  int corners(const std::vector<bool>& in) const;
  int corners_at(Arr::Vertex_const_handle v, const std::vector<bool>& in) const;

  bool inside(int cell, const std::vector<bool>& in) const { return cell >= 0 && in[size_t(cell)]; }
  // A wall seen up to the ceiling along most of the edge parts two rooms; so
  // does one the wearer walked past (see mark_parting).
  bool parts(const Edge& e) const {
    if (e.line < 0) return false;
    const LayoutLine& l = lines_[size_t(e.line)];
    const double ta = std::min(l.t_of(e.p), l.t_of(e.q)), tb = std::max(l.t_of(e.p), l.t_of(e.q));
    return l.seen_share(ta, tb, true) >= 0.5 ||
           share_marked(parting_[size_t(e.line)], l.t0, l.step, ta, tb) >= 0.5;
  }

  const std::vector<LayoutLine>& lines_;
  CellOptions o_;
  std::optional<V2> viewpoint_;
  std::vector<ExtentBand> room_extent_;
  // Per line: where it parts rooms though not seen up to the ceiling (empty: nowhere).
  std::vector<std::vector<uint8_t>> parting_;
  mutable std::vector<V2> facing_;  // enclosed()'s scratch space
  // Per line, the footprint's extent along it and across it.
  struct Extent {
    std::pair<double, double> t{1e30, -1e30}, off{1e30, -1e30};
    bool holds(const LayoutLine& l, const V2& p) const {
      const double a = l.t_of(p), b = l.offset_of(p);
      return a >= t.first && a <= t.second && b >= off.first && b <= off.second;
    }
  };
  std::vector<Extent> extent_;
  V2 lo_, hi_;
  Arr arr_;
  std::vector<Arr::Face_const_handle> face_;  // by cell
  std::vector<double> area_, cover_;
  std::vector<Edge> edges_;
  std::vector<std::vector<int>> cell_edges_;
  std::map<const void*, int> edge_of_;  // halfedge -> edges_ index
};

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
    cover_.push_back(cover_of(ring, ras));
  }
}

// Whether seen lines on both sides of p, parallel to each other, enclose it.
// `sides` is scratch space (a seen line's direction and p's offset from it),
// kept by the caller: this runs once per raster block.
bool Cells::enclosed(const V2& p, std::vector<std::pair<V2, double>>& sides) const {
  static const double parallel = std::cos(3 * std::numbers::pi / 180);
  sides.clear();
  facing_.clear();  // the lines seen here, seen from p's side: their fronts
  for (size_t k = 0; k < lines_.size(); ++k) {
    const LayoutLine& l = lines_[k];
    const double off = l.offset_of(p), t = l.t_of(p);
    if (l.excluded || std::abs(off) > o_.enclosure_span || std::abs(off) < 1e-6) continue;
    if (l.seen_share(t - 0.25, t + 0.25) < 0.5) continue;
    for (const auto& [dir, other] : sides) {
      const double along = dir.dot(l.dir);
      // The same side of both lines' frames, flipped when they point opposite ways.
      if (std::abs(along) > parallel && off * other * (along > 0 ? 1 : -1) < 0) return true;
    }
    sides.emplace_back(l.dir, off);
    if (l.seen_from_one_side() && l.front.dot(p - l.point) > 0 && extent_[k].holds(l, p))
      facing_.push_back(l.front);
  }
  if (facing_.empty()) return false;
  // Across from a wall seen here and facing p, a wall facing back at it,
  // seen over a metre though not level with p: p is between the two, where a
  // side of the room the scan never saw (its far end) would continue them;
  // not past the footprint's extent (along and across the wall seen here).
  for (const LayoutLine& m : lines_) {
    if (m.excluded || !m.seen_from_one_side() || m.support < 1.0 ||
        std::abs(m.offset_of(p)) > o_.enclosure_span)
      continue;
    if (m.front.dot(p - m.point) <= 0) continue;
    for (const V2& f : facing_)
      if (m.front.dot(f) < -parallel) return true;
  }
  return false;
}

// Whether the way from where the wearer stood to p crosses no wall seen
// higher than the eyes (where it was seen, door gaps filled): p is in the
// wearer's room, not past a wall in the next one. False without a viewpoint.
bool Cells::in_sight(const V2& p) const {
  if (!viewpoint_) return false;
  const V2 v = *viewpoint_;
  for (const LayoutLine& l : lines_) {
    if (l.source != LayoutLine::Source::kWall || l.excluded || l.top < o_.eye_height) continue;
    const double a = l.offset_of(v), b = l.offset_of(p);
    if ((a > 0) == (b > 0) || a == b) continue;
    if (l.seen_at(v + (p - v) * (a / (a - b)))) return false;
  }
  return true;
}

// Marks the raster's pixels off the footprint that seen walls enclose, on
// blocks of 2 x 2 pixels (the test is per line; a block is 10 cm by default).
void Cells::mark_enclosed(Raster& ras) const {
  if (o_.enclosed_cover <= 0) return;
  ras.enclosed.assign(ras.in.size(), 0);
  ras.enclosed_cover = o_.enclosed_cover;
  std::vector<std::pair<V2, double>> sides;
  for (int j = 0; j < ras.ny; j += 2)
    for (int i = 0; i < ras.nx; i += 2) {
      if (ras.at(i, j)) continue;
      const V2 c = ras.origin + ras.cell * V2(i + 1, j + 1);
      const bool in_box = !room_extent_.empty() &&
                          std::all_of(room_extent_.begin(), room_extent_.end(),
                                      [&](const ExtentBand& b) { return b.holds(c); }) &&
                          in_sight(c);
      if (!in_box && !enclosed(c, sides)) continue;
      for (int dj = 0; dj < 2 && j + dj < ras.ny; ++dj)
        for (int di = 0; di < 2 && i + di < ras.nx; ++di)
          ras.enclosed[size_t((j + dj) * ras.nx + i + di)] = 1;
    }
}

// Whether a seen line other than `wall` crosses the way from p to its foot on
// the wall while facing p (p is then in front of that line, in a space of its
// own), or crosses the way on from the foot through p to the shadow's depth
// facing like the wall (the scan saw it through or over the wall: the wall is
// not opaque there: a low front, a wall found on furniture). A line within
// 8 cm of the wall (closer than lines merge) is the wall seen again.
bool Cells::blocked(const V2& p, const V2& foot, size_t wall) const {
  const LayoutLine& l = lines_[wall];
  const V2 far = foot - o_.shadow_depth * l.front;
  const V2 d = far - foot;
  const double to_p = (p - foot).norm();
  for (size_t k = 0; k < lines_.size(); ++k) {
    const LayoutLine& m = lines_[k];
    if (k == wall || m.excluded) continue;
    const double across = d.dot(m.normal());
    if (std::abs(across) < 1e-9) continue;  // along the way, not across it
    const double s = -m.offset_of(foot) / across;
    if (s * o_.shadow_depth < 0.08 || s > 1) continue;
    const V2 x = foot + s * d;
    if (!m.seen_at(x) || !m.seen_from_one_side()) continue;
    const bool before_p = s * o_.shadow_depth < to_p;
    if (before_p && m.front.dot(p - x) > 0) return true;
    if (m.front.dot(l.front) > 0.5) return true;
  }
  return false;
}

// Marks the pixels behind each detected wall seen from the viewpoint's side
// and higher than the wearer's eyes, where it was seen (door-width gaps
// filled), up to the shadow depth.
void Cells::mark_shadows(Raster& ras) const {
  if (o_.shadow_depth <= 0 || !viewpoint_) return;
  ras.shadow.assign(ras.in.size(), 0);
  for (size_t w = 0; w < lines_.size(); ++w) {
    const LayoutLine& l = lines_[w];
    if (l.source != LayoutLine::Source::kWall || l.excluded || !l.seen_from_one_side() ||
        l.top < o_.eye_height || l.front.dot(*viewpoint_ - l.point) <= 0)
      continue;
    for (int j = 0; j < ras.ny; ++j)
      for (int i = 0; i < ras.nx; ++i) {
        const V2 p = ras.centre(i, j);
        const double behind = -l.front.dot(p - l.point);
        if (behind < 0.05 || behind > o_.shadow_depth || !l.seen_at(p)) continue;
        if (!blocked(p, p + behind * l.front, w)) ras.shadow[size_t(j * ras.nx + i)] = 1;
      }
  }
}

constexpr double kTwiceApart = 0.2;  // m: two parallel lines this close may be one wall

// A wall seen only from the side away from where the scan started, higher
// than the wearer's eyes: the wearer walked past it, through a door in it,
// into the space beyond, a room of its own. Where it was seen, and across
// gaps up to the widest door, it parts the rooms (the min cut keeps the space
// beyond, the wearer saw it; it is room-2, not part of room-1).
void Cells::mark_parting() {
  parting_.assign(lines_.size(), {});
  if (!viewpoint_) return;
  for (size_t i = 0; i < lines_.size(); ++i) {
    const LayoutLine& l = lines_[i];
    if ((l.source != LayoutLine::Source::kWall && l.source != LayoutLine::Source::kEvidence) ||
        l.excluded || !l.seen_from_one_side() || l.top < o_.eye_height ||
        l.front.dot(*viewpoint_ - l.point) > -o_.well_past)
      continue;
    parting_[i] = l.seen;
  }
  // One wall found twice a few centimetres apart (surfaces are biased by
  // that much): each parts where either does, or the thin strip between the
  // two would join the rooms around one's end.
  const std::vector<std::vector<uint8_t>> own = parting_;
  for (size_t i = 0; i < lines_.size(); ++i)
    for (size_t j = 0; j < lines_.size(); ++j) {
      const LayoutLine &a = lines_[i], &b = lines_[j];
      if (i == j || own[i].empty() || own[j].empty() || std::abs(a.dir.dot(b.dir)) < 0.999 ||
          a.front.dot(b.front) < 0.999 || std::abs(a.offset_of(b.point)) > kTwiceApart)
        continue;
      for (size_t k = 0; k < own[j].size(); ++k) {
        if (!own[j][k]) continue;
        const double t = a.t_of(b.point + b.dir * (b.t0 + (double(k) + 0.5) * b.step));
        const long m = long(std::floor((t - a.t0) / a.step));
        if (m >= 0 && m < long(parting_[i].size())) parting_[i][size_t(m)] = 1;
      }
    }
  for (size_t i = 0; i < lines_.size(); ++i)
    fill_gaps(parting_[i], size_t(std::round(o_.widest_door / lines_[i].step)));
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
    double seen = 0;
    if (e.line >= 0) {
      const LayoutLine& l = lines_[size_t(e.line)];
      const double ta = l.t_of(e.p), tb = l.t_of(e.q);
      seen = l.seen_share(std::min(ta, tb), std::max(ta, tb));
    }
    e.w = e.length * (o_.length_cost + o_.boundary_cost * (1 - seen));
    const int id = int(edges_.size());
    edge_of_[&*h] = id;
    edge_of_[&*h->twin()] = id;
    if (e.a >= 0) cell_edges_[size_t(e.a)].push_back(id);
    if (e.b >= 0 && e.b != e.a) cell_edges_[size_t(e.b)].push_back(id);
    edges_.push_back(e);
  }
}

// Boundary edges meeting at a vertex on different lines make a corner.
int Cells::corners_at(Arr::Vertex_const_handle v, const std::vector<bool>& in) const {
  std::vector<int> lines;
  auto c = v->incident_halfedges(), h = c;
  do {
    if (inside(h->face()->data(), in) != inside(h->twin()->face()->data(), in))
      lines.push_back(h->data());
  } while (++h != c);
  if (lines.size() == 2) return lines[0] != lines[1] ? 1 : 0;
  return int(lines.size() / 2);
}

// The corner penalty is not pairwise, so the cut cannot carry it: flip single
// cells while the full energy (data, boundary, corners) goes down.
size_t Cells::reduce_corners(std::vector<bool>& in) const {
  size_t flips = 0;
  for (int pass = 0; pass < 30; ++pass) {
    bool changed = false;
    for (size_t f = 0; f < count(); ++f) {
      double delta = in[f] ? area_[f] * cover_[f] - area_[f] * (1 - cover_[f])
                           : area_[f] * (1 - cover_[f]) - area_[f] * cover_[f];
      bool on_boundary = false;
      for (int ei : cell_edges_[f]) {
        const Edge& e = edges_[size_t(ei)];
        const int n = e.a == int(f) ? e.b : e.a;
        const bool before = in[f] != inside(n, in);
        on_boundary |= before;
        delta += e.w * (before ? -1 : 1);
      }
      if (!on_boundary) continue;
      std::set<const void*> seen;
      std::vector<Arr::Vertex_const_handle> verts;
      auto c = face_[f]->outer_ccb(), h = c;
      do
        if (seen.insert(&*h->target()).second) verts.push_back(h->target());
      while (++h != c);
      int before = 0, after = 0;
      for (auto v : verts) before += corners_at(v, in);
      in[f] = !in[f];
      for (auto v : verts) after += corners_at(v, in);
      delta += o_.corner_cost * (after - before);
      if (delta < -1e-9) {
        ++flips;
        changed = true;
      } else {
        in[f] = !in[f];
      }
    }
    if (!changed) break;
  }
  return flips;
}

int Cells::corners(const std::vector<bool>& in) const {
  int n = 0;
  for (auto v = arr_.vertices_begin(); v != arr_.vertices_end(); ++v) n += corners_at(v, in);
  return n;
}

double Cells::energy(const std::vector<bool>& in) const {
  double e = 0;
  for (size_t f = 0; f < count(); ++f) e += area_[f] * (in[f] ? 1 - cover_[f] : cover_[f]);
  for (const Edge& ed : edges_)
    if (inside(ed.a, in) != inside(ed.b, in)) e += ed.w;
  return e + o_.corner_cost * corners(in);
}

// Single flips cannot fill a notch many cells deep, though a person would draw
// the room's side straight across it. Each group of outside cells within the
// inside's bounding box (in the frame of its longest boundary edge; the box of
// the cells' corners, so that the cell completing a corner is in it) is tried
// as a whole and kept inside when the full energy goes down.
size_t Cells::fill_notches(std::vector<bool>& in) const {
  const Edge* longest = nullptr;
  for (const Edge& e : edges_)
    if (inside(e.a, in) != inside(e.b, in) && (!longest || e.length > longest->length))
      longest = &e;
  if (!longest) return 0;
  const V2 u = (longest->q - longest->p).normalized(), v(-u.y(), u.x());
  std::vector<V2> centre(count());
  V2 lo(1e30, 1e30), hi(-1e30, -1e30);
  for (size_t f = 0; f < count(); ++f) {
    const Ring ring = face_ring(face_[f]);
    centre[f] = vertex_mean(ring);
    if (!in[f]) continue;
    for (const V2& p : ring) {
      const V2 c(p.dot(u), p.dot(v));
      lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
    }
  }
  auto in_box = [&](size_t f) {
    const V2 c(centre[f].dot(u), centre[f].dot(v));
    return (c.array() > lo.array()).all() && (c.array() < hi.array()).all();
  };
  size_t flipped = 0;
  std::vector<int> group(count(), -1);
  double current = energy(in);
  for (size_t s = 0; s < count(); ++s) {
    if (in[s] || group[s] >= 0 || !in_box(s)) continue;
    std::vector<int> cells{int(s)};
    group[s] = int(s);
    for (size_t k = 0; k < cells.size(); ++k)
      for (int ei : cell_edges_[size_t(cells[k])]) {
        const Edge& e = edges_[size_t(ei)];
        const int n = e.a == cells[k] ? e.b : e.a;
        if (n < 0 || in[size_t(n)] || group[size_t(n)] >= 0 || !in_box(size_t(n))) continue;
        group[size_t(n)] = int(s);
        cells.push_back(n);
      }
    for (int c : cells) in[size_t(c)] = true;
    const double after = energy(in);
    if (after < current - 1e-9) {
      current = after;
      flipped += cells.size();
    } else {
      for (int c : cells) in[size_t(c)] = false;
    }
  }
  return flipped;
}

// The converse of filling notches: a side frayed into steps (cells the scan
// covered in part) is cut straight along one candidate line, every inside
// cell past it turned out at once (if together they are less than 40 %
// covered), kept when the full energy goes down and no corner is added. Each line
// is tried from both sides, the best cut first, until none helps.
size_t Cells::trim_sides(std::vector<bool>& in) const {
  std::vector<V2> centre(count());
  for (size_t f = 0; f < count(); ++f) centre[f] = vertex_mean(face_ring(face_[f]));
  size_t trimmed = 0;
  double current = energy(in);
  int current_corners = corners(in);
  for (int round = 0; round < 8; ++round) {
    double best = current;
    std::vector<size_t> best_cells;
    for (const LayoutLine& l : lines_)
      for (double side : {-1.0, 1.0}) {
        std::vector<size_t> cut;
        double area = 0, covered = 0;
        for (size_t f = 0; f < count(); ++f)
          if (in[f] && side * l.offset_of(centre[f]) > 0) {
            cut.push_back(f);
            area += area_[f];
            covered += area_[f] * cover_[f];
          }
        // Only what the scan mostly did not cover: never a part of the room it saw.
        if (cut.empty() || covered > 0.4 * area) continue;
        for (size_t f : cut) in[f] = false;
        const double e = energy(in);
        const bool straighter = corners(in) <= current_corners;  // a cut, not new steps
        for (size_t f : cut) in[f] = true;
        if (straighter && e < best - 1e-9) best = e, best_cells = cut;
      }
    if (best_cells.empty()) break;
    for (size_t f : best_cells) in[f] = false;
    current = best;
    current_corners = corners(in);
    trimmed += best_cells.size();
  }
  return trimmed;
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
  straighten(s);
  remove_jogs(s, o_.min_step);
  s.area = signed_area(s.polygon);
  return s;
}

// Two nearly parallel lines meeting at a shallow kink (a wall found twice, a
// degree apart) make one edge: the corner is dropped when it lies within 3 cm
// of the straight edge past it; the longer part's line stays.
void Cells::straighten(RoomShape& s) const {
  for (bool changed = true; changed && s.polygon.size() > 3;) {
    changed = false;
    for (size_t i = 0; i < s.polygon.size() && s.polygon.size() > 3; ++i) {
      const size_t n = s.polygon.size(), prev = (i + n - 1) % n, next = (i + 1) % n;
      const V2 a = s.polygon[prev], c = s.polygon[i], b = s.polygon[next];
      if ((c - a).normalized().dot((b - c).normalized()) < std::cos(0.07) ||
          distance_to_segment(c, a, b) > 0.03)
        continue;
      s.line[prev] = (c - a).norm() >= (b - c).norm() ? s.line[prev] : s.line[i];
      s.polygon.erase(s.polygon.begin() + long(i));
      s.line.erase(s.line.begin() + long(i));
      changed = true;
    }
  }
}

}  // namespace

// A jog shorter than min_step between two parallel walls (a wall found
// twice a centimetre apart, its two parts ending on a common cross line) is
// no step a person would draw: the shorter wall moves onto the longer's line,
// carried along the wall beyond it (which must run along the jog, so it
// stays straight). Both of the jog's corners go.
static bool remove_one_jog(RoomShape& s, double min_step) {
  const double parallel = std::cos(3 * std::numbers::pi / 180);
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

void remove_jogs(RoomShape& s, double min_step) {
  while (min_step > 0 && remove_one_jog(s, min_step)) {
  }
}

CellRooms choose_rooms(const std::vector<LayoutLine>& lines, const Ring& footprint,
                       const CellOptions& o, const std::optional<V2>& viewpoint,
                       const std::vector<ExtentBand>& extent) {
  if (footprint.size() < 3) throw Error("no footprint to choose the room's cells from");
  Cells cells(lines, footprint, o, viewpoint, extent);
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
