// The Legend at the bottom of the viewport: what its colours mean.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "colours.h"
#include "panel_docking.h"
#include "panel_widgets.h"
#include "panel_windows.h"

namespace holo::panels {
namespace {

// The plan view's evidence colours, each swatch with its words on one line:
// an item that does not fit beside the last starts a line (wrapped, the
// last one's words went a letter a line).
void evidence_legend(const PanelModel& m, float room) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "wall seen above %.1f m", m.plan.evidence.eye_height);
  const std::string high = buf;
  const float spacing = ImGui::GetStyle().ItemSpacing.x, start = ImGui::GetCursorPosX();
  float x = start;
  for (const auto& [c, what] :
       {std::pair{kPlanSeenHigh, high.c_str()}, std::pair{kPlanSeenLow, "seen lower only"},
        std::pair{kPlanFloor, "floor seen"}}) {
    const float w = 12 + spacing + ImGui::CalcTextSize(what).x;
    if (x > start && x + w > start + room)
      x = start;  // the line after the last item's words
    else if (x > start)
      ImGui::SameLine();
    ImGui::ColorButton(what, rgb(c), ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
    ImGui::SameLine();
    ImGui::TextUnformatted(what);
    x += w + spacing;
  }
}

}  // namespace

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
  if (evidence) evidence_legend(m, room - 2 * ImGui::GetStyle().WindowPadding.x);
  if (gaps) {
    const Rgb c = kGapColour;
    ImGui::ColorButton("##gap", rgb(c), ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
    ImGui::SameLine();
    ImGui::TextWrapped("gap-N: a wall the scan never saw, drawn across an unseen side");
  }
  ImGui::PopTextWrapPos();
  ImGui::End();
}

}  // namespace holo::panels
