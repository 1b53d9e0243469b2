// A room is what its walls enclose. The energy takes every seen floor for
// room, so where the scan saw on through a gap in a wall (a booth open onto
// a hall, a door the wearer looked through), the space beyond joins the room.
// Here each candidate line is tried as the mouth of such a gap: the inside
// cells on one side of it against those on the other. Where the line was
// seen as wall on both flanks of the gap, one part is walled along most of
// its outline and the other hardly at all, the poorly walled part is another
// space: its floor no longer counts as this room's (cover 0) and the
// labelling runs again, so the energy places the side across the mouth.
#include <algorithm>

#include "cell_arrangement.h"

namespace holo::cells {

namespace {

// What one candidate cut measures: the chord between the parts (the gap), and
// each part's outline (the chord left out): its length and how much of it
// was seen as wall. [0]: the kept part, [1]: the part beyond the line.
struct MouthCut {
  double t0 = 1e30, t1 = -1e30, chord = 0;
  double length[2] = {0, 0}, wall[2] = {0, 0};
  double walled(int part) const { return length[part] > 0 ? wall[part] / length[part] : 0; }
};

}  // namespace

bool Cells::is_mouth(size_t line, double t0, double t1) const {
  const LayoutLine& l = lines_[line];
  const double f = o_.mouth_flank, need = o_.mouth_flank_seen;
  return l.seen_share(t0, t1) < need && l.seen_share(t0 - f, t0) >= need &&
         l.seen_share(t1, t1 + f) >= need;
}

// Zeroes the cover of the largest poorly walled part beyond a mouth; false
// when there is none (the labelling stands).
bool Cells::cut_mouth(const std::vector<bool>& in) {
  if (o_.mouth_walled > 1 || o_.beyond_walled <= 0) return false;
  double best_area = 0;
  std::vector<size_t> best;
  std::vector<int> part(count());
  for (size_t li = 0; li < lines_.size(); ++li) {
    const LayoutLine& l = lines_[li];
    for (double side : {-1.0, 1.0}) {
      // Every cell lies on one side of the line (it is in the arrangement).
      size_t beyond = 0, inner = 0;
      for (size_t f = 0; f < count(); ++f) {
        part[f] = side * l.offset_of(centre_[f]) > 0 ? 1 : 0;
        if (in[f]) ++(part[f] ? beyond : inner);
      }
      if (!beyond || !inner) continue;
      MouthCut m;
      for (const Edge& e : edges_) {
        const bool ia = inside(e.a, in), ib = inside(e.b, in);
        if (ia && ib && part[size_t(e.a)] != part[size_t(e.b)]) {
          m.chord += e.length;
          m.t0 = std::min({m.t0, l.t_of(e.p), l.t_of(e.q)});
          m.t1 = std::max({m.t1, l.t_of(e.p), l.t_of(e.q)});
        } else if (ia != ib && e.line != int(li)) {
          const int p = part[size_t(ia ? e.a : e.b)];
          m.length[p] += e.length;
          m.wall[p] += e.length * e.seen;
        }
      }
      // One gap (not the line crossing the room in pieces), a mouth in a wall.
      if (m.chord <= 0 || m.chord < 0.99 * (m.t1 - m.t0) || !is_mouth(li, m.t0, m.t1)) continue;
      if (m.walled(0) < o_.mouth_walled || m.walled(1) > o_.beyond_walled) continue;
      double area = 0;
      std::vector<size_t> cut;
      for (size_t f = 0; f < count(); ++f)
        if (in[f] && part[f]) cut.push_back(f), area += area_[f];
      if (area > best_area) best_area = area, best = std::move(cut);
    }
  }
  for (size_t f : best) cover_[f] = 0;
  return !best.empty();
}

}  // namespace holo::cells
