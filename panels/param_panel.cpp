#include "param_panel.h"

#include <imgui.h>

#include <string>

namespace holo::panels {

std::optional<ParamEdit> param_panel(const ParamSet& params, const std::string& stage) {
  std::optional<ParamEdit> edit;
  for (const ParamDecl& d : params.decls()) {
    if (d.stage() != stage) continue;
    ImGui::PushID(d.id.c_str());
    const double value = params.get(d.id);
    bool changed = false;
    double next = value;
    if (d.is_choice()) {
      int i = static_cast<int>(value);
      if (ImGui::BeginCombo(d.label.c_str(), d.choices[size_t(i)].c_str())) {
        for (int k = 0; k < int(d.choices.size()); ++k)
          if (ImGui::Selectable(d.choices[size_t(k)].c_str(), k == i)) {
            next = k;
            changed = true;
          }
        ImGui::EndCombo();
      }
    } else if (d.integer) {
      int i = static_cast<int>(value);
      changed = ImGui::SliderInt(d.label.c_str(), &i, int(d.min), int(d.max));
      next = i;
    } else {
      float f = static_cast<float>(value);
      const std::string fmt = "%.4g" + (d.unit.empty() ? std::string() : " " + d.unit);
      changed = ImGui::SliderFloat(d.label.c_str(), &f, float(d.min), float(d.max), fmt.c_str(),
                                   ImGuiSliderFlags_AlwaysClamp);
      next = f;
    }
    const bool released = ImGui::IsItemDeactivatedAfterEdit();
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s\n%s  (%s)", d.help.c_str(), d.id.c_str(), d.describe_range().c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("reset") && value != d.def) edit = ParamEdit{d.id, d.def, true};
    if (changed || released) edit = ParamEdit{d.id, next, released || d.is_choice()};
    ImGui::PopID();
  }
  return edit;
}

}  // namespace holo::panels
