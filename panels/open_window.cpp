// The Open window: a typed path, Recent, and a file browser.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>

#include "formats.h"
#include "panel_windows.h"

namespace holo::panels {

void open_window(PanelState& f, UiRequests& r) {
  if (!f.show_open) return;
  ImGui::SetNextWindowSize(ImVec2(420, 360), ImGuiCond_FirstUseEver);
  ImGui::Begin("Open a scan", &f.show_open);
  // A path typed (or pasted) and Enter, or a file picked below. The last
  // path is selected: typing replaces it (it was appended to), an arrow key
  // edits it.
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  ImGui::SetNextItemWidth(-60);
  const bool typed =
      ImGui::InputText("##open_path", &f.open_path,
                       ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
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

}  // namespace holo::panels
