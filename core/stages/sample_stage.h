// sample: a point cloud with normals from the cleaned mesh (or the scan's own
// points for point-cloud inputs).
#pragma once

#include <cstdint>

#include "geometry.h"

namespace holo {

struct StageDef;

struct SampleOptions {
  enum class Mode { kArea, kVertices } mode = Mode::kArea;
  double density = 1000;  // pts/m2 (area mode)
  uint32_t seed = 1;
  int normal_k = 16;  // neighbours for normals of point-cloud inputs
  // The work budget: a scan whose surface would give more samples is sampled
  // more sparsely (with a warning), so a huge or mis-scaled scan cannot
  // exhaust memory. 4 M samples is a whole flat at the default density.
  int max_points = 4000000;
};

struct SampleOut {
  static constexpr const char* kStage = "sample";
  PointCloud cloud;  // scan frame, with normals
};

StageDef sample_stage();

}  // namespace holo
