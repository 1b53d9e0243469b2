#include "editor_panels.h"

#include "panel_windows.h"
#include "session_dialogs.h"

namespace holo::panels {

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
