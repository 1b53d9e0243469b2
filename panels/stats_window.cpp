// The Stats and export window: the file fields, the room's figures, each
// segment's coverage.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <cstdio>

#include "formats.h"
#include "panel_docking.h"
#include "panel_windows.h"

namespace holo::panels {

// The file fields first, where a long list of walls cannot push them out of
// sight; the figures wrapped to the panel's width; the per-segment coverage
// in a region of its own that scrolls.
void stats_window(const PanelModel& m, PanelState& f, UiRequests& r, int width, int height) {
  place_right(width, height, 2);
  ImGui::Begin("Stats and export", nullptr, kDocked);
  ImGui::SetNextItemWidth(150);
  // Enter in a field does what its button does.
  const auto enter = ImGuiInputTextFlags_EnterReturnsTrue;
  if (ImGui::InputText("##export", &f.export_path, enter)) r.export_path = f.export_path;
  ImGui::SameLine();
  if (ImGui::Button("Export")) r.export_path = f.export_path;
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "by the extension: the model as %s, the floor plan as %s, or the building "
        "model as %s",
        formats_list(false).c_str(), plan_formats_list().c_str(), building_formats_list().c_str());
  ImGui::SetNextItemWidth(150);
  if (ImGui::InputText("##shot", &f.screenshot_path, enter)) r.screenshot_path = f.screenshot_path;
  ImGui::SameLine();
  if (ImGui::Button("Screenshot")) r.screenshot_path = f.screenshot_path;
  ImGui::SetNextItemWidth(150);
  if (ImGui::InputText("##session", &f.session_path, enter)) r.save_session = f.session_path;
  ImGui::SameLine();
  if (ImGui::Button("Save")) r.save_session = f.session_path;
  ImGui::SameLine();
  if (ImGui::Button("Load")) r.open_session = f.session_path;
  ImGui::Separator();
  ImGui::TextWrapped("surface %.1f m2: horizontal %.1f, wall %.1f, floor %.1f", m.total_area,
                     m.horizontal_area, m.wall_area, m.floor_area_seen);
  if (m.has_shell) {
    ImGui::TextWrapped("room: floor %.2f m2, height %.2f m, volume %.1f m3 (%s)", m.floor_area,
                       m.ceiling_height, m.volume, m.watertight ? "watertight" : "NOT watertight");
    std::string walls;
    for (const auto& [id, kind, len] : m.wall_lengths) {
      char buf[48];
      std::snprintf(buf, sizeof buf, "%s %.2f  ", id.c_str(), len);
      walls += buf;
    }
    ImGui::TextWrapped("walls: %s", walls.c_str());
  }
  ImGui::BeginChild("coverage");
  for (const auto& seg : m.segments)
    if (seg.coverage >= 0) {
      ImGui::Text("%-8s seen", seg.id.c_str());
      ImGui::SameLine(110);
      ImGui::ProgressBar(float(seg.coverage), ImVec2(120, 0));
    }
  ImGui::EndChild();
  ImGui::End();
}

}  // namespace holo::panels
