// The pipeline's list: every stage, in order. Adding a stage means its own
// files (core/stages/<id>_stage.h/.cpp), a line in stage_list.cpp and a test.
#pragma once

#include <vector>

#include "stage.h"

namespace holo {

std::vector<StageDef> stage_list();

}  // namespace holo
