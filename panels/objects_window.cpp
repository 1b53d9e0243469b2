// The Objects window: keep or discard each object, and all of a kind at once.
#include <imgui.h>

#include "panel_docking.h"
#include "panel_widgets.h"
#include "panel_windows.h"

namespace holo::panels {

namespace a = action;

void objects_window(const EditorState& s, const PanelModel& m, PanelState& f, UiRequests& r,
                    int width, int height) {
  place_right(width, height, 1);
  ImGui::Begin("Objects", nullptr, kDocked);
  auto bulk = [&](const char* label, Decision decision, ObjectKind kind) {
    if (!ImGui::Button(label)) return;
    a::DecideKind d{kind, decision, {}};
    for (const auto& o : m.objects)
      if (o.kind == kind) d.ids.push_back(o.id);
    r.actions.push_back(d);
  };
  bulk("Discard all furniture", Decision::kDiscard, ObjectKind::kFurniture);
  ImGui::SameLine();
  bulk("Keep all pillars", Decision::kKeep, ObjectKind::kPillar);
  if (m.objects.empty())
    disabled_wrapped("none yet (objects stage); click one in the view to flip it");
  for (const auto& o : m.objects) {
    mark_pointed_row(f, o.id);
    ImGui::PushID(o.id.c_str());
    ImGui::ColorButton("##c", rgb(o.colour), ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
    ImGui::SameLine();
    bool keep = o.decision == Decision::kKeep;
    if (ImGui::Checkbox("keep", &keep))
      r.actions.push_back(a::SetDecision{o.id, keep ? Decision::kKeep : Decision::kDiscard});
    ImGui::SameLine();
    bool shown = !s.hidden.count(o.id);
    if (ImGui::Checkbox("##eye", &shown)) r.actions.push_back(a::SetHidden{o.id, !shown});
    ImGui::SameLine();
    // The row fits the column; the rest is in its tooltip. A mark where the
    // decision is not what the objects stage suggested.
    ImGui::Text("%-9s %-9s %4.2f m%s", o.id.c_str(), kind_name(o.kind), o.height,
                o.decision != o.suggestion ? " *" : "");
    if (ImGui::IsItemHovered()) f.hovered = o.id;  // highlighted in the view
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s: %s, %zu points, %.2f m high\nsuggested: %s", o.id.c_str(),
                        kind_name(o.kind), o.points, o.height, decision_name(o.suggestion));
    ImGui::PopID();
  }
  ImGui::End();
}

}  // namespace holo::panels
