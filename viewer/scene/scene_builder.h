// Builds the scene a stage shows from the pipeline's kept outputs.
#pragma once

#include <set>
#include <string>

#include "display.h"
#include "pipeline.h"
#include "scene.h"

namespace holo::view {

struct SceneOptions {
  std::string stage;             // a stage id; "" = the last finished stage
  std::set<std::string> hidden;  // segment and object ids not drawn
  ColourMode colour = ColourMode::kSegment;
  bool flat = true;        // flat or smooth shading of meshes
  bool wireframe = false;  // edges over the scan mesh
  bool grid = true, axes = true;
  float point_size = 2;
};

// Throws holo::Error when the stage has not run.
Scene build_scene(const Pipeline& p, const SceneOptions& o);

}  // namespace holo::view
