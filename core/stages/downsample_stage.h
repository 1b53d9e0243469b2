// downsample: one point per voxel of the aligned samples: the resolution every
// later stage works at.
#pragma once

#include "geometry.h"

namespace holo {

struct StageDef;

struct DownsampleOptions {
  double voxel = 0.04;  // m
  // The work budget of every later stage: more points than this and the voxel
  // grows (with a warning). A room gives 50-150 thousand.
  int max_points = 600000;
};

struct DownsampleOut {
  static constexpr const char* kStage = "downsample";
  PointCloud cloud;  // aligned frame
  double voxel = 0;
  // voxel / downsample.voxel: above 1 when the work budget grew the voxel;
  // stages whose sizes are tied to the point spacing scale them by it.
  double coarsening = 1;
  double voxel_area() const { return voxel * voxel; }  // m2 one point stands for
};

StageDef downsample_stage();

}  // namespace holo
