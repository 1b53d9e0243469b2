// patches: what the scan saw of each floor, ceiling and wall segment, as a
// flat triangulated patch on its plane.
#pragma once

#include <string>
#include <vector>

#include "geometry.h"

namespace holo {

struct StageDef;

struct PatchesOptions {
  double cell = 0.1;   // m: inliers snapped to cells of this size on their plane
  double alpha = 0.2;  // m: alpha-shape radius; holes wider than this show
};

struct Patch {
  std::string id;   // the segment's id
  Mesh mesh;        // aligned frame, one group named by the segment
  double area = 0;  // m2
};

struct PatchesOut {
  static constexpr const char* kStage = "patches";
  std::vector<Patch> patches;  // floor, ceiling, then the walls
};

StageDef patches_stage();

}  // namespace holo
