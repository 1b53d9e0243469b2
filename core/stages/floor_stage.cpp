// PCL's SACSegmentation with an axis and an angle tolerance finds the planes.
#include "floor_stage.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include "align_stage.h"
#include "colours.h"
#include "display.h"
#include "downsample_stage.h"
#include "io/output_files.h"
#include "io/ply_writer.h"
#include "plane_fit.h"
#include "plane_ransac.h"
#include "report_helpers.h"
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
    // RANSAC returns the largest plane first: once one is too small, the rest are too.
    if (c.area < o.min_area) break;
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

// The floor is the lowest plane that is large next to the largest one:
// HoloLens scans often hold smaller false levels below the floor. `found` is
// sorted by height.
size_t choose_floor(const std::vector<Segment>& found, const FloorOptions& o) {
  double largest = 0;
  for (const Segment& c : found) largest = std::max(largest, c.area);
  size_t fi = 0;
  while (found[fi].area < o.min_share * largest) ++fi;
  return fi;
}

// The ceiling: the highest plane far enough above the floor that is large
// next to the largest such plane (a warped ceiling also yields small parallel
// slivers a few cm off). found.size() when there is none.
size_t choose_ceiling(const std::vector<Segment>& found, size_t fi, const FloorOptions& o) {
  auto high_enough = [&](size_t i) { return found[i].level() - found[fi].level() >= o.min_height; };
  double largest_top = 0;
  for (size_t i = fi + 1; i < found.size(); ++i)
    if (high_enough(i)) largest_top = std::max(largest_top, found[i].area);
  for (size_t i = found.size(); i-- > fi + 1;)
    if (high_enough(i) && found[i].area >= o.min_share * largest_top) return i;
  return found.size();
}

void run_floor(const PipelineData& in, const FloorOptions& o, FloorOut& out,
               const StageContext& ctx) {
  std::vector<Segment> found = horizontal_planes(in.get<DownsampleOut>(), o, ctx);
  if (found.empty()) {
    ctx.warn("no floor found: no horizontal plane of at least " + std::to_string(o.min_area) +
             " m2 (floor.min_area)");
    return;
  }
  std::sort(found.begin(), found.end(),
            [](const Segment& a, const Segment& b) { return a.level() < b.level(); });
  for (const Segment& c : found) {
    Segment h;
    h.id = "horizontal";
    h.kind = SegmentKind::kFloor;
    h.plane = c.plane;
    h.area = c.area;
    out.horizontal.push_back(h);
  }
  const size_t fi = choose_floor(found, o), ci = choose_ceiling(found, fi, o);
  out.floor = named(found[fi], "floor", SegmentKind::kFloor, true);
  if (ci < found.size())
    out.ceiling = named(found[ci], "ceiling", SegmentKind::kCeiling, false);
  else
    ctx.warn("no ceiling found at least " + std::to_string(o.min_height) +
             " m above the floor (open top?)");
}

void report_floor(const Pipeline& p, const FloorOut& out, nlohmann::json& j) {
  const auto& ex = p.excluded();
  j["floor"] = out.floor ? segment_json(p, *out.floor, ex.count("floor") > 0) : nlohmann::json();
  j["ceiling"] =
      out.ceiling ? segment_json(p, *out.ceiling, ex.count("ceiling") > 0) : nlohmann::json();
  j["horizontal_planes"] = nlohmann::json::array();
  for (const auto& h : out.horizontal)
    j["horizontal_planes"].push_back({{"height_m", h.level()}, {"area_seen_m2", h.area}});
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
  files.write("floor.ply", ply_points(p.get<AlignOut>().cloud_to_scan(down),
                                      label_colours(out.labels(down.size()))));
}

void show_floor(const Pipeline& p, const FloorOut& out, Display& d) {
  const PointCloud& down = p.get<DownsampleOut>().cloud;
  const SegmentLabels labels = out.labels(down.size());
  d.cloud({.key = "segments", .cloud = &down, .frame = Frame::kAligned, .labels = &labels});
}

const OptionTable<FloorOptions>& floor_options() {
  using O = FloorOptions;
  static const OptionTable<O> t(
      "floor", {
                   opt::real(&O::normal_angle, "normal_angle", "Normal cone", "deg", 5, 60,
                             "points whose normal is within this of up are candidates"),
                   opt::real(&O::inlier_normal_angle, "inlier_normal_angle", "Inlier normal cone",
                             "deg", 5, 90, "an inlier's normal must be within this of the plane's"),
                   opt::real(&O::distance, "distance", "Inlier distance", "m", 0.005, 0.2,
                             "points within this of a plane are its inliers"),
                   opt::real(&O::angle, "angle", "Max plane tilt", "deg", 0.5, 20,
                             "how far from horizontal a floor or ceiling plane may be"),
                   opt::integer(&O::iterations, "iterations", "RANSAC iterations", 10, 20000,
                                "iterations per plane"),
                   opt::integer(&O::max_planes, "max_planes", "Max planes", 1, 50,
                                "horizontal planes tried before choosing floor and ceiling"),
                   opt::real(&O::min_area, "min_area", "Min area", "m2", 0.05, 100,
                             "smaller horizontal planes are furniture tops, not floor or ceiling"),
                   opt::real(&O::min_share, "min_share", "Min floor share", "ratio", 0, 1,
                             "floor (ceiling): the lowest (highest) plane with this share of the "
                             "largest one's area"),
                   opt::real(&O::min_height, "min_height", "Min room height", "m", 0.5, 10,
                             "the ceiling must be at least this far above the floor"),
               });
  return t;
}

}  // namespace

StageDef floor_stage() {
  return Stage<FloorOptions, FloorOut>("floor", "Floor and ceiling", floor_options(), run_floor)
      .shows_inside()
      .report(report_floor)
      .summary(summarise_floor)
      .files(write_floor)
      .display(show_floor);
}

}  // namespace holo
