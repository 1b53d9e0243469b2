#include "panel_docking.h"

namespace holo::panels {

void place_right(int width, int height, int slot) {
  const float share[3] = {0.32f, 0.30f, 0.38f};
  const float avail = float(height) - 4 * kGap;
  float y = kGap;
  for (int i = 0; i < slot; ++i) y += share[i] * avail + kGap;
  ImGui::SetNextWindowPos(ImVec2(float(width) - kRightWidth - kGap, y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(kRightWidth, share[slot] * avail), ImGuiCond_Always);
}

}  // namespace holo::panels
