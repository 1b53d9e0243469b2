// align: "up" found from the dominant horizontal surfaces, and the samples
// rotated so that up is +Y (the gravity-tilt "bias"). Every later stage works
// in this aligned frame; everything reported or exported goes back to the
// scan's frame through AlignOut.
#pragma once

#include <Eigen/Core>

#include "geometry.h"

namespace holo {

struct StageDef;

struct AlignOptions {
  enum class Correct { kOff, kOn } enabled = Correct::kOn;
  double search_angle = 15;  // deg: normals within this of +Y start the estimate
  int iterations = 4;        // each halves the cone
  double max_tilt = 10;      // deg: a larger estimate is distrusted
};

struct AlignOut {
  static constexpr const char* kStage = "align";
  Eigen::Matrix3d to_aligned = Eigen::Matrix3d::Identity();  // scan frame -> aligned frame
  Vec3d up{0, 1, 0};                                         // up in the scan frame
  double tilt_deg = 0;
  PointCloud cloud;  // the samples in the aligned frame

  Plane to_scan(const Plane& aligned) const;
  Vec3d to_scan(const Vec3d& aligned) const { return to_aligned.transpose() * aligned; }
  Vec3 to_scan(const Vec3& aligned) const;
  Vec3d to_aligned_frame(const Vec3d& scan) const { return to_aligned * scan; }
  Mesh mesh_to_scan(const Mesh& aligned) const;
  PointCloud cloud_to_scan(const PointCloud& aligned) const;  // positions and normals
};

StageDef align_stage();

}  // namespace holo
