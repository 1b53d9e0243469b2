#include "editor_panels.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "colours.h"
#include "enum_names.h"
#include "formats.h"
#include "param_panel.h"
#include "session_dialogs.h"
#include "stages/stage.h"

namespace holo::panels {
namespace {

namespace a = action;

ImVec4 rgb(const std::array<uint8_t, 3>& c) {
  return ImVec4(c[0] / 255.f, c[1] / 255.f, c[2] / 255.f, 1);
}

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
  const ImVec4 amber(0.65f, 0.4f, 0, 1);
  for (const auto& w : m.warnings) ImGui::TextColored(amber, "%s", w.c_str());
  for (const auto& u : m.unmatched)
    ImGui::TextColored(amber, "decision %s: no such object in this run, not applied", u.c_str());
}

// The row of what the mouse points at in the view: a band behind it (drawn
// first, under the row's widgets), scrolled into sight when it is new.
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

// A greyed note wrapped to the panel's width (TextDisabled does not wrap).
void disabled_wrapped(const char* text) {
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", text);
  ImGui::PopStyleColor();
}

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

// The panels stand in two columns along the window's sides, placed every
// frame from its size: nothing covers another or leaves the window on resize.
constexpr ImGuiWindowFlags kDocked = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize;
constexpr float kGap = 8, kLeftWidth = 300, kRightWidth = 340;

// The right column's three panels share its height: segments, objects, stats.
void place_right(int width, int height, int slot) {
  const float share[3] = {0.32f, 0.30f, 0.38f};
  const float avail = float(height) - 4 * kGap;
  float y = kGap;
  for (int i = 0; i < slot; ++i) y += share[i] * avail + kGap;
  ImGui::SetNextWindowPos(ImVec2(float(width) - kRightWidth - kGap, y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(kRightWidth, share[slot] * avail), ImGuiCond_Always);
}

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

// The file fields first, where a long list of walls cannot push them out of
// sight; the figures wrapped to the panel's width; the per-segment coverage
// in a region of its own that scrolls.
void stats_window(const PanelModel& m, PanelState& f, UiRequests& r, int width, int height) {
  place_right(width, height, 2);
  ImGui::Begin("Stats and export", nullptr, kDocked);
  ImGui::SetNextItemWidth(150);
  ImGui::InputText("##export", &f.export_path);
  ImGui::SameLine();
  if (ImGui::Button("Export")) r.export_path = f.export_path;
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("by the extension: the model as %s, or the floor plan as %s",
                      formats_list(false).c_str(), plan_formats_list().c_str());
  ImGui::SetNextItemWidth(150);
  ImGui::InputText("##shot", &f.screenshot_path);
  ImGui::SameLine();
  if (ImGui::Button("Screenshot")) r.screenshot_path = f.screenshot_path;
  ImGui::SetNextItemWidth(150);
  ImGui::InputText("##session", &f.session_path);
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

void open_window(PanelState& f, UiRequests& r) {
  if (!f.show_open) return;
  ImGui::SetNextWindowSize(ImVec2(420, 360), ImGuiCond_FirstUseEver);
  ImGui::Begin("Open a scan", &f.show_open);
  // A path typed (or pasted) and Enter, or a file picked below.
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  ImGui::SetNextItemWidth(-60);
  const bool typed =
      ImGui::InputText("##open_path", &f.open_path, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if ((ImGui::Button("Open") || typed) && !f.open_path.empty()) {
    r.open_scan = f.open_path;
    f.show_open = false;
  }
  ImGui::TextWrapped("%s", std::filesystem::absolute(f.browse_dir).lexically_normal().c_str());
  if (!f.recent.empty()) {
    ImGui::TextUnformatted("Recent:");
    for (const auto& p : f.recent)
      if (ImGui::Selectable(p.c_str())) r.open_scan = p;
    ImGui::Separator();
  }
  if (ImGui::Selectable(".."))
    f.browse_dir = (std::filesystem::path(f.browse_dir) / "..").lexically_normal().string();
  std::vector<std::filesystem::directory_entry> entries;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(f.browse_dir, ec)) entries.push_back(e);
  std::sort(entries.begin(), entries.end(),
            [](const auto& a, const auto& b) { return a.path() < b.path(); });
  for (const auto& e : entries) {
    const std::string name = e.path().filename().string();
    if (e.is_directory(ec)) {
      if (ImGui::Selectable((name + "/").c_str())) f.browse_dir = e.path().string();
    } else if (is_scan_file(name) || name.ends_with(".holorecon.json")) {
      if (ImGui::Selectable(name.c_str())) {
        r.open_scan = e.path().string();
        f.show_open = false;
      }
    }
  }
  ImGui::End();
}

void help_window(PanelState& f) {
  if (!f.show_help) return;
  ImGui::SetNextWindowPos(ImVec2(320, 8), ImGuiCond_FirstUseEver);
  ImGui::Begin("Help", &f.show_help, ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::TextUnformatted(
      "Mouse: left drag orbits, right drag pans, wheel zooms; a click on an object flips keep / "
      "discard,\nelsewhere it says what is there and where; Shift+click two points to measure "
      "their distance.");
  for (const auto& [key, what] : shortcuts()) ImGui::Text("%-16s %s", key.c_str(), what.c_str());
  ImGui::End();
}

}  // namespace

const std::vector<std::pair<std::string, std::string>>& shortcuts() {
  static const std::vector<std::pair<std::string, std::string>> s = {
      {"Ctrl+Z", "undo"},
      {"Ctrl+Shift+Z", "redo"},
      {"Ctrl+S", "save the session"},
      {"Ctrl+O", "open a scan"},
      {"PageUp / PageDown", "previous / next stage"},
      {"1 2 3 4", "iso, top, front, side view"},
      {"F", "fit the view"},
      {"C", "cutaway on / off"},
      {"D", "dimensions on / off"},
      {"P", "plan view on / off"},
      {"  drag", "plan: a corner, a wall or an opening (Alt: no snapping)"},
      {"  W, two clicks", "plan: draw a wall; the room is cut along it"},
      {"  I / O / Shift+O", "plan: insert a corner / add a door / a window here"},
      {"  Delete", "plan: delete the corner, wall or opening here"},
      {"  right click", "plan: a menu of these; an opening's sizes"},
      {"F1", "this help"},
      {"Esc", "quit"}};
  return s;
}

// What the viewport's colours mean, at the bottom of the viewport between the
// two columns: the height scale, the normal axes, the walls no scan saw.
void legend_window(const EditorState& s, const PanelModel& m, bool plan, int width, int height) {
  const bool heights = s.colour == ColourMode::kHeight && m.height_lo <= m.height_hi && !plan;
  const bool normals = s.colour == ColourMode::kNormal && !plan;
  bool gaps = false;
  if (m.has_shell && s.stage >= Pipeline::stage_index("shell"))
    for (const auto& w : m.wall_lengths) gaps = gaps || w.kind == EdgeKind::kGap;
  const bool evidence = plan && m.plan.valid && !m.plan.evidence.empty();
  if (!heights && !normals && !gaps && !evidence) return;
  // Between the two columns, as wide as the gap between them allows.
  const float left = kGap + kLeftWidth + kGap, right = float(width) - kRightWidth - 2 * kGap;
  const float room = std::max(right - left, 120.0f);
  ImGui::SetNextWindowPos(ImVec2((left + right) / 2, float(height) - kGap), ImGuiCond_Always,
                          ImVec2(0.5f, 1.0f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(room, float(height) / 3));
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("Legend", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + room - 2 * ImGui::GetStyle().WindowPadding.x);
  if (heights) {
    ImGui::Text("height %s:", m.height_above_floor ? "above the floor" : "(y)");
    ImGui::Text("%.2f m", double(m.height_lo));
    ImGui::SameLine();
    // The scale as the points are coloured (colours.h), drawn in 24 steps.
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const float w = std::clamp(room - 200, 40.0f, 200.0f), h = ImGui::GetTextLineHeight();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    for (int i = 0; i < 24; ++i) {
      const Rgb c = height_colour((float(i) + 0.5f) / 24);
      dl->AddRectFilled(ImVec2(at.x + w * float(i) / 24, at.y),
                        ImVec2(at.x + w * float(i + 1) / 24, at.y + h),
                        IM_COL32(c[0], c[1], c[2], 255));
    }
    ImGui::Dummy(ImVec2(w, h));
    ImGui::SameLine();
    ImGui::Text("%.2f m", double(m.height_hi));
  }
  if (normals) {
    ImGui::TextWrapped("normal: red = x, green = y (up), blue = z, each -1 dark to +1 bright");
  }
  if (evidence) {
    for (const auto& [c, what] :
         {std::pair{kPlanSeenHigh, "wall seen above 1.8 m"},
          std::pair{kPlanSeenLow, "seen lower only"}, std::pair{kPlanFloor, "floor seen"}}) {
      ImGui::ColorButton(what, rgb(c), ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
      ImGui::SameLine();
      ImGui::TextUnformatted(what);
      ImGui::SameLine();
    }
    ImGui::NewLine();
  }
  if (gaps) {
    const Rgb c = kGapColour;
    ImGui::ColorButton("##gap", rgb(c), ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
    ImGui::SameLine();
    ImGui::TextWrapped("gap-N: a wall the scan never saw, drawn across an unseen side");
  }
  ImGui::PopTextWrapPos();
  ImGui::End();
}

UiRequests draw_editor_panels(const EditorState& s, const PanelModel& m, PanelState& f, int width,
                              int height, bool can_undo, bool can_redo) {
  UiRequests r;
  f.hovered.clear();
  pipeline_panel(s, m, f, r, can_undo, can_redo);
  params_window(s, f, r, height);
  segments_window(s, m, f, r, width, height);
  objects_window(s, m, f, r, width, height);
  stats_window(m, f, r, width, height);
  legend_window(s, m, f.plan, width, height);
  open_window(f, r);
  help_window(f);
  session_dialogs(f, r);
  return r;
}

}  // namespace holo::panels
