#include "shortcuts.h"

namespace holo::panels {
namespace {

const char* key_name(Key k) {
  switch (k) {
    case Key::kZ:
      return "Z";
    case Key::kS:
      return "S";
    case Key::kO:
      return "O";
    case Key::k1:
      return "1";
    case Key::k2:
      return "2";
    case Key::k3:
      return "3";
    case Key::k4:
      return "4";
    case Key::kF:
      return "F";
    case Key::kC:
      return "C";
    case Key::kD:
      return "D";
    case Key::kP:
      return "P";
    case Key::kM:
      return "M";
    case Key::kPageUp:
      return "PageUp";
    case Key::kPageDown:
      return "PageDown";
    case Key::kF1:
      return "F1";
    case Key::kEscape:
      return "Esc";
    case Key::kW:
      return "W";
    case Key::kI:
      return "I";
    case Key::kInsert:
      return "Insert";
    case Key::kDelete:
      return "Delete";
    case Key::kOther:
      break;
  }
  return "?";
}

}  // namespace

const std::vector<Shortcut>& shortcuts() {
  using C = Command;
  using K = Key;
  static const std::vector<Shortcut> s = {
      {C::kUndo, {{K::kZ, true}}, "", "undo"},
      {C::kRedo, {{K::kZ, true, true}}, "", "redo"},
      {C::kSave, {{K::kS, true}}, "", "save the session"},
      {C::kOpen, {{K::kO, true}}, "", "open a scan or a session"},
      {C::kPreviousStage, {{K::kPageUp}}, "", "previous stage"},
      {C::kNextStage, {{K::kPageDown}}, "", "next stage"},
      {C::kView, {{K::k1}, {K::k2}, {K::k3}, {K::k4}}, "", "iso, top, front, side view"},
      {C::kFit, {{K::kF}}, "", "fit the view"},
      {C::kCutaway, {{K::kC}}, "", "cutaway on / off"},
      {C::kDimensions, {{K::kD}}, "", "dimensions on / off"},
      {C::kPlan, {{K::kP}}, "", "plan view on / off"},
      {C::kNone,
       {},
       "Shift+click",
       "two points: their distance, drawn on the line and kept (the plan snaps to corners "
       "and walls; Alt: no snapping)"},
      {C::kClearMeasurements, {{K::kM}}, "", "clear the measurements"},
      {C::kNone, {}, "drag", "plan: a corner, a wall or an opening (Alt: no snapping)", true},
      {C::kDrawWall,
       {{K::kW}},
       "",
       "plan: then two clicks draw a wall; the room is cut along it",
       true},
      {C::kStopDrawing, {{K::kEscape}}, "", "plan: stop drawing a wall", true},
      {C::kInsertCorner, {{K::kI}, {K::kInsert}}, "", "plan: insert a corner here", true},
      {C::kAddDoor, {{K::kO}}, "", "plan: add a door here", true},
      {C::kAddWindow, {{K::kO, false, true}}, "", "plan: add a window here", true},
      {C::kDelete, {{K::kDelete}}, "", "plan: delete the corner, wall or opening here", true},
      {C::kNone,
       {},
       "right click",
       "plan: a menu of these; an opening's sizes; a wall's length to type",
       true},
      {C::kHelp, {{K::kF1}}, "", "this help"},
      {C::kQuit, {{K::kEscape}}, "", "quit"},
  };
  return s;
}

std::string keys_text(const Shortcut& s) {
  std::string t = s.plan ? "  " : "";
  for (size_t i = 0; i < s.chords.size(); ++i) {
    const Chord& c = s.chords[i];
    if (i) t += s.command == Command::kView ? " " : " / ";
    t += std::string(c.ctrl ? "Ctrl+" : "") + (c.shift ? "Shift+" : "") + key_name(c.key);
  }
  return t + s.gesture;
}

std::vector<KeyCommand> commands_for(const KeyPress& k, bool plan) {
  std::vector<KeyCommand> out;
  for (const bool plan_rows : {true, false}) {
    if (plan_rows && !plan) continue;
    for (const Shortcut& s : shortcuts()) {
      if (s.plan != plan_rows) continue;
      for (size_t i = 0; i < s.chords.size(); ++i)
        if (s.chords[i].key == k.key && s.chords[i].ctrl == k.ctrl && s.chords[i].shift == k.shift)
          out.push_back({s.command, int(i), s.plan});
    }
  }
  return out;
}

}  // namespace holo::panels
