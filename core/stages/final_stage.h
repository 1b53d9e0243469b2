// final: the shell plus the objects the user keeps (their decision where they
// took one, the suggestion otherwise).
#pragma once

#include <map>
#include <string>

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

}  // namespace holo
