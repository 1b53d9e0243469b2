// The edits a technician makes, one small struct each: what the panels, the
// mouse, the keyboard and scripts hand to Editor::apply.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "camera_pose.h"
#include "display.h"
#include "pipeline_inputs.h"
#include "stages/objects_stage.h"

namespace holo::panels::action {

struct SetParam {
  std::string id;
  double value = 0;
  bool dragging = false;  // a slider still held: the whole drag is one undo step
};
struct ResetParam {
  std::string id;
};
struct SelectStage {
  std::string id;
};
struct SetHidden {
  std::string id;
  bool hidden = true;
};
struct Solo {
  std::string id;  // "" ends solo
};
struct SetExcluded {
  std::string id;
  bool excluded = true;
};
struct SetDecision {
  std::string object;
  Decision decision = Decision::kKeep;
};
// Every object of a kind (the ids the panel saw, or else the pipeline's).
struct DecideKind {
  ObjectKind kind = ObjectKind::kFurniture;
  Decision decision = Decision::kDiscard;
  std::vector<std::string> ids;
};
struct SetView {
  ViewPreset view = ViewPreset::kIso;
};
struct SetCutaway {
  bool on = true;
  float height = 0;  // m above the floor; 0 keeps the current height
};
struct SetShading {
  bool flat = true;
};
struct SetWireframe {
  bool on = true;
};
struct SetColour {
  ColourMode mode = ColourMode::kSegment;
};
struct SetPointSize {
  float pixels = 2;  // 1 .. 20
};
struct SetDimensions {
  bool on = true;
};
// An outline correction over the automatic layout (layout/layout_edits.h).
struct AddLayoutEdit {
  LayoutEdit edit;
};
struct ClearLayoutEdits {};
// The camera and the plan view as they are, kept with the session when it is
// saved (how it is looked at: no undo step, no unsaved edit).
struct SetCameraPose {
  CameraPose pose;
  bool plan = false;
};

}  // namespace holo::panels::action

namespace holo::panels {

using Action =
    std::variant<action::SetParam, action::ResetParam, action::SelectStage, action::SetHidden,
                 action::Solo, action::SetExcluded, action::SetDecision, action::DecideKind,
                 action::SetView, action::SetCutaway, action::SetShading, action::SetWireframe,
                 action::SetColour, action::SetPointSize, action::AddLayoutEdit,
                 action::ClearLayoutEdits, action::SetDimensions, action::SetCameraPose>;

}  // namespace holo::panels
