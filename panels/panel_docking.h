// Where the docked windows stand: two columns along the window's sides,
// placed every frame from the window's size, so that nothing covers another
// or leaves the window on resize.
#pragma once

#include <imgui.h>

namespace holo::panels {

constexpr ImGuiWindowFlags kDocked = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize;
constexpr float kGap = 8, kLeftWidth = 300, kRightWidth = 340;

// The right column's three panels share its height: segments (slot 0),
// objects (1), stats (2).
void place_right(int width, int height, int slot);

}  // namespace holo::panels
