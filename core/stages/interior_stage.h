// interior: the scan points inside the shell and farther than a set distance
// from it: what is left once the room's surfaces are taken away.
#pragma once

#include <cstdint>
#include <vector>

namespace holo {

struct StageDef;

struct InteriorOptions {
  double distance = 0.1;  // m: points closer to the shell belong to it
};

struct InteriorOut {
  static constexpr const char* kStage = "interior";
  std::vector<uint32_t> points;  // indices into DownsampleOut::cloud
};

StageDef interior_stage();

}  // namespace holo
