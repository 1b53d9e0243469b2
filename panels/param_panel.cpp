#include "param_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace holo::panels {
namespace {

// The widget for one declaration, `width` wide; true when the user changed the value.
bool value_widget(const ParamDecl& d, double value, double& next, float width) {
  if (d.allows_auto) {
    bool is_auto = std::isnan(value);
    const float before = ImGui::GetCursorPosX();
    if (ImGui::Checkbox("auto", &is_auto)) {
      next = is_auto ? NAN : 0.5 * (d.min + d.max);
      return true;
    }
    if (is_auto) {
      ImGui::SameLine();
      ImGui::TextDisabled("%s", d.label.c_str());
      return false;
    }
    ImGui::SameLine();
    width -= ImGui::GetCursorPosX() - before;  // the checkbox's share of the row
  }
  ImGui::SetNextItemWidth(std::max(width, 60.0f));
  if (d.is_choice()) {
    const int i = static_cast<int>(value);
    bool changed = false;
    if (ImGui::BeginCombo(d.label.c_str(), d.choices[size_t(i)].c_str())) {
      for (int k = 0; k < int(d.choices.size()); ++k)
        if (ImGui::Selectable(d.choices[size_t(k)].c_str(), k == i)) {
          next = k;
          changed = true;
        }
      ImGui::EndCombo();
    }
    return changed;
  }
  if (d.integer) {
    int i = static_cast<int>(value);
    const bool changed = ImGui::SliderInt(d.label.c_str(), &i, int(d.min), int(d.max));
    next = i;
    return changed;
  }
  float f = static_cast<float>(value);
  const std::string fmt = "%.4g" + (d.unit.empty() ? std::string() : " " + d.unit);
  const bool changed = ImGui::SliderFloat(d.label.c_str(), &f, float(d.min), float(d.max),
                                          fmt.c_str(), ImGuiSliderFlags_AlwaysClamp);
  next = f;
  return changed;
}

}  // namespace

std::optional<ParamEdit> param_panel(const ParamSet& params, const std::string& stage) {
  std::optional<ParamEdit> edit;
  // Widgets as wide as the panel leaves beside the longest label and the
  // reset button, so that no label or button is cut at the panel's edge.
  const ImGuiStyle& st = ImGui::GetStyle();
  float label = 0;
  for (const ParamDecl& d : params.decls())
    if (d.stage() == stage) label = std::max(label, ImGui::CalcTextSize(d.label.c_str()).x);
  const float reset = ImGui::CalcTextSize("reset").x + 2 * st.FramePadding.x;
  const float width =
      ImGui::GetContentRegionAvail().x - label - reset - st.ItemInnerSpacing.x - st.ItemSpacing.x;
  for (const ParamDecl& d : params.decls()) {
    if (d.stage() != stage) continue;
    ImGui::PushID(d.id.c_str());
    const double value = params.get(d.id);
    double next = value;
    const bool changed = value_widget(d, value, next, width);
    const bool released = ImGui::IsItemDeactivatedAfterEdit();
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s\n%s  (%s)", d.help.c_str(), d.id.c_str(), d.describe_range().c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("reset") && !same_value(value, d.def))
      edit = ParamEdit{d.id, d.def, true};
    if (changed || released)
      edit =
          ParamEdit{d.id, next, released || d.is_choice() || std::isnan(next) != std::isnan(value)};
    ImGui::PopID();
  }
  return edit;
}

}  // namespace holo::panels
