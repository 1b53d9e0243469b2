#include "input_queue.h"

#include <algorithm>
#include <vector>

namespace holo::view {

void InputQueue::push(InputEvent e) {
  if (e.kind == InputEvent::Kind::kKey) {
    if (e.action == InputEvent::Action::kPress)
      printable_[e.key] = e.printable;
    else if (const auto it = printable_.find(e.key); it != printable_.end())
      e.printable = it->second;  // as at its press (Ctrl may be up by now)
    if (e.action == InputEvent::Action::kRepeat)
      for (const InputEvent& q : q_)
        if (q.kind == InputEvent::Kind::kKey && q.key == e.key &&
            q.action == InputEvent::Action::kRepeat)
          return;
  }
  q_.push_back(e);
}

void InputQueue::drain(const std::function<void(const InputEvent&)>& apply) {
  std::vector<int> seen;  // editing keys and modifiers with an event this frame
  bool pressed = false;   // an editing key went down this frame
  bool editing = false;   // an editing key had an event this frame
  while (!q_.empty()) {
    const InputEvent e = q_.front();
    if (e.kind == InputEvent::Kind::kClick) {
      q_.pop_front();
      break;  // this frame handles the click; what follows, the next
    }
    if (e.kind == InputEvent::Kind::kChar) {
      if (pressed) break;
    } else if (!e.printable) {
      if (std::find(seen.begin(), seen.end(), e.key) != seen.end()) break;
      if (e.modifier && editing) break;  // Ctrl's release waits while Ctrl+A is read
      seen.push_back(e.key);
      if (!e.modifier) {
        editing = true;
        if (e.action != InputEvent::Action::kRelease) pressed = true;
      }
    }
    q_.pop_front();
    apply(e);
  }
}

}  // namespace holo::view
