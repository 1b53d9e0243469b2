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
      "their distance\n(the plan snaps to corners and walls; the length stays on the line "
      "until M).\nNumbers: right click a plan wall to type its length or a move out, a corner "
      "to type its x and z;\nCtrl+click a slider to type its value, Shift+drag it for fine "
      "steps.");
  for (const Shortcut& k : shortcuts()) ImGui::Text("%-16s %s", keys_text(k).c_str(), k.what);
  ImGui::End();
}

}  // namespace holo::panels
