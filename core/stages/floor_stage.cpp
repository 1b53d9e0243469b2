// PCL's SACSegmentation with an axis and an angle tolerance finds the planes.
#include "floor_stage.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include "align_stage.h"
#include "colours.h"
#include "display.h"
#include "downsample_stage.h"
#include "import_stage.h"
#include "io/output_files.h"
#include "io/ply_writer.h"
#include "outline_stage.h"
#include "plane_fit.h"
#include "plane_ransac.h"
#include "polygon2d.h"
#include "scan_frame_json.h"
#include "stage.h"

namespace holo {

SegmentLabels FloorOut::labels(size_t points) const {
  SegmentLabels l(points);
  if (floor) l.add(*floor);
  if (ceiling) l.add(*ceiling);
  return l;
}

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

// Horizontal planes of at least min_area, largest first (as RANSAC finds them).
std::vector<Segment> horizontal_planes(const DownsampleOut& down, const FloorOptions& o,
                                       const StageContext& ctx) {
  const PointCloud& pc = down.cloud;
  const double cos_n = std::cos(o.normal_angle * kDeg),
               cos_in = std::cos(o.inlier_normal_angle * kDeg);
  std::vector<uint32_t> rest;
  for (uint32_t i = 0; i < pc.size(); ++i)
    if (std::abs(pc.normals[i].y()) >= cos_n) rest.push_back(i);
  PlaneRansac ransac(pc.positions);
  std::vector<Segment> found;
  std::vector<uint32_t> inl;
  for (int k = 0; k < o.max_planes && rest.size() >= 3; ++k) {
    ctx.step(0.9 * k / o.max_planes);
    Plane pl;
    if (!ransac.find(rest, Vec3(0, 1, 0), PlaneRansac::Axis::kNormalAlong, o.distance,
                     o.angle * kDeg, o.iterations, pl, inl))
      break;
    // Inliers must also face along the plane's normal (not a wall's foot).
    Segment c;
    for (uint32_t i : inl)
      if (std::abs(pc.normals[i].cast<double>().dot(pl.normal)) >= cos_in) c.inliers.push_back(i);
    // Remove what RANSAC took, whether or not it qualifies, so the loop moves on.
    std::vector<char> used(pc.size(), 0);
    for (uint32_t i : inl) used[i] = 1;
    std::erase_if(rest, [&](uint32_t i) { return used[i] != 0; });
    if (c.inliers.size() < 3) continue;
    c.plane = oriented(fit_plane(pc.positions, c.inliers), Vec3d::UnitY());
    c.area = double(c.inliers.size()) * down.voxel_area();
    // RANSAC finds the largest plane first only as a rule: a small one drawn
    // first (a desk seen at a lucky angle) does not end the search.
    if (c.area < o.min_area) continue;
    found.push_back(std::move(c));
  }
  return found;
}

Segment named(Segment s, const char* id, SegmentKind kind, bool facing_up) {
  s.id = id;
  s.kind = kind;
  if (!facing_up) s.plane = oriented(s.plane, -Vec3d::UnitY());
  return s;
}

// How much of the scan lies more than 15 cm below and above each plane.
void measure_sides(const PointCloud& pc, const std::vector<Segment>& found,
                   std::vector<HorizontalCandidate>& out) {
  std::vector<float> ys;
  ys.reserve(pc.size());
  for (const Vec3& q : pc.positions) ys.push_back(q.y());
  std::sort(ys.begin(), ys.end());
  const double n = double(std::max<size_t>(1, ys.size()));
  for (const Segment& c : found) {
    HorizontalCandidate h;
    h.level = c.level();
    h.area = c.area;
    h.below =
        double(std::lower_bound(ys.begin(), ys.end(), float(h.level - 0.15)) - ys.begin()) / n;
    h.above = double(ys.end() - std::upper_bound(ys.begin(), ys.end(), float(h.level + 0.15))) / n;
    out.push_back(h);
  }
}

// The candidate at the user's height (within 15 cm), or none.
std::optional<size_t> at_height(const std::vector<HorizontalCandidate>& c, double level) {
  std::optional<size_t> best;
  for (size_t i = 0; i < c.size(); ++i)
    if (std::abs(c[i].level - level) < 0.15 &&
        (!best || std::abs(c[i].level - level) < std::abs(c[*best].level - level)))
      best = i;
  return best;
}

// The floor: the largest candidate with (almost) nothing below it; below the
// head when the scan started there.
std::optional<size_t> choose_floor(std::vector<HorizontalCandidate>& c, const FloorOptions& o,
                                   std::optional<double> head, const StageContext& ctx) {
  if (o.floor_at) {
    if (auto i = at_height(c, *o.floor_at)) {
      c[*i].why = "the user's choice (floor.floor_at)";
      return i;
    }
    ctx.warn("no horizontal plane within 15 cm of floor.floor_at = " + fmt(*o.floor_at) +
             " m: chose the floor automatically");
  }
  std::optional<size_t> best;
  for (size_t i = 0; i < c.size(); ++i) {
    if (head && c[i].level > *head - 0.3) {
      c[i].why = "not below the wearer's head: not the floor";
    } else if (c[i].below > o.max_outside) {
      c[i].why = fmt(100 * c[i].below) + " % of the scan lies below it: not the floor";
    } else if (!best || c[i].area > c[*best].area) {
      best = i;
    }
  }
  if (!best) {  // nothing has the room above it: the one with the least below it, if below the head
    for (size_t i = 0; i < c.size(); ++i)
      if ((!head || c[i].level <= *head - 0.3) && (!best || c[i].below < c[*best].below)) best = i;
    if (best)
      ctx.warn("no plane has at most floor.max_outside of the scan below it: took the one at " +
               fmt(c[*best].level) + " m (" + fmt(100 * c[*best].below) + " % below)");
  }
  if (best) c[*best].why = "the largest plane with the room above it";
  for (size_t i = 0; i < c.size(); ++i)
    if (best && i != *best && c[i].why.empty())
      c[i].why = "the room lies above it too, but it is smaller than the floor";
  return best;
}

// The ceiling: the largest candidate with (almost) nothing above it, far
// enough above the floor; above the head when the scan started there.
std::optional<size_t> choose_ceiling(std::vector<HorizontalCandidate>& c, size_t fi,
                                     const FloorOptions& o, std::optional<double> head,
                                     const StageContext& ctx) {
  if (o.ceiling_at) {
    if (auto i = at_height(c, *o.ceiling_at); i && *i != fi) {
      c[*i].why = "the user's choice (floor.ceiling_at)";
      return i;
    }
    ctx.warn("no horizontal plane within 15 cm of floor.ceiling_at = " + fmt(*o.ceiling_at) +
             " m: chose the ceiling automatically");
  }
  std::optional<size_t> best;
  for (size_t i = 0; i < c.size(); ++i) {
    if (i == fi || c[i].level < c[fi].level) continue;  // below the floor: said why already
    c[i].why.clear();
    if (c[i].level - c[fi].level < o.min_height) {
      c[i].why = "less than floor.min_height above the floor: furniture or clutter";
    } else if (head && c[i].level < *head) {
      c[i].why = "below the wearer's head: not the ceiling";
    } else if (c[i].above > o.max_outside) {
      c[i].why = fmt(100 * c[i].above) + " % of the scan lies above it: not the ceiling";
    } else if (!best || c[i].area > c[*best].area) {
      best = i;
    }
  }
  if (best) c[*best].why = "the largest plane with the room below it";
  for (size_t i = 0; i < c.size(); ++i)
    if (best && i != *best && c[i].why.empty())
      c[i].why = "the room lies below it too, but it is smaller than the ceiling";
  return best;
}

Facing measure_facing(const DownsampleOut& down, const Segment& floor,
                      const std::optional<Segment>& ceiling) {
  Facing f;
  f.known = true;
  const PointCloud& pc = down.cloud;
  size_t down_n = 0;
  for (uint32_t i : floor.inliers) down_n += pc.normals[i].y() < 0;
  f.floor_down = double(down_n) / double(std::max<size_t>(1, floor.inliers.size()));
  if (ceiling) {
    size_t up_n = 0;
    for (uint32_t i : ceiling->inliers) up_n += pc.normals[i].y() > 0;
    f.ceiling_up = double(up_n) / double(std::max<size_t>(1, ceiling->inliers.size()));
  }
  const double lo = floor.level() + 0.25, hi = ceiling ? ceiling->level() - 0.25 : 1e9;
  const float cos_h = float(std::cos(20 * kDeg));
  const double mid = ceiling ? 0.5 * (floor.level() + ceiling->level()) : 1e9;
  size_t n = 0, facing_down = 0, low = 0;
  for (size_t i = 0; i < pc.size(); ++i) {
    const float y = pc.positions[i].y();
    if (y <= lo || y >= hi || std::abs(pc.normals[i].y()) < cos_h) continue;
    ++n;
    facing_down += pc.normals[i].y() < 0;
    low += y < mid;
  }
  f.interior_down = double(facing_down) / double(std::max<size_t>(1, n));
  if (ceiling) f.interior_low = double(low) / double(std::max<size_t>(1, n));
  f.interior_area = double(n) * down.voxel_area();
  return f;
}

// How far the file's origin lies outside the scanned space: the convex hull
// of the footprint (the floor under a standing wearer is often never meshed,
// so the footprint itself can be a ring around the start). 0: inside.
double origin_outside(const PipelineData& in) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const Vec3d h = in.get<AlignOut>().scan_origin();
  const auto& fp = in.get<OutlineOut>().footprint;
  if (fp.empty()) return 0;
  std::vector<K::Point_2> pts, hull;
  for (const auto& q : fp[0]) pts.emplace_back(q.x(), q.y());
  CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));
  Ring ring;
  for (const auto& q : hull) ring.emplace_back(q.x(), q.y());
  const V2 o(h.x(), h.z());
  return ring.size() < 3 || point_in_ring(ring, o) ? 0 : distance_to_ring(ring, o);
}

// `outside`: origin_outside, where it was measured.
HeadPrior head_prior(const PipelineData& in, const FloorOptions& o, double& outside) {
  if (o.origin != FloorOptions::Origin::kAuto)
    return o.origin == FloorOptions::Origin::kHead ? HeadPrior::kHead : HeadPrior::kNotAsked;
  const Scan& s = in.get<ImportOut>().scan();
  // A recentred scan's origin is not where the wearer's head was.
  if (!s.offset.isZero()) return HeadPrior::kRecentred;
  // HoloLens exports; PLY and PCD from anywhere.
  if (s.format != "obj" && s.format != "room") return HeadPrior::kNotAsked;
  // A scan moved away from its start: the room comes from the evidence alone.
  outside = origin_outside(in);
  if (outside > o.origin_reach) return HeadPrior::kOutside;
  return HeadPrior::kHead;
}

void run_floor(const PipelineData& in, const FloorOptions& o, FloorOut& out,
               const StageContext& ctx) {
  const DownsampleOut& down = in.get<DownsampleOut>();
  std::vector<Segment> found = horizontal_planes(down, o, ctx);
  if (found.empty()) {
    ctx.warn("no floor found: no horizontal plane of at least " + fmt(o.min_area) +
             " m2 (floor.min_area)");
    return;
  }
  std::sort(found.begin(), found.end(),
            [](const Segment& a, const Segment& b) { return a.level() < b.level(); });
  measure_sides(down.cloud, found, out.candidates);
  out.prior = head_prior(in, o, out.origin_outside);
  out.head = in.get<AlignOut>().scan_origin();
  std::optional<double> head_y;
  if (out.head_at_origin()) head_y = out.head.y();
  if (out.prior == HeadPrior::kOutside)
    ctx.warn("the scan's origin lies " + fmt(out.origin_outside) +
             " m outside what it saw (beyond floor.origin_reach): not taken as where the wearer "
             "stood; the room comes from the scan alone");
  const auto fi = choose_floor(out.candidates, o, head_y, ctx);
  if (!fi) {
    ctx.warn("no floor found: no horizontal plane has the scan above it (floor.max_outside)");
    return;
  }
  out.candidates[*fi].role = "floor";
  out.floor = named(found[*fi], "floor", SegmentKind::kFloor, true);
  const auto ci = choose_ceiling(out.candidates, *fi, o, head_y, ctx);
  if (ci) {
    out.candidates[*ci].role = "ceiling";
    out.ceiling = named(found[*ci], "ceiling", SegmentKind::kCeiling, false);
  } else {
    ctx.warn("no ceiling found at least " + fmt(o.min_height) + " m above the floor (open top?)");
  }
  // Point clouds' normals have no sign; a floor or ceiling the user chose is theirs.
  if (in.get<ImportOut>().scan().is_point_cloud() || o.floor_at || o.ceiling_at) return;
  out.facing = measure_facing(down, *out.floor, out.ceiling);
  if (out.facing.upside_down() && o.orientation == FloorOptions::Orientation::kCheck)
    ctx.fail("the scan looks upside down (Y down): " + fmt(100 * out.facing.floor_down) +
             " % of the floor's surface and " + fmt(100 * out.facing.interior_down) +
             " % of the horizontal surfaces above it face down. Turn it Y up (HoloLens scans "
             "are), or --set floor.orientation=ignore if it is right");
}

void report_floor(const Pipeline& p, const FloorOut& out, nlohmann::json& j) {
  const auto& ex = p.excluded();
  j["floor"] = out.floor ? segment_json(p, *out.floor, ex.count("floor") > 0) : nlohmann::json();
  j["ceiling"] =
      out.ceiling ? segment_json(p, *out.ceiling, ex.count("ceiling") > 0) : nlohmann::json();
  j["horizontal_planes"] = nlohmann::json::array();
  for (const auto& h : out.candidates)
    j["horizontal_planes"].push_back({{"height_m", h.level},
                                      {"area_seen_m2", h.area},
                                      {"below_share", h.below},
                                      {"above_share", h.above},
                                      {"role", h.role},
                                      {"why", h.why}});
  j["floor_prior"] = out.prior == HeadPrior::kHead ? "head at the origin (HoloLens)"
                     : out.prior == HeadPrior::kOutside
                         ? "none: the origin lies outside the scanned space (floor.origin_reach)"
                     : out.prior == HeadPrior::kRecentred ? "none: the scan was recentred"
                                                          : "none";
  if (out.facing.known)
    j["facing"] = {{"floor_down_share", out.facing.floor_down},
                   {"ceiling_up_share", out.facing.ceiling_up},
                   {"interior_down_share", out.facing.interior_down},
                   {"interior_low_share", out.facing.interior_low},
                   {"interior_horizontal_m2", out.facing.interior_area}};
  if (out.floor && out.ceiling) j["ceiling_height_m"] = out.ceiling->level() - out.floor->level();
}

void summarise_floor(const Pipeline&, const FloorOut& out, std::vector<SummaryLine>& lines) {
  lines.push_back(
      {"floor", out.floor ? "found (" + std::to_string(out.floor->inliers.size()) + " inliers)"
                          : "NOT FOUND"});
  char buf[64] = "not found";
  if (out.floor && out.ceiling)
    std::snprintf(buf, sizeof buf, "%.3f m above the floor",
                  out.ceiling->level() - out.floor->level());
  lines.push_back({"ceiling", buf});
}

void write_floor(const Pipeline& p, const FloorOut& out, OutputFiles& files) {
  const PointCloud& down = p.get<DownsampleOut>().cloud;
  files.intermediate("floor.ply", [&] {
    return ply_points(p.get<AlignOut>().cloud_to_scan(down),
                      label_colours(out.labels(down.size())));
  });
}

void show_floor(const Pipeline& p, const FloorOut& out, Display& d) {
  const PointCloud& down = p.get<DownsampleOut>().cloud;
  const SegmentLabels labels = out.labels(down.size());
  d.cloud({.key = "segments", .cloud = &down, .frame = Frame::kAligned, .labels = &labels});
}

const OptionTable<FloorOptions>& floor_options() {
  using O = FloorOptions;
  static const OptionTable<O> t(
      "floor",
      {
          opt::real(&O::normal_angle, "normal_angle", "Normal cone", "deg", 5, 60,
                    "points whose normal is within this of up are candidates"),
          opt::real(&O::inlier_normal_angle, "inlier_normal_angle", "Inlier normal cone", "deg", 5,
                    90, "an inlier's normal must be within this of the plane's"),
          opt::real(&O::distance, "distance", "Inlier distance", "m", 0.005, 0.2,
                    "points within this of a plane are its inliers"),
          opt::real(&O::angle, "angle", "Max plane tilt", "deg", 0.5, 20,
                    "how far from horizontal a floor or ceiling plane may be"),
          opt::integer(&O::iterations, "iterations", "RANSAC iterations", 10, 20000,
                       "iterations per plane"),
          opt::integer(&O::max_planes, "max_planes", "Max planes", 1, 50,
                       "horizontal planes tried before choosing floor and ceiling"),
          opt::real(&O::min_area, "min_area", "Min area", "m2", 0.05, 100,
                    "smaller horizontal planes are not floor or ceiling candidates"),
          opt::real(&O::max_outside, "max_outside", "Max scan outside", "ratio", 0, 0.5,
                    "a floor (ceiling) has at most this share of the scan below (above) it"),
          opt::real(&O::min_height, "min_height", "Min room height", "m", 0.5, 10,
                    "the ceiling must be at least this far above the floor"),
          opt::choice(&O::origin, "origin", "Scan origin", {"auto", "head", "unknown"},
                      "head: the scan starts at the wearer's head (floor below, ceiling above); "
                      "auto: head for .obj and .room (HoloLens), unknown otherwise"),
          opt::real(&O::origin_reach, "origin_reach", "Origin reach", "m", 0, 100,
                    "auto: the origin is the wearer's head only within this of the scan's "
                    "footprint; farther, the scan was moved and the room comes from it alone"),
          opt::choice(&O::orientation, "orientation", "Orientation check", {"check", "ignore"},
                      "check: stop when the floor and furniture tops face down (a scan with Y "
                      "down); ignore: go on"),
          opt::real_or_auto(&O::floor_at, "floor_at", "Floor at", "m", -10, 10,
                            "make the horizontal candidate at this height the floor (auto: "
                            "chosen by area and position)"),
          opt::real_or_auto(&O::ceiling_at, "ceiling_at", "Ceiling at", "m", -10, 10,
                            "make the horizontal candidate at this height the ceiling"),
      });
  return t;
}

}  // namespace

StageDef floor_stage() {
  return Stage<FloorOptions, FloorOut>("floor", "Floor and ceiling", floor_options(), run_floor)
      .about(
          "Finds the horizontal planes and chooses the floor and the ceiling by seen area and by "
          "where the rest of the scan lies.")
      .shows_inside()
      .report(report_floor)
      .summary(summarise_floor)
      .files(write_floor)
      .display(show_floor);
}

}  // namespace holo
