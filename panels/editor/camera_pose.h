// The camera of a saved session (plain numbers: no GL, no camera class here).
#pragma once

namespace holo::panels {

// Where the camera looked when a session was saved (the renderer's frame),
// so it reopens as it was left; `set` false: fit the scene as for a new scan.
struct CameraPose {
  bool set = false;
  float yaw = 0, pitch = 0, distance = 0;
  float target[3] = {0, 0, 0};
  bool operator==(const CameraPose& o) const {
    return set == o.set && yaw == o.yaw && pitch == o.pitch && distance == o.distance &&
           target[0] == o.target[0] && target[1] == o.target[1] && target[2] == o.target[2];
  }
};

}  // namespace holo::panels
