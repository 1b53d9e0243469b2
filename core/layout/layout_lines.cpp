// Written by hand: the dominant directions, the 1D offset histograms and the
// gap filling are a few loops each over plain points. CGAL's
// Shape_regularization needs a QP solver (OSQP) Debian does not ship for its
// angle and offset regularization, and its grouping functions would still
// leave the snapping and merging to us.
#include "layout_lines.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace holo {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;

// Angle of a direction, folded into [0, pi).
double fold(const V2& d) {
  double a = std::atan2(d.y(), d.x());
  if (a < 0) a += kPi;
  if (a >= kPi) a -= kPi;
  return a;
}

// Smallest angle between two undirected directions, radians.
double angle_between(const V2& a, const V2& b) {
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized()))));
}

V2 from_angle(double a) {
  return V2(std::cos(a), std::sin(a));
}

// A weighted histogram of folded angles in 1 degree bins (its resolution),
// smoothed over +-`smooth` degrees.
std::vector<double> angle_histogram(const std::vector<std::pair<double, double>>& aw,
                                    double smooth) {
  std::vector<double> h(180, 0.0), s(180, 0.0);
  const int r = int(std::lround(smooth));
  for (const auto& [a, w] : aw) h[size_t(std::floor(a / kDeg)) % 180] += w;
  for (int i = 0; i < 180; ++i)
    for (int k = -r; k <= r; ++k) s[size_t(i)] += h[size_t(((i + k) % 180 + 180) % 180)];
  return s;
}

// The weighted circular mean of the angles within `within` degrees of `around`.
double refine_angle(const std::vector<std::pair<double, double>>& aw, double around,
                    double within) {
  double sx = 0, sy = 0;
  for (const auto& [a, w] : aw) {
    double d = a - around;
    if (d > kPi / 2) d -= kPi;
    if (d < -kPi / 2) d += kPi;
    if (std::abs(d) > within * kDeg) continue;
    sx += w * std::cos(2 * a);
    sy += w * std::sin(2 * a);
  }
  if (sx == 0 && sy == 0) return around;
  double a = 0.5 * std::atan2(sy, sx);
  return a < 0 ? a + kPi : a;
}

// Where along the line vertical points were seen (any height, and high).
void measure(LayoutLine& l, const std::vector<WallPoint>& pts, const LineOptions& o, double tmin,
             double tmax) {
  l.t0 = tmin;
  const size_t n = size_t(std::max(1.0, std::ceil((tmax - tmin) / l.step)));
  l.seen.assign(n, 0);
  l.high.assign(n, 0);
  l.top = 0;
  if (l.excluded) return;
  const V2 nrm = l.normal();
  const double cos_n = std::cos(o.measure_angle * kDeg);
  double facing = 0, on = 0;
  std::vector<double> heights;
  for (const WallPoint& w : pts) {
    if (std::abs(l.offset_of(w.p)) > o.near || std::abs(w.n.dot(nrm)) < cos_n) continue;
    const double k = std::floor((l.t_of(w.p) - tmin) / l.step);
    if (k < 0 || k >= double(n)) continue;
    facing += w.n.dot(nrm) > 0 ? 1 : -1;
    ++on;
    l.top = std::max(l.top, w.h);
    heights.push_back(w.h);
    l.seen[size_t(k)] = 1;
    if (w.h >= o.high_from) l.high[size_t(k)] = 1;
  }
  l.tall = 0;
  if (!heights.empty()) {
    const size_t q = std::min(heights.size() - 1, size_t(o.tall_share * double(heights.size())));
    std::nth_element(heights.begin(), heights.begin() + long(q), heights.end());
    l.tall = heights[q];
  }
  size_t seen = 0;
  for (uint8_t s : l.seen) seen += s;
  l.support = double(seen) * l.step;
  // Four in five points facing one way (by default): seen from that side.
  l.front = on >= o.front_points && std::abs(facing) >= o.front_agreement * on
                ? V2(facing > 0 ? nrm : V2(-nrm))
                : V2(0, 0);
  const size_t gap = size_t(std::round(o.max_gap / l.step));
  fill_gaps(l.seen, gap);
  fill_gaps(l.high, gap);
}

bool same_line(const LayoutLine& a, const LayoutLine& b, double max_angle, double max_offset) {
  if (angle_between(a.dir, b.dir) > max_angle) return false;
  return std::abs(a.offset_of(b.point)) < max_offset && std::abs(b.offset_of(a.point)) < max_offset;
}

int priority(LayoutLine::Source s) {
  return s == LayoutLine::Source::kWall ? 0 : s == LayoutLine::Source::kEvidence ? 1 : 2;
}

// Lines across each detected wall where it stops being
// seen, along the dominant direction nearest its perpendicular: where a room
// seen only in part ends, unless a line already runs there.
std::vector<LayoutLine> wall_end_lines(const std::vector<LayoutLine>& lines,
                                       const std::vector<V2>& directions, const LineOptions& o) {
  std::vector<LayoutLine> out;
  for (const LayoutLine& l : lines) {
    double ta = 0, tb = 0;
    if (l.source != LayoutLine::Source::kWall || l.support < o.wall_end_support ||
        !l.seen_ends(ta, tb))
      continue;
    V2 across = l.normal();
    double best = 0;
    for (const V2& d : directions)
      if (std::abs(d.dot(l.normal())) > best) best = std::abs(d.dot(l.normal())), across = d;
    for (double t : {ta, tb}) {
      LayoutLine e;
      e.source = LayoutLine::Source::kWallEnd;
      e.point = l.point + t * l.dir;
      e.dir = across;
      auto near_e = [&](const LayoutLine& k) {
        return same_line(k, e, o.same_angle * kDeg, o.same_distance);
      };
      if (std::none_of(lines.begin(), lines.end(), near_e) &&
          std::none_of(out.begin(), out.end(), near_e))
        out.push_back(e);
    }
  }
  return out;
}

}  // namespace

void fill_gaps(std::vector<uint8_t>& f, size_t max_gap) {
  size_t i = 0;
  while (i < f.size() && !f[i]) ++i;
  while (i < f.size()) {
    size_t j = i;
    while (j < f.size() && f[j]) ++j;
    size_t k = j;
    while (k < f.size() && !f[k]) ++k;
    if (k < f.size() && k - j <= max_gap) std::fill(f.begin() + long(j), f.begin() + long(k), 1);
    i = k;
  }
}

bool LayoutLine::seen_at(const V2& q) const {
  const double k = std::floor((t_of(q) - t0) / step);
  return k >= 0 && k < double(seen.size()) && seen[size_t(k)];
}

double share_marked(const std::vector<uint8_t>& f, double t0, double step, double ta, double tb) {
  if (f.empty() || tb <= ta) return 0;
  const long k0 = long(std::floor((ta - t0) / step)), k1 = long(std::ceil((tb - t0) / step));
  long total = 0, on = 0;
  for (long k = k0; k < k1; ++k) {
    ++total;
    if (k >= 0 && k < long(f.size()) && f[size_t(k)]) ++on;
  }
  return total > 0 ? double(on) / double(total) : 0;
}

bool LayoutLine::seen_ends(double& ta, double& tb) const {
  const auto first = std::find(seen.begin(), seen.end(), 1);
  if (first == seen.end()) return false;
  const auto last = std::find(seen.rbegin(), seen.rend(), 1);
  ta = t0 + step * double(first - seen.begin());
  tb = t0 + step * double(seen.rend() - last);
  return true;
}

std::vector<V2> dominant_directions(const std::vector<std::pair<V2, double>>& weighted_dirs,
                                    const std::vector<WallPoint>& pts, const LineOptions& o) {
  std::vector<std::pair<double, double>> aw;
  for (const auto& [d, w] : weighted_dirs) aw.emplace_back(fold(d), w);
  if (aw.empty())
    for (const WallPoint& p : pts) aw.emplace_back(fold(V2(-p.n.y(), p.n.x())), 1.0);
  std::vector<V2> dirs;
  if (aw.empty()) return {V2(1, 0), V2(0, 1)};
  std::vector<double> h = angle_histogram(aw, o.direction_smooth);
  const double top = *std::max_element(h.begin(), h.end());
  for (int k = 0; k < 4; ++k) {
    const size_t i = size_t(std::max_element(h.begin(), h.end()) - h.begin());
    if (h[i] <= o.direction_share * top) break;
    const double a = refine_angle(aw, (double(i) + 0.5) * kDeg, o.direction_refine);
    dirs.push_back(from_angle(a));
    const int clear = int(std::lround(o.direction_clear));
    for (int j = -clear; j <= clear; ++j) h[size_t(((int(i) + j) % 180 + 180) % 180)] = 0;
  }
  const V2 perp(-dirs[0].y(), dirs[0].x());
  bool have = false;
  for (const V2& d : dirs) have |= angle_between(d, perp) < o.direction_perp * kDeg;
  if (!have) dirs.push_back(perp);
  return dirs;
}

std::vector<LayoutLine> evidence_lines(const std::vector<WallPoint>& pts,
                                       const std::vector<V2>& directions, const LineOptions& o) {
  std::vector<LayoutLine> out;
  const double bin = o.evidence_bin, cos_n = std::cos(o.evidence_angle * kDeg);
  for (const V2& d : directions) {
    const V2 nrm(-d.y(), d.x());
    std::map<long, std::vector<const WallPoint*>> bins;  // offset bin -> points
    for (const WallPoint& w : pts)
      if (std::abs(w.n.dot(nrm)) >= cos_n) bins[long(std::floor(w.p.dot(nrm) / bin))].push_back(&w);
    auto count = [&](long b) {
      const auto it = bins.find(b);
      return it == bins.end() ? 0.0 : double(it->second.size());
    };
    std::vector<std::pair<double, LayoutLine>> found;  // (strength, line)
    for (const auto& [b, list] : bins) {
      const double c = count(b - 1) + 2 * count(b) + count(b + 1);
      if (c < 2 * count(b - 1) + count(b - 2) + count(b) ||
          c < count(b) + 2 * count(b + 1) + count(b + 2))
        continue;  // not a local maximum of the smoothed histogram
      double sum = 0;
      std::set<long> along;
      size_t n = 0;
      for (long k = b - 2; k <= b + 2; ++k) {
        const auto it = bins.find(k);
        if (it == bins.end()) continue;
        for (const WallPoint* w : it->second) {
          sum += w->p.dot(nrm);
          along.insert(long(std::floor(w->p.dot(d) / o.support_bin)));
          ++n;
        }
      }
      if (double(n) < o.evidence_points ||
          double(along.size()) * o.support_bin < o.evidence_support)
        continue;
      LayoutLine l;
      l.source = LayoutLine::Source::kEvidence;
      l.dir = d;
      l.point = nrm * (sum / double(n));
      l.support = double(along.size()) * o.support_bin;
      found.emplace_back(l.support, l);
    }
    // The strongest first; weaker ones near a stronger (echo_distance) are its echo.
    std::sort(found.begin(), found.end(),
              [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<LayoutLine> kept;
    for (const auto& [s, l] : found) {
      bool echo = false;
      for (const LayoutLine& k : kept) echo |= std::abs(k.offset_of(l.point)) < o.echo_distance;
      if (!echo && kept.size() < size_t(o.evidence_max_lines)) kept.push_back(l);
    }
    out.insert(out.end(), kept.begin(), kept.end());
  }
  return out;
}

std::vector<LayoutLine> footprint_lines(const Ring& footprint, const std::vector<V2>& directions,
                                        const LineOptions& o,
                                        const std::vector<ExtentBand>& extent) {
  std::vector<LayoutLine> out;
  const Ring r = simplify_ring(footprint, o.footprint_simplify);
  for (size_t i = 0; i < r.size(); ++i) {
    const V2 a = r[i], b = r[(i + 1) % r.size()];
    if ((b - a).norm() < o.footprint_min_edge) continue;
    LayoutLine l;
    l.source = LayoutLine::Source::kFootprint;
    l.point = (a + b) / 2;
    l.dir = (b - a).normalized();
    bool snapped = false;
    for (const V2& d : directions)
      if (angle_between(l.dir, d) < o.footprint_snap * kDeg) {
        l.dir = d;
        snapped = true;
      }
    // Short edges off every direction are where the alpha shape cut a corner.
    if (snapped || (b - a).norm() >= o.footprint_free_edge) out.push_back(l);
  }
  // A side never seen has no wall and often no straight footprint edge (the
  // floor seen there frays out diagonally): offer the straight side a person
  // would draw, along each dominant direction at the footprint's far extent.
  for (size_t k = 0; k < directions.size(); ++k) {
    const V2 d = directions[k], n(-d.y(), d.x());
    size_t lo = 0, hi = 0;
    for (size_t i = 1; i < footprint.size(); ++i) {
      if (footprint[i].dot(n) < footprint[lo].dot(n)) lo = i;
      if (footprint[i].dot(n) > footprint[hi].dot(n)) hi = i;
    }
    std::vector<V2> at = {footprint[lo], footprint[hi]};
    // And at the ends of the band where the scan saw the room: past a narrow
    // spike of floor (seen through a door, under a table, a meshing whisker),
    // or out to where little was seen. The far extent stays on offer too: an
    // acute corner's tip is its far extent, which the band would cut off.
    if (k < extent.size() && extent[k].main) {
      at.push_back(extent[k].normal * extent[k].lo);
      at.push_back(extent[k].normal * extent[k].hi);
    }
    for (const V2& p : at) {
      LayoutLine l;
      l.source = LayoutLine::Source::kFootprint;
      l.point = p;
      l.dir = d;
      out.push_back(l);
    }
  }
  return out;
}

std::vector<ExtentBand> room_extent(const std::vector<V2>& low, const std::vector<V2>& directions,
                                    double share, const LineOptions& o) {
  std::vector<ExtentBand> out;
  if (low.size() < 100) return out;
  std::vector<double> off(low.size());
  for (const V2& d : directions) {
    ExtentBand b;
    // The room's two main directions: a third (a slanted wall) would cut the
    // corners of the box.
    const double c = std::abs(d.dot(directions[0]));
    b.main = c > std::cos(o.main_angle * kDeg) || c < std::sin(o.main_angle * kDeg);
    b.normal = V2(-d.y(), d.x());
    for (size_t i = 0; i < low.size(); ++i) off[i] = low[i].dot(b.normal);
    const size_t a = size_t(double(off.size() - 1) * share), z = off.size() - 1 - a;
    std::nth_element(off.begin(), off.begin() + long(a), off.end());
    b.lo = off[a];
    std::nth_element(off.begin(), off.begin() + long(z), off.end());
    b.hi = off[z];
    out.push_back(b);
  }
  return out;
}

void extend_to_walls(std::vector<ExtentBand>& extent, const std::vector<V2>& directions,
                     std::vector<LayoutLine>& lines, const std::optional<V2>& viewpoint,
                     double eye_height, const LineOptions& o) {
  const std::vector<ExtentBand> before = extent;
  for (const LayoutLine& l : lines) {
    double ta = 0, tb = 0;
    if ((l.source != LayoutLine::Source::kWall && l.source != LayoutLine::Source::kEvidence) ||
        l.excluded || !l.seen_from_one_side() || l.top < eye_height ||
        l.support < o.extend_support || (viewpoint && l.front.dot(*viewpoint - l.point) <= 0) ||
        !l.seen_ends(ta, tb))
      continue;
    for (const double t : {ta, tb}) {
      const V2 q = l.point + t * l.dir;
      for (ExtentBand& b : extent) {
        if (std::abs(b.normal.dot(l.dir)) < std::cos(o.band_angle * kDeg)) continue;  // this band's
        b.lo = std::min(b.lo, q.dot(b.normal));
        b.hi = std::max(b.hi, q.dot(b.normal));
      }
    }
  }
  for (size_t k = 0; k < extent.size() && k < directions.size(); ++k)
    for (const auto& [now, was] :
         {std::pair{extent[k].lo, before[k].lo}, std::pair{extent[k].hi, before[k].hi}}) {
      if (std::abs(now - was) < o.band_step) continue;  // a few centimetres: no side of its own
      LayoutLine e;
      e.source = LayoutLine::Source::kFootprint;
      e.point = extent[k].normal * now;
      e.dir = directions[k];
      // Unless a line runs there already (as footprint lines merge).
      if (std::none_of(lines.begin(), lines.end(), [&](const LayoutLine& m) {
            return same_line(m, e, o.same_angle * kDeg, o.same_distance);
          }))
        lines.push_back(e);
    }
}

std::vector<LayoutLine> regularize(std::vector<LayoutLine> lines, const std::vector<V2>& directions,
                                   const std::vector<WallPoint>& pts, const LineOptions& o) {
  // A short wall's fitted direction is uncertain (a centimetre of warp over a
  // metre is half a degree): it snaps within the angle its length allows.
  for (LayoutLine& l : lines)
    if (l.source == LayoutLine::Source::kWall) {
      const double tol =
          std::max(o.snap_angle * kDeg, std::atan2(o.snap_offset, std::max(l.support, 0.1)));
      for (const V2& d : directions)
        if (angle_between(l.dir, d) < tol) l.dir = d;
    }
  std::stable_sort(lines.begin(), lines.end(), [](const LayoutLine& a, const LayoutLine& b) {
    return priority(a.source) != priority(b.source) ? priority(a.source) < priority(b.source)
                                                    : a.support > b.support;
  });
  std::vector<LayoutLine> kept;
  for (LayoutLine& l : lines) {
    // The footprint runs a cell or two inside the walls it follows.
    const bool fp = l.source == LayoutLine::Source::kFootprint;
    const double dist = fp ? o.same_distance : o.merge_distance;
    const double angle = (fp ? o.same_angle : o.merge_angle) * kDeg;
    bool merged = false;
    for (LayoutLine& k : kept)
      if (same_line(k, l, angle, dist)) {
        merged = true;
        break;
      }
    if (!merged) kept.push_back(std::move(l));
  }
  // Where each was seen, over the extent of the vertical points around the room.
  auto measure_all = [&](std::vector<LayoutLine>& ls) {
    for (LayoutLine& l : ls) {
      double lo = 1e30, hi = -1e30;
      for (const WallPoint& w : pts) {
        lo = std::min(lo, l.t_of(w.p));
        hi = std::max(hi, l.t_of(w.p));
      }
      measure(l, pts, o, lo - 1, hi + 1);
    }
  };
  measure_all(kept);
  std::vector<LayoutLine> ends = wall_end_lines(kept, directions, o);
  measure_all(ends);
  for (LayoutLine& e : ends) kept.push_back(std::move(e));
  return kept;
}

}  // namespace holo
