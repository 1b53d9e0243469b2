// Checks a window's panel layout: every panel inside the window, none over
// another. Shared by the in-process layout test and the real-window one
// (which reads the rectangles the editor wrote with `panel-rects`).
#pragma once

#include <string>
#include <vector>

namespace holo::testing {

struct PanelBox {
  std::string title;
  float x = 0, y = 0, w = 0, h = 0;
};

// One line per problem ("Objects leaves the window at 1024x700"); empty when the layout fits.
std::vector<std::string> panel_layout_problems(const std::vector<PanelBox>& panels, int width,
                                               int height);

}  // namespace holo::testing
