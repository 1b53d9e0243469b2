#include "input_queue.h"

#include <algorithm>
#include <vector>

namespace holo::view {

void InputQueue::push(const InputEvent& e) {
  if (e.kind == InputEvent::Kind::kKey && e.action == InputEvent::Action::kRepeat)
    for (const InputEvent& q : q_)
      if (q.kind == InputEvent::Kind::kKey && q.key == e.key &&
          q.action == InputEvent::Action::kRepeat)
        return;
  q_.push_back(e);
}

void InputQueue::drain(const std::function<void(const InputEvent&)>& apply) {
  std::vector<int> seen;  // editing keys with an event this frame
  bool pressed = false;   // an editing key went down this frame
  while (!q_.empty()) {
    const InputEvent e = q_.front();
    if (e.kind == InputEvent::Kind::kChar) {
      if (pressed) break;
    } else if (!e.printable) {
      if (std::find(seen.begin(), seen.end(), e.key) != seen.end()) break;
      seen.push_back(e.key);
      if (e.action != InputEvent::Action::kRelease && !e.modifier) pressed = true;
    }
    q_.pop_front();
    apply(e);
  }
}

}  // namespace holo::view
