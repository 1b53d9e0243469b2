// The Parameters window: the selected stage's sliders, below the Pipeline window.
#include <imgui.h>

#include <algorithm>

#include "panel_docking.h"
#include "panel_windows.h"
#include "param_panel.h"

namespace holo::panels {

namespace a = action;

void params_window(const EditorState& s, const PanelState& f, UiRequests& r, int height) {
  // Below the pipeline panel (its height of the last frame), to the bottom.
  const float top = std::max(f.pipeline_bottom, 100.0f) + kGap;
  ImGui::SetNextWindowPos(ImVec2(kGap, top), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(kLeftWidth, std::max(120.0f, float(height) - top - kGap)),
                           ImGuiCond_Always);
  ImGui::Begin("Parameters", nullptr, kDocked);
  const std::string stage = Pipeline::stage_id(s.stage);
  ImGui::Text("%s", Pipeline::stage_title(s.stage).c_str());
  ImGui::PushItemWidth(140);
  if (auto e = param_panel(s.params, stage))
    r.actions.push_back(a::SetParam{e->id, e->value, !e->final});
  ImGui::PopItemWidth();
  bool any = false;
  for (const auto& d : s.params.decls()) any |= d.stage() == stage;
  if (!any) ImGui::TextDisabled("this stage has no parameters");
  ImGui::End();
}

}  // namespace holo::panels
