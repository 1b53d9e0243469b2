// The Pipeline window: the file, undo / redo, the stages with their state, the
// view options, the status line and the warnings.
#include <imgui.h>

#include <cstdio>
#include <filesystem>

#include "enum_names.h"
#include "panel_windows.h"
#include "stages/stage.h"

namespace holo::panels {
namespace {

namespace a = action;

constexpr EnumName<StageStatus::State> kStates[] = {{StageStatus::State::kStale, "stale"},
                                                    {StageStatus::State::kRunning, "running"},
                                                    {StageStatus::State::kDone, "done"},
                                                    {StageStatus::State::kFailed, "FAILED"}};

void toolbar(const EditorState& s, PanelState& f, UiRequests& r, bool can_undo, bool can_redo) {
  ImGui::TextUnformatted(s.scan_path.empty()
                             ? "(no scan: open one, or drop a file here)"
                             : std::filesystem::path(s.scan_path).filename().c_str());
  if (ImGui::Button("Open...")) f.show_open = true;
  ImGui::SameLine();
  ImGui::BeginDisabled(!can_undo);
  if (ImGui::Button("Undo")) r.undo = true;
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!can_redo);
  if (ImGui::Button("Redo")) r.redo = true;
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button(f.plan ? "3D" : "Plan")) r.toggle_plan = true;
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the room from above: drag a corner of the outline to correct it (P)");
  ImGui::SameLine();
  if (ImGui::Button("Help")) f.show_help = !f.show_help;
}

void stage_row(const EditorState& s, const StageStatus& st, int i, UiRequests& r) {
  ImGui::PushID(i);
  char label[96];
  std::snprintf(label, sizeof label, "%2d %-10s", i + 1, Pipeline::stage_id(i).c_str());
  if (ImGui::Selectable(label, s.stage == i, 0, ImVec2(150, 0)))
    r.actions.push_back(a::SelectStage{Pipeline::stage_id(i)});
  if (ImGui::IsItemHovered()) {
    const StageDef& d = Pipeline::stages()[size_t(i)];
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(380, 400));
    ImGui::BeginTooltip();
    ImGui::TextUnformatted(d.title.c_str());
    ImGui::PushTextWrapPos(360);
    ImGui::TextDisabled("%s", d.about.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
  ImGui::SameLine(160);
  if (st.state == StageStatus::State::kRunning) {
    ImGui::ProgressBar(float(st.progress), ImVec2(120, 0));
  } else if (st.state == StageStatus::State::kDone) {
    ImGui::Text("done %6.0f ms", st.time_ms);
  } else {
    ImGui::TextColored(st.state == StageStatus::State::kFailed ? ImVec4(0.9f, 0.2f, 0.2f, 1)
                                                               : ImVec4(0.5f, 0.5f, 0.5f, 1),
                       "%s", name_in(kStates, st.state));
  }
  if (st.state == StageStatus::State::kFailed && ImGui::IsItemHovered())
    ImGui::SetTooltip("%s", st.message.c_str());
  ImGui::PopID();
}

void stage_list(const EditorState& s, const PanelModel& m, UiRequests& r) {
  for (int i = 0; i < Pipeline::stage_count() && i < int(m.stages.size()); ++i)
    stage_row(s, m.stages[size_t(i)], i, r);
  for (const auto& st : m.stages)
    if (st.state == StageStatus::State::kFailed) ImGui::TextWrapped("%s", st.message.c_str());
  if (ImGui::Button("< Back") && s.stage > 0)
    r.actions.push_back(a::SelectStage{Pipeline::stage_id(s.stage - 1)});
  ImGui::SameLine();
  if (ImGui::Button("Next >") && s.stage + 1 < Pipeline::stage_count())
    r.actions.push_back(a::SelectStage{Pipeline::stage_id(s.stage + 1)});
}

void view_options(const EditorState& s, UiRequests& r) {
  ImGui::TextUnformatted("View");
  for (ViewPreset v : {ViewPreset::kIso, ViewPreset::kTop, ViewPreset::kFront, ViewPreset::kSide}) {
    ImGui::SameLine();
    if (ImGui::RadioButton(view_name(v), s.view == v)) r.actions.push_back(a::SetView{v});
  }
  bool cut = s.cutaway;
  float h = s.cutaway_height;
  if (ImGui::Checkbox("Cutaway", &cut)) r.actions.push_back(a::SetCutaway{cut, h});
  ImGui::SameLine();
  ImGui::SetNextItemWidth(120);
  // The slider shows the state's value each frame, so every change is applied at once.
  if (ImGui::SliderFloat("##cut", &h, 0.2f, 4.0f, "%.2f m"))
    r.actions.push_back(a::SetCutaway{true, h});
  bool flat = s.flat, wire = s.wireframe;
  if (ImGui::Checkbox("Flat", &flat)) r.actions.push_back(a::SetShading{flat});
  ImGui::SameLine();
  if (ImGui::Checkbox("Wireframe", &wire)) r.actions.push_back(a::SetWireframe{wire});
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  if (ImGui::BeginCombo("##colour", colour_name(s.colour))) {
    for (ColourMode c : {ColourMode::kSegment, ColourMode::kNormal, ColourMode::kHeight})
      if (ImGui::Selectable(colour_name(c), s.colour == c)) r.actions.push_back(a::SetColour{c});
    ImGui::EndCombo();
  }
  float ps = s.point_size;
  ImGui::SetNextItemWidth(90);
  ImGui::SliderFloat("Point size", &ps, 1, 8, "%.0f px");
  if (ImGui::IsItemDeactivatedAfterEdit()) r.actions.push_back(a::SetPointSize{ps});
  ImGui::SameLine();
  bool dims = s.dimensions;
  if (ImGui::Checkbox("Dimensions", &dims)) r.actions.push_back(a::SetDimensions{dims});
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("each wall's length over the view (D)");
}

// What the stages warned of (report.json's "warnings") and decisions that no
// longer name an object, collapsed under a count.
void warnings(const PanelModel& m) {
  const size_t n = m.warnings.size() + m.unmatched.size();
  if (n == 0) return;
  const std::string title = "Warnings (" + std::to_string(n) + ")###warnings";
  if (!ImGui::CollapsingHeader(title.c_str())) return;
  // Wrapped: a warning is read in full (a skipped edit's reason was cut off).
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.65f, 0.4f, 0, 1));
  for (const auto& w : m.warnings) ImGui::TextWrapped("%s", w.c_str());
  for (const auto& u : m.unmatched)
    ImGui::TextWrapped("decision %s: no such object in this run, not applied", u.c_str());
  ImGui::PopStyleColor();
}

}  // namespace

void pipeline_panel(const EditorState& s, const PanelModel& m, PanelState& f, UiRequests& r,
                    bool can_undo, bool can_redo) {
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(300, 0), ImGuiCond_Always);
  ImGui::Begin("Pipeline", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize);
  toolbar(s, f, r, can_undo, can_redo);
  ImGui::Separator();
  stage_list(s, m, r);
  ImGui::Separator();
  view_options(s, r);
  if (!f.message.empty()) ImGui::TextWrapped("%s", f.message.c_str());
  warnings(m);
  f.pipeline_bottom = ImGui::GetWindowPos().y + ImGui::GetWindowHeight();
  ImGui::End();
}

}  // namespace holo::panels
