// align: "up" found from the dominant horizontal surfaces, and the samples
// rotated so that up is +Y (the gravity-tilt "bias"); in the room frame
// (align.frame=room) also turned so the walls run along the axes and moved
// so the samples' mean is the origin (mesh/room_frame.h): a scan moved
// sideways gives the same room. Every later stage works in this aligned
// frame; everything reported or exported goes back to the scan's frame
// through AlignOut.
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
  // room: walls along the axes, the samples' mean at the origin; scan: only
  // the tilt rotated out (the file's own zero and heading).
  enum class FrameChoice { kScan, kRoom } frame = FrameChoice::kRoom;
};

struct AlignOut {
  static constexpr const char* kStage = "align";
  // aligned = to_aligned * (scan - anchor): a rotation, then the anchor (a
  // scan-frame point) at the aligned origin.
  Eigen::Matrix3d to_aligned = Eigen::Matrix3d::Identity();
  Vec3d anchor = Vec3d::Zero();
  Vec3d up{0, 1, 0};  // up in the scan frame
  double tilt_deg = 0;
  double yaw_deg = 0;  // the turn about up that laid the walls along the axes
  PointCloud cloud;    // the samples in the aligned frame

  Plane to_scan(const Plane& aligned) const;
  Vec3d to_scan(const Vec3d& aligned) const { return to_aligned.transpose() * aligned + anchor; }
  Vec3 to_scan(const Vec3& aligned) const;
  Vec3d to_aligned_frame(const Vec3d& scan) const { return to_aligned * (scan - anchor); }
  Vec3 to_aligned_frame(const Vec3& scan) const;
  // The scan file's origin (a HoloLens scan's start: the wearer's head).
  Vec3d scan_origin() const { return to_aligned_frame(Vec3d(Vec3d::Zero())); }
  Mesh mesh_to_scan(const Mesh& aligned) const;
  PointCloud cloud_to_scan(const PointCloud& aligned) const;  // positions and normals
};

StageDef align_stage();

}  // namespace holo
