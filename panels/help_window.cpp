// The Help window: the mouse and the keys (the shortcut table, shortcuts.h).
#include <imgui.h>

#include "panel_windows.h"
#include "shortcuts.h"

namespace holo::panels {

void help_window(PanelState& f) {
  if (!f.show_help) return;
  ImGui::SetNextWindowPos(ImVec2(320, 8), ImGuiCond_FirstUseEver);
  ImGui::Begin("Help", &f.show_help, ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::TextUnformatted(
      "Mouse: left drag orbits, right drag pans, wheel zooms; a click on an object flips keep / "
      "discard,\nelsewhere it says what is there and where; Shift+click two points to measure "
      "their distance.");
  for (const Shortcut& k : shortcuts()) ImGui::Text("%-16s %s", keys_text(k).c_str(), k.what);
  ImGui::End();
}

}  // namespace holo::panels
