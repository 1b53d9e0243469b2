#include "param_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace holo::panels {
namespace {

constexpr float kNarrowest = 160;  // px: a slider narrower gets a row of its own
constexpr double kFine = 10;       // Shift while dragging: this many times finer

// A real value's slider. Shift: fine steps, a tenth of a pixel's worth a
// pixel, to the drag's end (the slider itself would jump to where the mouse
// is): the value follows the mouse's motion, not its place on the slider,
// and is what the slider shows (a format with no conversion is printed as it is).
bool float_slider(const ParamDecl& d, const char* label, double value, double& next, float width) {
  float f = static_cast<float>(value);
  const std::string unit = d.unit.empty() ? std::string() : " " + d.unit;
  const ImGuiIO& io = ImGui::GetIO();
  ImGuiStorage* fine = ImGui::GetStateStorage();
  const ImGuiID id = ImGui::GetID(label);  // the slider's own id
  char shown[64];
  std::snprintf(shown, sizeof shown, "%.4g%s (fine)", value, unit.c_str());
  const std::string fmt = fine->GetBool(id) ? shown : "%.4g" + unit;
  const bool changed = ImGui::SliderFloat(label, &f, float(d.min), float(d.max), fmt.c_str(),
                                          ImGuiSliderFlags_AlwaysClamp);
  if (ImGui::IsItemActive() && ((io.KeyShift && !io.KeyCtrl) || fine->GetBool(id))) {
    fine->SetBool(id, true);
    const double per_px = (d.max - d.min) / std::max(double(width), 1.0) / kFine;
    next = std::clamp(value + double(io.MouseDelta.x) * per_px, d.min, d.max);
    return io.MouseDelta.x != 0;
  }
  if (fine->GetBool(id)) {  // the release: the value the fine drag made
    fine->SetBool(id, false);
    next = value;
    return false;
  }
  // The slider holds a float: its value as the decimal it shows (0.03, not
  // 0.0299999993), within the double range (float(0.005) is below 0.005, and
  // a value typed at the bound was refused as outside it).
  char text[32];
  std::snprintf(text, sizeof text, "%.7g", double(f));
  next = std::clamp(std::strtod(text, nullptr), d.min, d.max);
  return changed;
}

// The widget for one declaration, `width` wide, labelled `label` ("##id":
// none); true when the user changed the value.
bool value_widget(const ParamDecl& d, const char* label, double value, double& next, float width) {
  if (d.allows_auto) {
    bool is_auto = std::isnan(value);
    const float before = ImGui::GetCursorPosX();
    if (ImGui::Checkbox("auto", &is_auto)) {
      next = is_auto ? NAN : 0.5 * (d.min + d.max);
      return true;
    }
    if (is_auto) {
      ImGui::SameLine();
      ImGui::TextDisabled("%s", label[0] == '#' ? "" : d.label.c_str());
      return false;
    }
    ImGui::SameLine();
    width -= ImGui::GetCursorPosX() - before;  // the checkbox's share of the row
  }
  ImGui::SetNextItemWidth(std::max(width, 60.0f));
  if (d.is_choice()) {
    const int i = static_cast<int>(value);
    bool changed = false;
    if (ImGui::BeginCombo(label, d.choices[size_t(i)].c_str())) {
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
    const bool changed = ImGui::SliderInt(label, &i, int(d.min), int(d.max));
    next = i;
    return changed;
  }
  return float_slider(d, label, value, next, width);
}

// One parameter's row: its widget (label beside it, or above when narrow),
// its tooltip and its reset button; an edit made there goes to `edit`.
void param_row(const ParamSet& params, const ParamDecl& d, bool label_above, float width,
               std::optional<ParamEdit>& edit) {
  ImGui::PushID(d.id.c_str());
  const double value = params.get(d.id);
  double next = value;
  if (label_above) {
    ImGui::TextUnformatted(d.label.c_str());
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s\n%s  (%s)\nCtrl+click: type a value; Shift+drag: fine steps",
                        d.help.c_str(), d.id.c_str(), d.describe_range().c_str());
  }
  const std::string hidden = "##" + d.id;
  const bool changed =
      value_widget(d, label_above ? hidden.c_str() : d.label.c_str(), value, next, width);
  const bool released = ImGui::IsItemDeactivatedAfterEdit();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s\n%s  (%s)\nCtrl+click: type a value; Shift+drag: fine steps",
                      d.help.c_str(), d.id.c_str(), d.describe_range().c_str());
  ImGui::SameLine();
  if (ImGui::SmallButton("reset") && !same_value(value, d.def)) edit = ParamEdit{d.id, d.def, true};
  if (changed || released)
    edit =
        ParamEdit{d.id, next, released || d.is_choice() || std::isnan(next) != std::isnan(value)};
  ImGui::PopID();
}

}  // namespace

std::optional<ParamEdit> param_panel(const ParamSet& params, const std::string& stage) {
  std::optional<ParamEdit> edit;
  // Widgets as wide as the panel leaves beside the longest label and the
  // reset button, so that no label or button is cut at the panel's edge.
  const ImGuiStyle& st = ImGui::GetStyle();
  float label = 0;
  size_t advanced = 0;
  for (const ParamDecl& d : params.decls())
    if (d.stage() == stage) {
      label = std::max(label, ImGui::CalcTextSize(d.label.c_str()).x);
      advanced += d.advanced;
    }
  const float reset = ImGui::CalcTextSize("reset").x + 2 * st.FramePadding.x;
  const float avail = ImGui::GetContentRegionAvail().x - reset - st.ItemSpacing.x;
  float width = avail - label - st.ItemInnerSpacing.x;
  // A slider too narrow to set a value with (57 px: a pixel was 0.013 m of
  // walls.distance) gets the row to itself, its label on the row above;
  // Ctrl+click on a slider types the value.
  const bool label_above = width < kNarrowest;
  if (label_above) width = avail;
  for (const ParamDecl& d : params.decls())
    if (d.stage() == stage && !d.advanced) param_row(params, d, label_above, width, edit);
  // The rarely touched rules fold away (closed at first), each still a slider.
  const std::string fold = "Advanced (" + std::to_string(advanced) + ")";
  // Unindented, so their rows are as wide as the others (reset buttons whole).
  if (advanced && ImGui::TreeNode(fold.c_str())) {
    ImGui::Unindent(st.IndentSpacing);
    for (const ParamDecl& d : params.decls())
      if (d.stage() == stage && d.advanced) param_row(params, d, label_above, width, edit);
    ImGui::Indent(st.IndentSpacing);
    ImGui::TreePop();
  }
  return edit;
}

}  // namespace holo::panels
