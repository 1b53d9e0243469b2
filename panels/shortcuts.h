// The one key table: what each key does, as the Help window lists it and as
// the editor dispatches it (EditorApp::key); a key cannot do one thing and
// be listed as another.
#pragma once

#include <string>
#include <vector>

#include "keys.h"

namespace holo::panels {

enum class Command {
  kNone,  // a mouse gesture: listed, not a key
  kUndo,
  kRedo,
  kSave,
  kOpen,
  kPreviousStage,
  kNextStage,
  kView,  // the view preset by the chord's place in its row: iso, top, front, side
  kFit,
  kCutaway,
  kDimensions,
  kPlan,
  kClearMeasurements,
  kHelp,
  kQuit,
  // The plan view's, while it is on (PlanView::command):
  kDrawWall,
  kInsertCorner,
  kAddDoor,
  kAddWindow,
  kDelete,
  kStopDrawing,
};

// A key with exactly these modifiers.
struct Chord {
  Key key = Key::kOther;
  bool ctrl = false, shift = false;
};

struct Shortcut {
  Command command = Command::kNone;
  std::vector<Chord> chords;  // none for a mouse gesture
  const char* gesture = "";   // the mouse gesture, as the help names it
  const char* what = "";      // what it does
  bool plan = false;          // only while the plan view is on
};

const std::vector<Shortcut>& shortcuts();

// "Ctrl+Shift+Z", "PageUp", "I / Insert", "drag": a row as the help lists it.
std::string keys_text(const Shortcut& s);

// What a key press does, in the order to try them: the plan view's first
// while it is on (a plan command the plan view does not take, Esc while no
// wall is drawn, falls through to the next). `index`: the chord's place in
// its row (kView's preset).
struct KeyCommand {
  Command command = Command::kNone;
  int index = 0;
  bool plan = false;  // the plan view's (Shortcut::plan)
};
std::vector<KeyCommand> commands_for(const KeyPress& k, bool plan);

}  // namespace holo::panels
