// The room cells' arrangement (room_cells.cpp builds it, cell_moves.cpp
// labels it): the candidate lines cut the floor plane into cells (a CGAL
// arrangement), each with its area and its cover (cell_raster.h, marked by
// cell_sight.h); edges between cells cost by how much of them no wall was
// seen along. Internal to core/layout: the CGAL headers stay here, out of
// room_cells.h.
#pragma once

#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <deque>
#include <map>
#include <optional>
#include <vector>

#include "cell_raster.h"
#include "cell_sight.h"
#include "room_cells.h"

namespace holo::cells {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Traits = CGAL::Arr_segment_traits_2<K>;
// Halfedges carry their line's index (box edges -2 .. -5); faces their cell's (-1 outside the box).
using Dcel = CGAL::Arr_extended_dcel<Traits, int, int, int>;
using Arr = CGAL::Arrangement_2<Traits, Dcel>;

inline V2 to_v2(const K::Point_2& p) {
  return V2(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
}
inline K::Point_2 to_point(const V2& p) {
  return K::Point_2(p.x(), p.y());
}

inline Ring face_ring(Arr::Face_const_handle f) {
  Ring ring;
  auto c = f->outer_ccb(), e = c;
  do ring.push_back(to_v2(e->source()->point()));
  while (++e != c);
  return ring;
}

// The part of a line inside the box [lo, hi], or false.
bool clip(const LayoutLine& l, const V2& lo, const V2& hi, V2& a, V2& b);

// An arrangement edge between two cells (-1: outside the box).
struct Edge {
  int a = -1, b = -1, line = -1;
  double length = 0, w = 0;  // w: what a boundary along it costs
  double seen = 0;           // the share of it its line was seen along
  V2 p, q;                   // its ends
};

class Cells {
 public:
  Cells(const std::vector<LayoutLine>& lines, const Ring& footprint, const CellOptions& o,
        const std::optional<V2>& viewpoint, const std::vector<ExtentBand>& extent,
        const FeetOutline& feet = {});

  size_t count() const { return area_.size(); }

  // The minimum cut, then single-cell flips that lower the energy with corners.
  std::vector<bool> label(size_t& flips);

  // Inside cells grouped into rooms, parted along walls seen up to the ceiling.
  std::vector<std::vector<int>> rooms(const std::vector<bool>& in) const;
  RoomShape shape(const std::vector<int>& cells) const;

 private:
  std::vector<bool> label_once(size_t& flips) const;
  void build_arrangement();
  void measure_cells(const Raster& ras);
  void measure_edges();
  size_t reduce_corners(std::vector<bool>& in) const;
  size_t fill_notches(std::vector<bool>& in) const;
  size_t trim_sides(std::vector<bool>& in) const;
  bool cut_mouth(const std::vector<bool>& in);
  bool is_mouth(size_t line, double t0, double t1) const;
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
    return l.seen_share(ta, tb, true) >= o_.parting_share ||
           sight_.parting_share(size_t(e.line), ta, tb) >= o_.parting_share;
  }

  const std::vector<LayoutLine>& lines_;
  CellOptions o_;
  Sight sight_;
  V2 lo_, hi_;
  Arr arr_;
  std::vector<Arr::Face_const_handle> face_;  // by cell
  std::vector<double> area_, cover_;
  std::vector<V2> centre_;  // by cell: its corners' mean
  std::vector<Edge> edges_;
  std::vector<std::vector<int>> cell_edges_;
  std::map<const void*, int> edge_of_;  // halfedge -> edges_ index
};

}  // namespace holo::cells
