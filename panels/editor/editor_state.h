// Everything a technician edits in a session: the scan, parameter values,
// hidden / solo / excluded segments, per-object decisions, the selected stage
// and the view. Plain data: undo keeps copies of it (the parameter
// declarations are shared, only values are copied), sessions save it.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "camera_pose.h"
#include "display.h"
#include "edit_list.h"
#include "params.h"
#include "pipeline.h"

namespace holo::panels {

// What the last run found, scan frame: each object's centre and box and
// every wall id given so far, saved so that a reopened session gives the same
// objects and walls the same ids (the pipeline worker keeps it).
struct FoundIds {
  std::string scan;  // the scan they are of
  std::vector<ObjectHint> objects;
  std::vector<WallHint> walls;
};

struct EditorState {
  std::string scan_path;
  ParamSet params = Pipeline::default_params();
  std::set<std::string> excluded;  // left out of the shell (re-runs from the shell stage)
  std::set<std::string> hidden;    // not drawn
  std::string solo;                // when set, only this segment or object is drawn
  std::map<std::string, Decision> decisions;  // object id -> the user's decision
  // Where the decided objects were when the session was saved (scan frame):
  // the objects stage gives those ids to the objects it finds there now.
  std::vector<ObjectHint> objects;
  // Where the walls were (scan frame): the walls stage gives those ids to the
  // walls it finds there now (wall_ids.h), so exclusions keep their walls.
  std::vector<WallHint> walls;
  // The technician's outline corrections, applied by the layout stage.
  EditList layout_edits;
  int stage = Pipeline::stage_count() - 1;  // shown in the viewport; runs up to here
  ViewPreset view = ViewPreset::kIso;
  bool cutaway = true;
  float cutaway_height = 2.0f;  // m above the floor
  // Display: mesh shading, edges over the scan, point colouring and size.
  bool flat = true, wireframe = false;
  ColourMode colour = ColourMode::kSegment;
  float point_size = 2;
  // The dimensions overlay: each wall's length over the view, the room's figures.
  bool dimensions = false;
  bool plan = false;  // the plan view was on (restored with the pose)
  CameraPose pose;

  bool operator==(const EditorState& o) const = default;
};

// How the model is looked at, not what it is: the stage shown, the camera
// preset and cutaway, the display. Saved with a session, but no undo step and
// no unsaved edit (choosing a stage marked a session unsaved); undo and redo
// leave them as they are.
struct ViewFields {
  int stage;
  ViewPreset view;
  bool cutaway;
  float cutaway_height;
  bool flat, wireframe;
  ColourMode colour;
  float point_size;
  bool dimensions;
  bool plan;
  CameraPose pose;
  bool operator==(const ViewFields&) const = default;
};
inline ViewFields view_fields(const EditorState& s) {
  return {s.stage,  s.view,       s.cutaway,    s.cutaway_height, s.flat, s.wireframe,
          s.colour, s.point_size, s.dimensions, s.plan,           s.pose};
}
inline void set_view_fields(EditorState& s, const ViewFields& v) {
  s.stage = v.stage;
  s.view = v.view;
  s.cutaway = v.cutaway;
  s.cutaway_height = v.cutaway_height;
  s.flat = v.flat;
  s.wireframe = v.wireframe;
  s.colour = v.colour;
  s.point_size = v.point_size;
  s.dimensions = v.dimensions;
  s.plan = v.plan;
  s.pose = v.pose;
}
// The two states are the same model, however they look.
inline bool same_model(EditorState a, const EditorState& b) {
  set_view_fields(a, view_fields(b));
  return a == b;
}

}  // namespace holo::panels
