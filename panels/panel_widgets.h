// Small pieces several windows draw the same way.
#pragma once

#include <imgui.h>

#include <array>
#include <cstdint>
#include <string>

#include "editor_panels.h"

namespace holo::panels {

inline ImVec4 rgb(const std::array<uint8_t, 3>& c) {
  return ImVec4(c[0] / 255.f, c[1] / 255.f, c[2] / 255.f, 1);
}

// The row of what the mouse points at in the view: a band behind it (drawn
// first, under the row's widgets), scrolled into sight when it is new.
void mark_pointed_row(PanelState& f, const std::string& id);

// A greyed note wrapped to the panel's width (TextDisabled does not wrap).
void disabled_wrapped(const char* text);

}  // namespace holo::panels
