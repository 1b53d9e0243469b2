// sample: a point cloud with normals from the cleaned mesh (or the scan's own
// points for point-cloud inputs).
#pragma once

#include <cstdint>

#include "geometry.h"

namespace holo {

struct StageDef;

struct SampleOptions {
  enum class Mode { kArea, kVertices } mode = Mode::kArea;
  // pts/m2 (area mode). Enough that a seen surface fills every 4 cm voxel
  // of the downsample (6.4 samples a voxel leave 0.2 % of them empty; 1000
  // left 20 %, and which ones hung on the random draw: a seed, a turn of the
  // scan changed the walls and the windows found).
  double density = 4000;
  uint32_t seed = 1;
  int normal_k = 16;  // neighbours for normals of point-cloud inputs
  // The work budget: a scan whose surface would give more samples is sampled
  // more sparsely (with a warning), so a huge or mis-scaled scan cannot
  // exhaust memory. 4 M samples is 1000 m2 of surface at the default density.
  int max_points = 4000000;
};

struct SampleOut {
  static constexpr const char* kStage = "sample";
  PointCloud cloud;  // scan frame, with normals
};

StageDef sample_stage();

}  // namespace holo
