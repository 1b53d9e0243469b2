// The editor's ImGui panels: pipeline, parameters, segments, objects, stats,
// export and help. They draw the state and the panel model and return what the
// user asked for; they never touch GL nor change state themselves. What the
// panels remember between frames (open windows, text fields) is PanelState.
#pragma once

#include <string>
#include <vector>

#include "editor/editor.h"
#include "panel_model.h"

namespace holo::panels {

struct UiRequests {
  std::vector<Action> actions;
  bool undo = false, redo = false, fit = false, quit = false, toggle_plan = false;
  std::string open_scan, save_session, open_session, export_path, screenshot_path;
  // Answers to the session dialogs (session_dialogs.h).
  enum Answer { kNone, kYes, kNo, kCancel };
  Answer recover = kNone;  // recover the crashed session's autosave (yes) or discard it
  Answer unsaved = kNone;  // save the unsaved edits first (yes), drop them (no), cancel
  Answer replace = kNone;  // replace the existing file (yes) or keep it (cancel)
  Answer offered = kNone;  // open the session found for the scan (yes) or the scan alone (no)
};

struct PanelState {
  bool show_help = false;
  bool show_open = false;
  bool plan = false;  // the viewport shows the plan view
  std::string browse_dir = ".";
  std::string open_path;  // the Open window's path field
  std::vector<std::string> recent;
  std::string message;  // last error or notice, shown in the pipeline panel
  // The text fields of the Stats and export panel. session_path is where
  // Save writes (Save As when edited): the open session's file, else one
  // beside the scan.
  std::string export_path = "room.glb", screenshot_path = "viewport.png",
              session_path = "room.holorecon.json";
  // The session dialogs: an autosave to offer back ("" for none), and what
  // waits on unsaved edits ("" for nothing, "quit", or the file to open).
  std::string recovery, pending;
  // A session found for the scan just opened (beside it, or the last one
  // saved for its bytes), offered before the scan alone ("" for none).
  std::string offered_session;
  // A write that waits on "replace the existing file?": what it is ("save",
  // "export" or "screenshot"; "" for none) and the file.
  std::string replace_what, replace_path;
  float pipeline_bottom = 0;  // where the pipeline panel ended last frame (the column below it)
  std::string hovered;        // the segment or object whose list row the mouse is over
  // The segment or object the mouse points at in the view: its row is
  // marked, and scrolled into sight once when it changes.
  std::string pointed;
  bool scroll_to_pointed = false;
};

// Draws every panel for a window of this size (pixels) and returns the requests.
UiRequests draw_editor_panels(const EditorState& s, const PanelModel& m, PanelState& state,
                              int width, int height, bool can_undo, bool can_redo);

}  // namespace holo::panels
