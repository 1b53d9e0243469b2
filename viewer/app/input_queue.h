// Keyboard events queued for ImGui 1.86, which reads each key as held or not
// once a frame: a press and its release within one frame (quick typing, a
// slow frame, xdotool) are lost, and a held key's repeats do not count. Each
// frame takes the events it can see in order and leaves the rest for the
// next: one event per editing key (BackSpace, arrows, Ctrl+A: a key whose
// state ImGui reads) and per modifier, no modifier change after an editing
// key's event (Ctrl's release waits while Ctrl+A is read), and no character
// after an editing key's press (ImGui takes a frame's characters before its
// keys, so "x" then BackSpace would delete the x first). Printable keys pass
// freely: their characters carry the text.
#pragma once

#include <deque>
#include <functional>
#include <map>

namespace holo::view {

struct InputEvent {
  // kClick: a mouse button went down here (ImGui sees it at the next frame):
  // what was typed after it waits for the frame after, so that a click into a
  // text field is handled before the keys meant for it (Ctrl+A after a click).
  enum class Kind { kKey, kChar, kClick } kind = Kind::kKey;
  enum class Action { kPress, kRelease, kRepeat } action = Action::kPress;
  int key = 0, scancode = 0, mods = 0;  // the window system's codes (GLFW's)
  unsigned codepoint = 0;               // kChar
  bool printable = false;  // kKey: a key that types a character (no Ctrl/Alt/Super held)
  bool modifier = false;   // kKey: Shift, Ctrl, Alt or Super (its press types nothing)
};

class InputQueue {
 public:
  // A key's repeat while another of its repeats still waits is dropped: with
  // frames slower than the key repeat, a held BackSpace would otherwise go on
  // deleting long after it was let go.
  void push(InputEvent e);
  bool empty() const { return q_.empty(); }
  size_t size() const { return q_.size(); }
  // Hands this frame's events to `apply` in order; the rest wait.
  void drain(const std::function<void(const InputEvent&)>& apply);

 private:
  std::deque<InputEvent> q_;
  std::map<int, bool> printable_;  // per key, whether its last press typed a character
};

}  // namespace holo::view
