// Labelling the room cells inside or outside: the minimum cut of the
// energy (cover, unseen boundary), then moves the cut cannot make, each kept
// when the full energy (with a cost per corner) goes down: single cells
// flipped, notches filled, frayed sides trimmed.
#include <algorithm>
#include <set>

#include "cell_arrangement.h"
#include "min_cut.h"

namespace holo::cells {

// The labelling, again after each mouth found (cell_mouths.cpp) with the
// floor beyond it no longer the room's; a few rounds at most.
std::vector<bool> Cells::label(size_t& flips) {
  std::vector<bool> in = label_once(flips);
  for (int round = 0; round < 3 && cut_mouth(in); ++round) in = label_once(flips);
  return in;
}

// The minimum cut, then single-cell flips that lower the energy with corners.
std::vector<bool> Cells::label_once(size_t& flips) const {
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
  V2 lo(1e30, 1e30), hi(-1e30, -1e30);
  for (size_t f = 0; f < count(); ++f) {
    if (!in[f]) continue;
    for (const V2& p : face_ring(face_[f])) {
      const V2 c(p.dot(u), p.dot(v));
      lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
    }
  }
  auto in_box = [&](size_t f) {
    const V2 c(centre_[f].dot(u), centre_[f].dot(v));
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
// cell past it turned out at once (if together they are at most trim_cover
// covered), kept when the full energy goes down and no corner is added. Each line
// is tried from both sides, the best cut first, until none helps.
size_t Cells::trim_sides(std::vector<bool>& in) const {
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
          if (in[f] && side * l.offset_of(centre_[f]) > 0) {
            cut.push_back(f);
            area += area_[f];
            covered += area_[f] * cover_[f];
          }
        // Only what the scan mostly did not cover: never a part of the room it saw.
        if (cut.empty() || covered > o_.trim_cover * area) continue;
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

}  // namespace holo::cells
