#include "cell_sight.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace holo {

Sight::Sight(const std::vector<LayoutLine>& lines, const CellOptions& o,
             const std::optional<V2>& viewpoint, const std::vector<ExtentBand>& extent,
             const Ring& footprint)
    : lines_(lines), o_(o), viewpoint_(viewpoint), room_extent_(extent) {
  mark_parting();
  for (const LayoutLine& l : lines_) {
    Extent e;
    for (const V2& q : footprint) {
      e.t = {std::min(e.t.first, l.t_of(q)), std::max(e.t.second, l.t_of(q))};
      e.off = {std::min(e.off.first, l.offset_of(q)), std::max(e.off.second, l.offset_of(q))};
    }
    extent_.push_back(e);
  }
}

double Sight::parting_share(size_t k, double ta, double tb) const {
  const LayoutLine& l = lines_[k];
  return share_marked(parting_[k], l.t0, l.step, ta, tb);
}

// Whether seen lines on both sides of p, parallel to each other, enclose it.
// `sides` is scratch space (a seen line's direction and p's offset from it),
// kept by the caller: this runs once per raster block.
bool Sight::enclosed(const V2& p, std::vector<std::pair<V2, double>>& sides) const {
  const double parallel = std::cos(o_.parallel_angle * std::numbers::pi / 180);
  sides.clear();
  facing_.clear();  // the lines seen here, seen from p's side: their fronts
  for (size_t k = 0; k < lines_.size(); ++k) {
    const LayoutLine& l = lines_[k];
    const double off = l.offset_of(p), t = l.t_of(p);
    if (l.excluded || std::abs(off) > o_.enclosure_span || std::abs(off) < 1e-6) continue;
    if (l.seen_share(t - o_.enclosure_reach, t + o_.enclosure_reach) < o_.enclosure_seen) continue;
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
    if (m.excluded || !m.seen_from_one_side() || m.support < o_.facing_support ||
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
bool Sight::in_sight(const V2& p) const {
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
void Sight::mark_enclosed(Raster& ras) const {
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
// not opaque there: a low front, a wall found on furniture), within
// seen_through_angle of its way. A line closer to the wall than lines merge
// (merge_distance) is the wall seen again.
bool Sight::blocked(const V2& p, const V2& foot, size_t wall) const {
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
    if (s * o_.shadow_depth < o_.merge_distance || s > 1) continue;
    const V2 x = foot + s * d;
    if (!m.seen_at(x) || !m.seen_from_one_side()) continue;
    const bool before_p = s * o_.shadow_depth < to_p;
    if (before_p && m.front.dot(p - x) > 0) return true;
    if (m.front.dot(l.front) > std::cos(o_.seen_through_angle * std::numbers::pi / 180))
      return true;
  }
  return false;
}

// Marks the pixels behind each detected wall seen from the viewpoint's side
// and higher than the wearer's eyes, where it was seen (door-width gaps
// filled), up to the shadow depth.
// Calls f(p, behind, k) for each raster pixel k (centre p) behind line `l`
// (away from its front) between the shadow's start and depth, where it was seen.
template <class F>
void Sight::behind_line(const Raster& ras, const LayoutLine& l, F f) const {
  for (int j = 0; j < ras.ny; ++j)
    for (int i = 0; i < ras.nx; ++i) {
      const V2 p = ras.centre(i, j);
      const double behind = -l.front.dot(p - l.point);
      if (behind < o_.shadow_start || behind > o_.shadow_depth || !l.seen_at(p)) continue;
      f(p, behind, size_t(j * ras.nx + i));
    }
}

void Sight::mark_shadows(Raster& ras) const {
  if (o_.shadow_depth <= 0 || !viewpoint_) return;
  ras.shadow.assign(ras.in.size(), 0);
  for (size_t w = 0; w < lines_.size(); ++w) {
    const LayoutLine& l = lines_[w];
    if (l.source != LayoutLine::Source::kWall || l.excluded || !l.seen_from_one_side() ||
        l.top < o_.eye_height || l.front.dot(*viewpoint_ - l.point) <= 0)
      continue;
    behind_line(ras, l, [&](const V2& p, double behind, size_t k) {
      if (!blocked(p, p + behind * l.front, w)) ras.shadow[k] = 1;
    });
  }
}

// A line the wearer looked over, across the room: the window end's parapet
// with curtains and a deep sill behind it, the railing of a gallery. What was
// seen past it but nowhere near its floor is not where the wearer walked.
bool Sight::mark_seen_over(Raster& ras) const {
  if (o_.overhead_cover >= 1 || o_.shadow_depth <= 0 || !viewpoint_) return false;
  bool any = false;
  for (size_t k = 0; k < lines_.size(); ++k) {
    const LayoutLine& l = lines_[k];
    const double across = extent_[k].t.second - extent_[k].t.first;
    if ((l.source != LayoutLine::Source::kWall && l.source != LayoutLine::Source::kEvidence) ||
        l.excluded || !l.seen_from_one_side() || l.tall >= o_.eye_height ||
        l.support < o_.over_span * across || l.front.dot(*viewpoint_ - l.point) <= 0)
      continue;
    if (ras.over.empty()) ras.over.assign(ras.in.size(), 0);
    behind_line(ras, l, [&](const V2&, double, size_t px) { ras.over[px] = 1, any = true; });
  }
  return any;
}

// A wall seen only from the side away from where the scan started, higher
// than the wearer's eyes: the wearer walked past it, through a door in it,
// into the space beyond, a room of its own. Where it was seen, and across
// gaps up to the widest door, it parts the rooms (the min cut keeps the space
// beyond, the wearer saw it; it is room-2, not part of room-1).
void Sight::mark_parting() {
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
  const double twice = std::cos(o_.twice_angle * std::numbers::pi / 180);
  for (size_t i = 0; i < lines_.size(); ++i)
    for (size_t j = 0; j < lines_.size(); ++j) {
      const LayoutLine &a = lines_[i], &b = lines_[j];
      if (i == j || own[i].empty() || own[j].empty() || std::abs(a.dir.dot(b.dir)) < twice ||
          a.front.dot(b.front) < twice || std::abs(a.offset_of(b.point)) > o_.twice_apart)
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

}  // namespace holo
