// The parameters panel: sliders generated from a stage's parameter
// declarations. Panels never touch GL and never change core state: they
// return the edit, and the caller applies it through the action layer.
#pragma once

#include <optional>
#include <string>

#include "params.h"

namespace holo::panels {

struct ParamEdit {
  std::string id;
  double value = 0;
  bool final = false;  // the slider was released: the moment to recompute
};

// Draws one widget per parameter of `stage` into the current ImGui window:
// a slider with its unit, a combo for choices, a help tooltip and a reset
// button. Returns the edit made this frame, if any.
std::optional<ParamEdit> param_panel(const ParamSet& params, const std::string& stage);

}  // namespace holo::panels
