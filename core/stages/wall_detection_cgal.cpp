// CGAL's Efficient RANSAC (Schnabel et al. 2007): all planes at once from
// points with normals. Kept in its own translation unit: its headers are heavy.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Shape_detection/Efficient_RANSAC.h>
#include <CGAL/property_map.h>

#include <cmath>

#include "error.h"
#include "wall_detection.h"

namespace holo {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
// Efficient RANSAC reorders its input range while it builds its octree, so
// every point carries its index into our cloud.
using Pwn = std::tuple<Kernel::Point_3, Kernel::Vector_3, uint32_t>;
using PwnVector = std::vector<Pwn>;
using Traits =
    CGAL::Shape_detection::Efficient_RANSAC_traits<Kernel, PwnVector,
                                                   CGAL::Nth_of_tuple_property_map<0, Pwn>,
                                                   CGAL::Nth_of_tuple_property_map<1, Pwn>>;
using EfficientRansac = CGAL::Shape_detection::Efficient_RANSAC<Traits>;
using CgalPlane = CGAL::Shape_detection::Plane<Traits>;

}  // namespace

InlierSets detect_walls_cgal(const PointCloud& cloud, const std::vector<uint32_t>& candidates,
                             const WallDetectionParams& p, const DetectionStep& step) {
  InlierSets out;
  if (candidates.size() < p.min_points) return out;
  PwnVector pts;
  pts.reserve(candidates.size());
  for (uint32_t i : candidates) {
    const Vec3& q = cloud.positions[i];
    const Vec3& n = cloud.normals[i];
    pts.emplace_back(Kernel::Point_3(q.x(), q.y(), q.z()), Kernel::Vector_3(n.x(), n.y(), n.z()),
                     i);
  }
  // Efficient RANSAC draws from CGAL's default generator (per thread, seeded
  // from the clock): seeded here, the same scan gives the same walls.
  CGAL::get_default_random() = CGAL::Random(p.seed);
  EfficientRansac ransac;
  ransac.set_input(pts);
  ransac.add_shape_factory<CgalPlane>();
  EfficientRansac::Parameters params;
  params.probability = p.probability;
  params.min_points = p.min_points;
  params.epsilon = p.distance;
  params.cluster_epsilon = p.cluster_epsilon;
  params.normal_threshold = p.cos_normal;
  // CGAL reports its progress and stops when told to: a cancel is rethrown after.
  bool cancelled = false;
  ransac.detect(params, [&](double f) {
    try {
      step(f);
      return true;
    } catch (const Cancelled&) {
      cancelled = true;
      return false;
    }
  });
  if (cancelled) throw Cancelled();
  const double max_vertical = std::sin(p.max_tilt_rad);
  for (const auto& shape : ransac.shapes()) {
    const auto* plane = dynamic_cast<const CgalPlane*>(shape.get());
    if (!plane) continue;
    const Kernel::Vector_3 n = plane->plane_normal();
    const double len = std::sqrt(n.squared_length());
    if (len == 0 || std::abs(n.y()) / len > max_vertical) continue;  // not a wall
    std::vector<uint32_t> set;
    for (std::size_t k : shape->indices_of_assigned_points()) set.push_back(std::get<2>(pts[k]));
    if (set.size() >= p.min_points) out.push_back(std::move(set));
    if (int(out.size()) >= p.max_planes) break;
  }
  return out;
}

}  // namespace holo
