// floor: RANSAC for planes perpendicular to up (PCL's SACSegmentation with an
// axis and an angle tolerance). The lowest large plane is the floor, the
// highest one far enough above it is the ceiling.
#include <algorithm>
#include <cmath>

#include "plane_fit.h"
#include "plane_ransac.h"
#include "stage.h"

namespace holo {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct Candidate {
  Plane plane;  // normal +Y
  std::vector<uint32_t> inliers;
  double height = 0, area = 0;
};

void run_floor(PipelineData& d, const StageContext& ctx) {
  d.floor.reset();
  d.ceiling.reset();
  d.horizontal.clear();
  std::fill(d.down.labels.begin(), d.down.labels.end(), PointCloud::kUnlabelled);
  const double cos_n = std::cos(ctx.p("normal_angle") * kDeg);
  const double cos_in = std::cos(ctx.p("inlier_normal_angle") * kDeg);
  const double voxel_area = d.voxel * d.voxel;
  const double min_area = ctx.p("min_area");

  std::vector<uint32_t> rest;
  for (uint32_t i = 0; i < d.down.size(); ++i)
    if (std::abs(d.down.normals[i].y()) >= cos_n) rest.push_back(i);

  PlaneRansac ransac(d.down.positions);
  std::vector<Candidate> found;
  const int max_planes = ctx.params.get_int("floor.max_planes");
  std::vector<uint32_t> inl;
  for (int k = 0; k < max_planes && rest.size() >= 3; ++k) {
    ctx.step(0.9 * k / max_planes);
    Plane pl;
    if (!ransac.find(rest, Vec3(0, 1, 0), PlaneRansac::Axis::kNormalAlong, ctx.p("distance"),
                     ctx.p("angle") * kDeg, ctx.params.get_int("floor.iterations"), pl, inl))
      break;
    // Inliers must also face along the plane's normal (not a wall's foot).
    Candidate c;
    for (uint32_t i : inl)
      if (std::abs(d.down.normals[i].cast<double>().dot(pl.normal)) >= cos_in)
        c.inliers.push_back(i);
    // Remove what RANSAC took, whether or not it qualifies, so the loop moves on.
    std::vector<char> used(d.down.size(), 0);
    for (uint32_t i : inl) used[i] = 1;
    std::erase_if(rest, [&](uint32_t i) { return used[i] != 0; });
    if (c.inliers.size() < 3) continue;
    c.plane = oriented(fit_plane(d.down.positions, c.inliers), Vec3d::UnitY());
    c.area = double(c.inliers.size()) * voxel_area;
    c.height = -c.plane.d / c.plane.normal.y();
    if (c.area < min_area) {
      // RANSAC returns the largest plane first: once one is too small, the rest are too.
      break;
    }
    found.push_back(std::move(c));
  }

  std::sort(found.begin(), found.end(),
            [](const Candidate& a, const Candidate& b) { return a.height < b.height; });
  auto make = [&](Candidate& c, const std::string& id, bool up) {
    Segment s;
    s.id = id;
    s.kind = id;
    s.plane = up ? c.plane : oriented(c.plane, -Vec3d::UnitY());
    s.inliers = std::move(c.inliers);
    s.area = c.area;
    return s;
  };
  if (found.empty()) {
    d.warnings["floor"].push_back("no floor found: no horizontal plane of at least " +
                                  std::to_string(min_area) + " m2 (floor.min_area)");
    return;
  }
  for (const Candidate& c : found) {
    Segment s;
    s.id = "horizontal";
    s.kind = "horizontal";
    s.plane = c.plane;
    s.area = c.area;
    d.horizontal.push_back(s);
  }
  // The floor is the lowest plane that is large next to the largest one:
  // HoloLens scans often hold smaller false levels below the floor.
  double largest = 0;
  for (const Candidate& c : found) largest = std::max(largest, c.area);
  size_t fi = 0;
  while (found[fi].area < ctx.p("min_share") * largest) ++fi;
  d.floor = make(found[fi], "floor", true);
  // The ceiling: the highest plane far enough above the floor that is large
  // next to the largest such plane (a warped ceiling also yields small
  // parallel slivers a few cm off).
  double largest_top = 0;
  for (size_t i = fi + 1; i < found.size(); ++i)
    if (found[i].height - found[fi].height >= ctx.p("min_height"))
      largest_top = std::max(largest_top, found[i].area);
  for (size_t i = found.size(); i-- > fi + 1;)
    if (found[i].height - found[fi].height >= ctx.p("min_height") &&
        found[i].area >= ctx.p("min_share") * largest_top) {
      d.ceiling = make(found[i], "ceiling", false);
      break;
    }
  if (!d.ceiling)
    d.warnings["floor"].push_back("no ceiling found at least " +
                                  std::to_string(ctx.p("min_height")) +
                                  " m above the floor (open top?)");
  for (uint32_t i : d.floor->inliers) d.down.labels[i] = 0;
  if (d.ceiling)
    for (uint32_t i : d.ceiling->inliers) d.down.labels[i] = 1;
}

}  // namespace

StageDef floor_stage() {
  return {"floor",
          "Floor and ceiling",
          {
              real_param("floor.normal_angle", "Normal cone", "deg", 5, 60, 25,
                         "points whose normal is within this of up are candidates"),
              real_param("floor.inlier_normal_angle", "Inlier normal cone", "deg", 5, 90, 35,
                         "an inlier's normal must be within this of the plane's"),
              real_param("floor.distance", "Inlier distance", "m", 0.005, 0.2, 0.03,
                         "points within this of a plane are its inliers"),
              real_param("floor.angle", "Max plane tilt", "deg", 0.5, 20, 3,
                         "how far from horizontal a floor or ceiling plane may be"),
              int_param("floor.iterations", "RANSAC iterations", 10, 20000, 500,
                        "iterations per plane"),
              int_param("floor.max_planes", "Max planes", 1, 50, 8,
                        "horizontal planes tried before choosing floor and ceiling"),
              real_param("floor.min_area", "Min area", "m2", 0.05, 100, 1.0,
                         "smaller horizontal planes are furniture tops, not floor or ceiling"),
              real_param("floor.min_share", "Min floor share", "ratio", 0, 1, 0.3,
                         "floor (ceiling): the lowest (highest) plane with this share of the "
                         "largest one's area"),
              real_param("floor.min_height", "Min room height", "m", 0.5, 10, 1.8,
                         "the ceiling must be at least this far above the floor"),
          },
          run_floor};
}

}  // namespace holo
