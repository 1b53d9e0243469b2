#include "panel_layout.h"

namespace holo::testing {

std::vector<std::string> panel_layout_problems(const std::vector<PanelBox>& panels, int width,
                                               int height) {
  std::vector<std::string> out;
  const std::string at = " at " + std::to_string(width) + "x" + std::to_string(height);
  for (size_t i = 0; i < panels.size(); ++i) {
    const PanelBox& a = panels[i];
    if (a.x < 0 || a.y < 0 || a.x + a.w > float(width) || a.y + a.h > float(height))
      out.push_back(a.title + " leaves the window" + at);
    for (size_t j = i + 1; j < panels.size(); ++j) {
      const PanelBox& b = panels[j];
      const bool apart =
          a.x + a.w <= b.x || b.x + b.w <= a.x || a.y + a.h <= b.y || b.y + b.h <= a.y;
      if (!apart) out.push_back(a.title + " overlaps " + b.title + at);
    }
  }
  return out;
}

}  // namespace holo::testing
