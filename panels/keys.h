// The keys the editor reacts to, whatever the host (the GLFW window
// translates its codes; scripts and tests name them directly).
#pragma once

namespace holo::panels {

enum class Key {
  kOther,
  kZ,
  kS,
  kO,
  k1,
  k2,
  k3,
  k4,
  kF,
  kC,
  kD,
  kP,
  kM,  // clears the measurements
  kPageUp,
  kPageDown,
  kF1,
  kEscape,
  // The plan view's edits: W draws a wall, I or Insert inserts a corner,
  // Delete or BackSpace deletes what the mouse is over.
  kW,
  kI,
  kInsert,
  kDelete,
};

struct KeyPress {
  Key key = Key::kOther;
  bool ctrl = false, shift = false;
};

}  // namespace holo::panels
