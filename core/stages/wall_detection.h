// Candidate wall planes from the two detection algorithms. Each returns sets
// of point indices (into the cloud), one per detected plane; the walls stage
// validates them the same way whichever found them.
#pragma once

#include <functional>
#include <vector>

#include "geometry.h"

namespace holo {

// Built from WallsOptions by the walls stage only: no defaults of its own, so
// it cannot disagree with the parameter declarations.
struct WallDetectionParams {
  double distance;      // inlier distance, m
  double max_tilt_rad;  // how far from vertical a wall plane may be
  double cos_normal;    // inlier normals must agree with the plane's this much
  int iterations;       // PCL: RANSAC iterations per plane
  int max_planes;
  size_t min_points;
  double cluster_epsilon;  // CGAL: connectivity of a shape's points
  double probability;      // CGAL: chance of missing the largest shape
  uint32_t seed;           // CGAL: where its random draws start
};

using InlierSets = std::vector<std::vector<uint32_t>>;

// How far a detection has got (0..1); may throw Cancelled (StageContext::step).
using DetectionStep = std::function<void(double)>;

// Repeated PCL SACSegmentation (SACMODEL_PARALLEL_PLANE to up = vertical planes).
InlierSets detect_walls_pcl(const PointCloud& cloud, std::vector<uint32_t> candidates,
                            const WallDetectionParams& p, const DetectionStep& step);

// Deterministic: peaks of the normals' angle histogram, then of the offsets
// along each direction (wall_detection_histogram.cpp).
InlierSets detect_walls_histogram(const PointCloud& cloud, const std::vector<uint32_t>& candidates,
                                  const WallDetectionParams& p, const DetectionStep& step);

// CGAL's Efficient RANSAC (Shape_detection), planes only, kept when vertical.
InlierSets detect_walls_cgal(const PointCloud& cloud, const std::vector<uint32_t>& candidates,
                             const WallDetectionParams& p, const DetectionStep& step);

}  // namespace holo
