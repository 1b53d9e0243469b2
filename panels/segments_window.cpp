// The Segments window: floor, ceiling and walls to show, solo or exclude from
// the shell; the horizontal planes the floor stage chose between.
#include <imgui.h>

#include <cmath>

#include "panel_docking.h"
#include "panel_widgets.h"
#include "panel_windows.h"

namespace holo::panels {
namespace {

namespace a = action;

// Every horizontal plane the floor stage found: make another one the floor or
// the ceiling (floor.floor_at / floor.ceiling_at), or let the stage choose.
void horizontal_planes(const EditorState& s, const PanelModel& m, UiRequests& r) {
  if (m.horizontal.empty() ||
      !ImGui::CollapsingHeader("Horizontal planes", ImGuiTreeNodeFlags_DefaultOpen))
    return;
  for (size_t i = 0; i < m.horizontal.size(); ++i) {
    const HorizontalRow& h = m.horizontal[i];
    ImGui::PushID(int(i));
    ImGui::Text("%+6.2f m %5.1f m2 %-7s", h.level, h.area, h.role.c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", h.why.c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("floor")) r.actions.push_back(a::SetParam{"floor.floor_at", h.level});
    ImGui::SameLine();
    if (ImGui::SmallButton("ceiling"))
      r.actions.push_back(a::SetParam{"floor.ceiling_at", h.level});
    ImGui::PopID();
  }
  const bool chosen =
      !std::isnan(s.params.get("floor.floor_at")) || !std::isnan(s.params.get("floor.ceiling_at"));
  ImGui::BeginDisabled(!chosen);
  if (ImGui::SmallButton("choose automatically")) {
    r.actions.push_back(a::ResetParam{"floor.floor_at"});
    r.actions.push_back(a::ResetParam{"floor.ceiling_at"});
  }
  ImGui::EndDisabled();
}

}  // namespace

void segments_window(const EditorState& s, const PanelModel& m, PanelState& f, UiRequests& r,
                     int width, int height) {
  place_right(width, height, 0);
  ImGui::Begin("Segments", nullptr, kDocked);
  if (m.segments.empty()) ImGui::TextDisabled("none yet (floor and walls stages)");
  for (const auto& seg : m.segments) {
    mark_pointed_row(f, seg.id);
    ImGui::PushID(seg.id.c_str());
    ImGui::ColorButton("##c", rgb(seg.colour), ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
    ImGui::SameLine();
    bool shown = !s.hidden.count(seg.id);
    if (ImGui::Checkbox("##eye", &shown)) r.actions.push_back(a::SetHidden{seg.id, !shown});
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("show / hide");
    ImGui::SameLine();
    if (ImGui::SmallButton(s.solo == seg.id ? "unsolo" : "solo"))
      r.actions.push_back(a::Solo{s.solo == seg.id ? "" : seg.id});
    ImGui::SameLine();
    bool in_shell = !s.excluded.count(seg.id);
    if (ImGui::Checkbox("##shell", &in_shell))
      r.actions.push_back(a::SetExcluded{seg.id, !in_shell});
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("part of the shell (untick to exclude a wrongly detected segment)");
    ImGui::SameLine();
    ImGui::Text("%-8s %6zu pts %5.1f m2", seg.id.c_str(), seg.points, seg.area);
    if (ImGui::IsItemHovered()) f.hovered = seg.id;  // highlighted in the view
    ImGui::PopID();
  }
  horizontal_planes(s, m, r);
  ImGui::End();
}

}  // namespace holo::panels
