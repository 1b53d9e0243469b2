// Scripted mode: commands run one per line through the same action layer the
// panels use. For GUI tests and reproducible demos. Lines:
//   stage ID | set ID VALUE | reset ID | hide ID | show ID | solo ID | unsolo
//   exclude ID | include ID | keep ID | discard ID | keep-all KIND | discard-all KIND
//   view iso|top|front|side | cutaway H | cutaway off | undo | redo | wait
//   shading flat|smooth | wireframe on|off | colour segment|normal|height | point-size N
//   dimensions on|off | plan on|off
//   save-session FILE | open-session FILE | open FILE | export FILE | screenshot FILE
//   size WxH | panel-rects FILE | plan-geometry FILE | sleep SECONDS | quit
//   move-corner X Z TO_X TO_Z | insert-corner X Z | delete-corner X Z | move-wall X Z BY
//   delete-wall X Z | add-door X Z WIDTH | add-window X Z WIDTH SILL HEAD
//   remove-opening ID | draw-wall X Z TO_X TO_Z | edit-opening X Z TO_X TO_Z WIDTH SILL HEAD
//   clear-layout-edits                          (outline edits: scan frame x, z in metres)
// '#' starts a comment. Commands that read results wait for the pipeline first.
// A line that writes a file writes it only inside the script's folder or the
// editor's working folder, and replaces an existing file only when it ends in
// --overwrite (or this editor wrote it): script_writes.h.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "editor.h"
#include "script_syntax.h"

namespace holo::panels {

// The commands the editor has a runner for: exactly script_commands()'s
// names (tested), which alone say how many words each takes.
std::vector<std::string> script_runners();

struct ScriptHost {
  // Takes a screenshot of the whole window (panels included) into a PNG.
  std::function<void(const std::string& path)> screenshot;
  // Draws a frame or more, so the UI catches up with the edits.
  std::function<void()> frame;
  // Draws one frame without waiting for the pipeline (`sleep` keeps the
  // window alive this way while a run goes on).
  std::function<void()> pump;
  // Opens a scan or a session as the Open window does (asking first when
  // there are unsaved edits); without it, `open` opens through the editor.
  std::function<void(const std::string& path)> open;
  // Resizes the window (through the window system) or the offscreen picture.
  std::function<void(int width, int height)> resize;
  // Shows the plan view (true) or the 3D view.
  std::function<void(bool on)> plan;
  // Writes where the panels are (JSON: title, x, y, w, h in pixels), for
  // layout checks and bug reports.
  std::function<void(const std::string& path)> panel_rects;
  // Writes where the plan view shows the outline (PlanView::geometry, JSON).
  std::function<void(const std::string& path)> plan_geometry;
};

// Runs one line; returns false for `quit`. Throws Error (with the line) on failure.
bool run_script_line(Editor& e, const ScriptLine& l, const ScriptHost& host,
                     const std::string& path);

}  // namespace holo::panels
