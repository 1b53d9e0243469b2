// Plane RANSAC with an axis constraint through PCL's SACSegmentation. The PCL
// types stay in plane_ransac.cpp; this header only shows plain data.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "geometry.h"

namespace holo {

class PlaneRansac {
 public:
  explicit PlaneRansac(const std::vector<Vec3>& points);  // copied once into PCL's cloud
  ~PlaneRansac();

  enum class Axis { kNormalAlong, kNormalAcross };  // horizontal planes / vertical planes

  // The plane with most inliers among `candidates` whose normal is along
  // (or across) `axis` within `max_angle_rad`. False when none is found.
  // With `tick`, more than kChunk iterations run in chunks of kChunk with
  // tick(share of the iterations done) between them (a stage's progress and
  // cancel check, which may throw), so a long search stops within a chunk.
  static constexpr int kChunk = 1000;
  bool find(const std::vector<uint32_t>& candidates, const Vec3& axis, Axis kind, double distance,
            double max_angle_rad, int iterations, Plane& plane, std::vector<uint32_t>& inliers,
            const std::function<void(double)>& tick = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace holo
