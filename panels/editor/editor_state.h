// Everything a technician edits in a session: the scan, parameter values,
// hidden / solo / excluded segments, per-object decisions, the selected stage
// and the view. Plain data: undo keeps copies of it, sessions save it.
#pragma once

#include <map>
#include <set>
#include <string>

#include "params.h"
#include "pipeline.h"

namespace holo::panels {

struct EditorState {
  std::string scan_path;
  ParamSet params{Pipeline::all_params()};
  std::set<std::string> excluded;  // left out of the shell (re-runs from the shell stage)
  std::set<std::string> hidden;    // not drawn
  std::string solo;                // when set, only this segment or object is drawn
  std::map<std::string, std::string> decisions;  // object id -> keep | discard
  int stage = Pipeline::stage_count() - 1;       // shown in the viewport; runs up to here
  std::string view = "iso";                      // iso | top | front | side
  bool cutaway = true;
  float cutaway_height = 2.0f;  // m above the floor
  // Display: mesh shading, edges over the scan, point colouring and size.
  bool flat = true, wireframe = false;
  std::string colour = "segment";  // segment | normal | height
  float point_size = 2;

  bool operator==(const EditorState& o) const;
};

}  // namespace holo::panels
