#include "panel_widgets.h"

namespace holo::panels {

void mark_pointed_row(PanelState& f, const std::string& id) {
  if (f.pointed != id) return;
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const ImVec2 q(p.x + ImGui::GetContentRegionAvail().x, p.y + ImGui::GetFrameHeight());
  ImGui::GetWindowDrawList()->AddRectFilled(p, q, ImGui::GetColorU32(ImGuiCol_HeaderHovered));
  if (f.scroll_to_pointed) {
    ImGui::SetScrollHereY(0.5f);
    f.scroll_to_pointed = false;
  }
}

void disabled_wrapped(const char* text) {
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", text);
  ImGui::PopStyleColor();
}

}  // namespace holo::panels
