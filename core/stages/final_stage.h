// final: the shell plus the objects the user keeps (their decision where they
// took one, the suggestion otherwise).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "geometry.h"
#include "pipeline_inputs.h"

namespace holo {

class Pipeline;
struct StageDef;

struct FinalOut {
  static constexpr const char* kStage = "final";
  Mesh model;                                 // aligned frame, one group per segment and object
  std::map<std::string, Decision> decisions;  // object id -> the decision used
};

StageDef final_stage();

// Writes the final model in the scan's frame (.obj, .ply, .stl, .glb), or the
// room's floor plan (.svg, .pdf, .dxf: the layout and shell stages'), the
// format by the extension; returns the files written. Throws holo::Error when
// the stages it needs have not run, or naming the file when it cannot be written.
std::vector<std::string> export_final(const Pipeline& p, const std::string& path);

}  // namespace holo
