#include "apply_layout_edits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "error.h"
#include "ids.h"

namespace holo {
namespace {

size_t nearest_corner(const Ring& r, const V2& p, double& d) {
  size_t best = 0;
  d = 1e18;
  for (size_t i = 0; i < r.size(); ++i)
    if ((r[i] - p).norm() < d) d = (r[i] - p).norm(), best = i;
  return best;
}

size_t nearest_edge(const Ring& r, const V2& p, double& d) {
  size_t best = 0;
  d = 1e18;
  for (size_t i = 0; i < r.size(); ++i) {
    const double di = distance_to_segment(p, r[i], r[(i + 1) % r.size()]);
    if (di < d) d = di, best = i;
  }
  return best;
}

// Where the lines through (a, b) and (c, d) meet; none when parallel.
std::optional<V2> meet(const V2& a, const V2& b, const V2& c, const V2& d) {
  const V2 r = b - a, s = d - c;
  const double cross = r.x() * s.y() - r.y() * s.x();
  // Parallel, or a line of no length (a wall shrunk to a point): no meeting
  // point (it divided by zero: an infinite corner, found by fuzzing).
  if (!(std::abs(cross) > 1e-9 * r.norm() * s.norm())) return std::nullopt;
  const V2 q = c - a;
  return a + r * ((q.x() * s.y() - q.y() * s.x()) / cross);
}

bool segments_cross(const V2& a, const V2& b, const V2& c, const V2& d) {
  auto side = [](const V2& p, const V2& q, const V2& r) {
    const double v = (q - p).x() * (r - p).y() - (q - p).y() * (r - p).x();
    return v > 1e-12 ? 1 : v < -1e-12 ? -1 : 0;
  };
  return side(a, b, c) * side(a, b, d) < 0 && side(c, d, a) * side(c, d, b) < 0;
}

bool valid(const Ring& r, double min_area) {
  const size_t n = r.size();
  for (const V2& q : r)
    if (!q.allFinite()) return false;
  if (n < 3 || !(signed_area(r) >= min_area)) return false;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing corner
      if (segments_cross(r[i], r[(i + 1) % n], r[j], r[(j + 1) % n])) return false;
    }
  return true;
}

std::string at_text(const char* what, const V2& p, double reach) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "no %s within %.2g m of (%.2f, %.2f)", what, reach, p.x(), p.y());
  return buf;
}

// Drops a corner and an edge from the outline's parallel lists (the edge's
// neighbours then meet at the corner that stays).
void erase(EditableOutline& o, size_t corner, size_t edge) {
  o.polygon.erase(o.polygon.begin() + long(corner));
  o.corner_seen.erase(o.corner_seen.begin() + long(corner));
  o.edges.erase(o.edges.begin() + long(edge));
}

// The corner edits: move, insert, delete.
std::string corner_edit(EditableOutline& o, const PlacedEdit& pe, const std::string& label) {
  using Op = LayoutEdit::Op;
  Ring& r = o.polygon;
  const size_t n = r.size();
  const LayoutEdit& e = pe.edit;
  double d = 0;
  if (e.op == Op::kInsertCorner) {
    const size_t i = nearest_edge(r, pe.at, d);
    if (d > o.tol.reach) return at_text("wall", e.at, o.tol.reach);
    const V2 a = r[i], b = r[(i + 1) % n], dir = (b - a).normalized();
    const V2 p = a + dir * std::clamp((pe.at - a).dot(dir), 0.0, (b - a).norm());
    if ((p - a).norm() < o.tol.on_corner || (p - b).norm() < o.tol.on_corner)
      return "the new corner is on a corner";
    r.insert(r.begin() + long(i + 1), p);
    o.edges.insert(o.edges.begin() + long(i + 1), {label, EdgeKind::kDrawn, o.edges[i].seen});
    o.corner_seen.insert(o.corner_seen.begin() + long(i + 1), false);
    return "";
  }
  if (e.op == Op::kDeleteCorner && n <= 3) return "a room keeps at least three corners";
  const size_t i = nearest_corner(r, pe.at, d);
  if (d > o.tol.reach) return at_text("corner", e.at, o.tol.reach);
  if (e.op == Op::kMoveCorner) {
    r[i] = pe.to;
    o.corner_seen[i] = false;
    return "";
  }
  const size_t before = (i + n - 1) % n;  // the edge into the corner becomes the joined one
  o.edges[before] = {label, EdgeKind::kDrawn, 0};
  erase(o, i, i);
  return "";
}

// The wall edits: move (its ends sliding along its neighbours' lines, so
// square corners stay square), delete (its neighbours extended to meet).
std::string wall_edit(EditableOutline& o, const PlacedEdit& pe, size_t& next_label) {
  Ring& r = o.polygon;
  const size_t n = r.size();
  const LayoutEdit& e = pe.edit;
  const bool remove = e.op == LayoutEdit::Op::kDeleteWall;
  if (remove && n <= 3) return "a room keeps at least three walls";
  double d = 0;
  const size_t i = nearest_edge(r, pe.at, d);
  if (d > o.tol.reach) return at_text("wall", e.at, o.tol.reach);
  const size_t j = (i + 1) % n, before = (i + n - 1) % n, after = (j + 1) % n;
  if (!remove) {
    const MovedWall m = moved_wall(r, i, e.by, o.tol.step_angle);
    EditableOutline moved;
    moved.tol = o.tol;
    moved.openings = std::move(o.openings);
    // Each corner of the moved ring with the edge that starts at it and
    // whether it was seen (with_moved_wall's order): a step is a drawn edge,
    // the moved corners are unseen.
    auto add = [&](const V2& p, OutlineEdge edge, bool seen) {
      moved.polygon.push_back(p);
      moved.edges.push_back(std::move(edge));
      moved.corner_seen.push_back(seen);
    };
    for (size_t k = 0; k < n; ++k) {
      if (k == i) {
        if (m.step_at_start)
          add(r[i], {make_id(IdKind::kEdit, next_label++), EdgeKind::kDrawn, 0}, o.corner_seen[i]);
        add(m.start, o.edges[i], false);
      } else if (k == j) {
        if (m.step_at_end)
          add(m.end, {make_id(IdKind::kEdit, next_label++), EdgeKind::kDrawn, 0}, false);
        add(m.step_at_end ? r[j] : m.end, o.edges[j], m.step_at_end && o.corner_seen[j]);
      } else {
        add(r[k], o.edges[k], o.corner_seen[k]);
      }
    }
    o = std::move(moved);
    return "";
  }
  const auto p = meet(r[before], r[i], r[j], r[after]);
  if (!p) return "its neighbours are parallel: they never meet";
  r[i] = *p;
  o.corner_seen[i] = false;
  erase(o, j, i);
  return "";
}

// A typed length: the wall's end (the corner after it) slides along its
// line to the length; the next wall moves parallel to itself to meet it
// there, its far end sliding along the wall after it (as a moved wall's do).
std::string length_edit(EditableOutline& o, const PlacedEdit& pe) {
  Ring& r = o.polygon;
  const size_t n = r.size();
  double d = 0;
  const size_t i = nearest_edge(r, pe.at, d);
  if (d > o.tol.reach) return at_text("wall", pe.edit.at, o.tol.reach);
  const size_t j = (i + 1) % n, after = (j + 1) % n, beyond = (after + 1) % n;
  const V2 u = (r[j] - r[i]).normalized(), v = r[after] - r[j];
  // Parallel within about 0.5 deg: the next wall carries the line on, no corner to move.
  if (std::abs(u.x() * v.y() - u.y() * v.x()) < 0.01 * v.norm())
    return "the next wall runs on along this one: no corner to move";
  const V2 end = r[i] + pe.edit.by * u;
  const auto far = meet(end, end + v, r[after], r[beyond]);
  r[j] = end;
  r[after] = far ? *far : end + v;
  o.corner_seen[j] = o.corner_seen[after] = false;
  return "";
}

// Where the line through `a` along `u` crosses the outline: t along the
// line, the edge crossed and the point.
struct Crossing {
  double t = 0;
  size_t edge = 0;
  V2 p{0, 0};
};

std::vector<Crossing> crossings(const Ring& r, const V2& a, const V2& u) {
  std::vector<Crossing> xs;
  const size_t n = r.size();
  for (size_t i = 0; i < n; ++i) {
    const V2 p = r[i], q = r[(i + 1) % n];
    const auto m = meet(a, a + u, p, q);
    if (!m) continue;
    const double s = (*m - p).dot(q - p) / (q - p).squaredNorm();
    if (s >= 0 && s < 1) xs.push_back({(*m - a).dot(u), i, *m});
  }
  std::sort(xs.begin(), xs.end(), [](const Crossing& x, const Crossing& y) { return x.t < y.t; });
  return xs;
}

// The outline from crossing `from` forwards to crossing `to`, closed by the
// drawn wall (labelled `label`, not seen) from `to` back to `from`.
EditableOutline piece(const EditableOutline& o, const Crossing& from, const Crossing& to,
                      const std::string& label) {
  const size_t n = o.polygon.size();
  EditableOutline out;
  out.tol = o.tol;
  out.openings = o.openings;
  auto add = [&](const V2& p, size_t edge, bool seen_corner) {
    if (!out.polygon.empty() && (out.polygon.back() - p).norm() < 0.01) {
      // The line crossed at this corner: one point, the later edge out of it.
      out.edges.back() = o.edges[edge];
      out.corner_seen.back() = seen_corner;
      return;
    }
    out.polygon.push_back(p);
    out.edges.push_back(o.edges[edge]);
    out.corner_seen.push_back(seen_corner);
  };
  add(from.p, from.edge, false);
  for (size_t k = (from.edge + 1) % n;; k = (k + 1) % n) {
    add(o.polygon[k], k, o.corner_seen[k]);
    if (k == to.edge) break;
  }
  if ((out.polygon.back() - to.p).norm() >= 0.01) {
    out.polygon.push_back(to.p);
    out.corner_seen.push_back(false);
  } else {
    out.edges.pop_back();  // the wall line starts at that corner
  }
  out.edges.push_back({label, EdgeKind::kDrawn, 0});
  return out;
}

// A wall drawn across the outline: the line carried on both ways to where it
// leaves the room, the outline cut along it, the larger part kept (the room;
// a corridor seen through a door stays out).
std::string draw_wall(EditableOutline& o, const PlacedEdit& pe, const std::string& label) {
  const V2 a = pe.at;
  const double len = (pe.to - a).norm();
  if (len < o.tol.min_wall) return "the wall line is shorter than layout.edit_min_wall";
  const V2 u = (pe.to - a) / len;
  const std::vector<Crossing> xs = crossings(o.polygon, a, u);
  // Along the line, the stretches inside the room are every other one; the
  // one nearest the drawn stroke is cut.
  int best = -1;
  double best_gap = 1e18;
  for (size_t k = 0; k + 1 < xs.size(); k += 2) {
    const double gap = std::max({0.0, xs[k].t - len, -xs[k + 1].t});
    if (gap < best_gap) best_gap = gap, best = int(k);
  }
  if (best < 0 || best_gap > o.tol.reach) return "the wall line crosses no part of the room";
  const Crossing &p = xs[size_t(best)], &q = xs[size_t(best) + 1];
  if (p.edge == q.edge) return "the wall line runs along a wall";
  EditableOutline one = piece(o, p, q, label), other = piece(o, q, p, label);
  o = signed_area(one.polygon) >= signed_area(other.polygon) ? std::move(one) : std::move(other);
  return "";
}

// The opening centred nearest `at`, within reach; null for none.
EditableOutline::Opening* opening_near(EditableOutline& o, const V2& at) {
  EditableOutline::Opening* nearest = nullptr;
  for (auto& op : o.openings)
    if ((op.centre - at).norm() <= o.tol.reach &&
        (!nearest || (op.centre - at).norm() < (nearest->centre - at).norm()))
      nearest = &op;
  return nearest;
}

std::string opening_edit(EditableOutline& o, const PlacedEdit& pe) {
  const LayoutEdit& e = pe.edit;
  if (e.op == LayoutEdit::Op::kEditOpening) {
    EditableOutline::Opening* nearest = opening_near(o, pe.at);
    if (!nearest) return at_text("opening", e.at, o.tol.reach);
    size_t edge = 0;
    double offset = 0;
    if (!place_opening(o.polygon, pe.to, e.width, edge, offset, o.tol.opening_reach))
      return "it does not fit a wall there";
    *nearest = {nearest->id, nearest->kind, pe.to, e.width, e.sill, e.head};
    return "";
  }
  if (e.op == LayoutEdit::Op::kRemoveOpening) {
    // By where it is (what a new run cannot renumber), or by its id.
    const EditableOutline::Opening* gone = nullptr;
    if (e.id.empty()) {
      gone = opening_near(o, pe.at);
      if (!gone) return at_text("opening", e.at, o.tol.reach);
    }
    for (size_t k = 0; k < o.openings.size(); ++k)
      if (gone ? &o.openings[k] == gone : o.openings[k].id == e.id) {
        o.openings.erase(o.openings.begin() + long(k));
        return "";
      }
    return "no opening " + e.id;
  }
  size_t edge = 0;
  double offset = 0;
  if (!place_opening(o.polygon, pe.at, e.width, edge, offset, o.tol.opening_reach))
    return at_text("wall it fits", e.at, o.tol.opening_reach);
  // The first free number of its kind.
  const OpeningKind kind = e.door ? OpeningKind::kDoor : OpeningKind::kWindow;
  const IdKind id_kind = e.door ? IdKind::kDoor : IdKind::kWindow;
  size_t k = 1;
  auto taken = [&](size_t number) {
    return std::any_of(o.openings.begin(), o.openings.end(),
                       [&](const auto& op) { return op.id == make_id(id_kind, number); });
  };
  while (taken(k)) ++k;
  o.openings.push_back({make_id(id_kind, k), kind, pe.at, e.width, e.sill, e.head});
  return "";
}

// One edit on a copy; "" when done, else why not (the copy is then dropped).
std::string apply_one(EditableOutline& o, const PlacedEdit& pe, size_t& next_label) {
  using Op = LayoutEdit::Op;
  switch (pe.edit.op) {
    case Op::kMoveCorner:
    case Op::kInsertCorner:
    case Op::kDeleteCorner:
      return corner_edit(o, pe, make_id(IdKind::kEdit, next_label++));
    case Op::kMoveWall:
    case Op::kDeleteWall:
      return wall_edit(o, pe, next_label);
    case Op::kSetWallLength:
      return length_edit(o, pe);
    case Op::kDrawWall:
      return draw_wall(o, pe, make_id(IdKind::kEdit, next_label++));
    case Op::kAddOpening:
    case Op::kRemoveOpening:
    case Op::kEditOpening:
      return opening_edit(o, pe);
  }
  return "unknown edit";
}

}  // namespace

MovedWall moved_wall(const Ring& r, size_t i, double by, double step_angle) {
  const size_t n = r.size(), j = (i + 1) % n, before = (i + n - 1) % n, after = (j + 1) % n;
  const V2 dir = (r[j] - r[i]).normalized(), out(dir.y(), -dir.x());
  const V2 a = r[i] + by * out, b = r[j] + by * out;
  // A neighbour crossing the wall's line at more than this slides; nearer in
  // line, its end would run off along it (1 / tan 20 deg = 2.7 m per metre).
  const double in_line = std::cos(step_angle * std::numbers::pi / 180);
  auto slide = [&](const V2& p, const V2& q) -> std::optional<V2> {
    const V2 d = q - p;
    if (!(d.norm() > 1e-9) || std::abs(d.normalized().dot(dir)) > in_line) return std::nullopt;
    return meet(a, b, p, q);
  };
  const auto na = slide(r[before], r[i]), nb = slide(r[j], r[after]);
  MovedWall m;
  m.start = na ? *na : a;
  m.end = nb ? *nb : b;
  m.step_at_start = !na && std::abs(by) > 1e-9;
  m.step_at_end = !nb && std::abs(by) > 1e-9;
  return m;
}

Ring with_moved_wall(const Ring& r, size_t i, const MovedWall& m) {
  const size_t n = r.size(), j = (i + 1) % n;
  Ring out;
  for (size_t k = 0; k < n; ++k) {
    if (k == i) {
      if (m.step_at_start) out.push_back(r[i]);
      out.push_back(m.start);
    } else if (k == j) {
      out.push_back(m.end);
      if (m.step_at_end) out.push_back(r[j]);
    } else {
      out.push_back(r[k]);
    }
  }
  return out;
}

bool place_opening(const Ring& polygon, const V2& c, double width, size_t& edge, double& offset,
                   double reach) {
  double d = 0;
  edge = nearest_edge(polygon, c, d);
  if (d > reach) return false;
  const V2 a = polygon[edge], b = polygon[(edge + 1) % polygon.size()];
  const double len = (b - a).norm();
  if (len < width) return false;
  offset = std::clamp((c - a).dot((b - a) / len) - width / 2, 0.0, len - width);
  return true;
}

std::vector<std::string> apply_layout_edits(EditableOutline& o, const std::vector<PlacedEdit>& e) {
  std::vector<std::string> out;
  size_t next_label = 1;
  for (const PlacedEdit& pe : e) {
    EditableOutline copy = o;
    std::string why = apply_one(copy, pe, next_label);
    if (why.empty() && !valid(copy.polygon, o.tol.min_area))
      why = "the outline would cross itself or vanish";
    if (why.empty()) o = std::move(copy);
    out.push_back(why);
  }
  return out;
}

void check_edit_reach(const std::vector<PlacedEdit>& placed, const V2& lo, const V2& hi) {
  const double reach = std::max(100.0, 10 * (hi - lo).norm());
  for (size_t i = 0; i < placed.size(); ++i) {
    const LayoutEdit& e = placed[i].edit;
    const std::string name =
        "layout edit " + std::to_string(i + 1) + " (" + layout_edit_name(e.op) + ")";
    auto far = [&](const V2& q) {
      const V2 out = (lo - q).cwiseMax(q - hi).cwiseMax(V2(0, 0));
      return !q.allFinite() || out.norm() > reach;
    };
    if (far(placed[i].at) || far(placed[i].to))
      throw InputError(name, "",
                       "a point lies more than " + std::to_string(int(reach)) +
                           " m outside the scan (the scan frame's x, z, metres)");
    for (const double v : {e.by, e.width, e.sill, e.head})
      if (!std::isfinite(v) || std::abs(v) > reach)
        throw InputError(
            name, "", "a length is beyond " + std::to_string(int(reach)) + " m (the scan's reach)");
  }
}

}  // namespace holo
