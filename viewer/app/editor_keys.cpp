// The editor's keys: each through the one table (panels/shortcuts.h) to
// its command.
#include "editor_app.h"

namespace holo::view {

// A key through the one table (shortcuts.h): the plan view's commands first
// while it is on.
void EditorApp::key(const KeyPress& k) {
  try {
    for (const panels::KeyCommand& c : panels::commands_for(k, plan_)) {
      bool used = true;
      if (c.plan) {
        const auto e = plan_view_.command(c.command, used);
        if (!used) continue;
        apply_plan_edit(e);
        if (!e) flags_.message = plan_view_.message();
      } else {
        run_command(c);
      }
      return;
    }
  } catch (const std::exception& e) {
    flags_.message = e.what();
  }
}

void EditorApp::run_command(const panels::KeyCommand& c) {
  namespace a = panels::action;
  using C = panels::Command;
  const auto& s = editor_.state();
  switch (c.command) {
    case C::kUndo:
      editor_.undo();
      return;
    case C::kRedo:
      editor_.redo();
      return;
    case C::kSave:
      return files_.request_save();
    case C::kOpen:
      flags_.show_open = true;
      flags_.message = "open: type or paste the path of a scan or a session, then Enter";
      return;
    case C::kView:
      return editor_.apply(a::SetView{ViewPreset(c.index)});
    case C::kFit:
      camera_fitted_ = false;
      return sync_.invalidate();
    case C::kCutaway:
      return editor_.apply(a::SetCutaway{!s.cutaway, s.cutaway_height});
    case C::kDimensions:
      return editor_.apply(a::SetDimensions{!s.dimensions});
    case C::kPlan:
      return toggle_plan();
    case C::kClearMeasurements:
      tools_.clear();
      flags_.message = "measurements cleared";
      return sync_.invalidate();
    case C::kPreviousStage:
      if (s.stage > 0) editor_.apply(a::SelectStage{Pipeline::stage_id(s.stage - 1)});
      return;
    case C::kNextStage:
      if (s.stage + 1 < Pipeline::stage_count())
        editor_.apply(a::SelectStage{Pipeline::stage_id(s.stage + 1)});
      return;
    case C::kHelp:
      flags_.show_help = !flags_.show_help;
      return;
    case C::kQuit:
      return request_quit();
    default:
      return;
  }
}

}  // namespace holo::view
