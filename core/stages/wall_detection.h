// Candidate wall planes from the two detection algorithms. Each returns sets
// of point indices (into the cloud), one per detected plane; the walls stage
// validates them the same way whichever found them.
#pragma once

#include <vector>

#include "geometry.h"

namespace holo {

struct WallDetectionParams {
  double distance = 0.03;      // inlier distance, m
  double max_tilt_rad = 0.05;  // how far from vertical a wall plane may be
  double cos_normal = 0.9;     // inlier normals must agree with the plane's this much
  int iterations = 300;        // PCL: RANSAC iterations per plane
  int max_planes = 30;
  size_t min_points = 40;
  double cluster_epsilon = 0.3;  // CGAL: connectivity of a shape's points
  double probability = 0.05;     // CGAL: chance of missing the largest shape
};

using InlierSets = std::vector<std::vector<uint32_t>>;

// Repeated PCL SACSegmentation (SACMODEL_PARALLEL_PLANE to up = vertical planes).
InlierSets detect_walls_pcl(const PointCloud& cloud, std::vector<uint32_t> candidates,
                            const WallDetectionParams& p);

// CGAL's Efficient RANSAC (Shape_detection), planes only, kept when vertical.
InlierSets detect_walls_cgal(const PointCloud& cloud, const std::vector<uint32_t>& candidates,
                             const WallDetectionParams& p);

}  // namespace holo
