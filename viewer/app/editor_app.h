// The editor: the action layer (panels::Editor), the renderer and the ImGui
// panels, drawn into an offscreen framebuffer each frame. The same app runs in
// a GLFW window (window_host) or, for golden images and headless scripts, in
// an OSMesa context (its own pixels, no display).
#pragma once

#include <array>
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "app_files.h"
#include "camera.h"
#include "editor/editor.h"
#include "editor_panels.h"
#include "plan_view.h"
#include "render/renderer.h"
#include "render/texture.h"
#include "scene_sync.h"
#include "shortcuts.h"
#include "view_tools.h"

struct ImGuiContext;

namespace holo::view {

using panels::Key;
using panels::KeyPress;

// The frame loop over its parts: the files (AppFiles), the picture following
// the pipeline (SceneSync), the view's tools (ViewTools), the plan view
// (PlanView), the camera and the panels; keys through the one table
// (shortcuts.h).
class EditorApp {
 public:
  // Needs a current GL context with the functions loaded.
  EditorApp(int width, int height);
  ~EditorApp();

  panels::Editor& editor() { return editor_; }
  // Opens a scan (offering back a crashed session's autosave) or, for a
  // *.holorecon.json, a session. Throws holo::Error; a failed open is not
  // added to Recent.
  void open(const std::string& path) { files_.open(path); }
  // "holorecon - NAME" and a '*' while there are unsaved edits.
  std::string title() const { return files_.title(); }
  // Quits now, or asks first when there are unsaved edits (quit_requested then follows).
  void request_quit() { files_.request_quit(); }
  // Opens now, or asks first when there are unsaved edits.
  void request_open(const std::string& path) { files_.request_open(path); }
  void resize(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }

  // One frame: scene rebuilt if the pipeline or the state changed, the viewport
  // drawn, the panels drawn and their requests applied. Returns true when it
  // wants more frames now though no input comes: a dialog was just asked
  // for (an ImGui popup shows a frame or two after it is opened). Input comes
  // from ImGui's IO (the window host feeds it).
  bool frame(double dt);
  // The panels on screen after the last frame, by title: x, y, width, height
  // in pixels (the layout tests check that none overlaps another or leaves the window).
  struct PanelRect {
    std::string title;
    float x, y, w, h;
  };
  std::vector<PanelRect> panel_rects() const;
  // The picture lags the pipeline or the state: a stage finished (or an edit
  // came) since the scene was last built, e.g. while the worker held the
  // pipeline. The window host keeps drawing until it is not.
  bool stale() { return sync_.stale(editor_); }
  // The whole window (viewport and panels) as it was last drawn.
  Image read_window();
  // Copies the last frame to the bound (default) framebuffer of the window.
  void present(int fb_width, int fb_height);

  // The plan view (P): the room from above, orthographic, with the outline's
  // corners as handles; a corner dragged and let go is an outline edit
  // (move_corner, undoable). The camera pans and zooms like a map.
  void toggle_plan();
  bool plan() const { return plan_; }
  const Camera& camera() const { return camera_; }
  // A press on a corner, a wall or an opening starts dragging it, or places
  // a drawn wall's end: true when it did (the camera then stays); the release
  // makes the edit. `free` (Alt held): no snapping. The mouse moving over the
  // view (move_to) also says what a key or a right click would act on.
  bool press(int x, int y);
  void move_to(int x, int y, bool free = false);
  void release(int x, int y, bool free = false);
  void context_menu(int x, int y);  // a right click in the plan view
  void mouse_over_panel();          // nothing of the plan is under the mouse
  // The outline's corners on screen (pixels from the top left), as last drawn.
  std::vector<std::array<float, 2>> plan_corners() const;
  // Where the plan is on screen, for scripts and tests (PlanView::geometry).
  void write_plan_geometry(const std::string& path) const;

  // Mouse in the viewport (pixels from the top left), when ImGui does not want it.
  void drag(int button, float dx, float dy);
  void scroll(float dy, int x, int y);  // a wheel turn with the cursor at (x, y)
  // Picks: an object flips keep / discard; anything else says what and where
  // it is. With Shift, measures: two points give their distance.
  // `shift`: measure; `free` (Alt): a measured point is not snapped.
  void click(int x, int y, bool shift = false, bool free = false);
  const std::vector<ViewTools::Measurement>& measurements() const { return tools_.measurements(); }
  const std::optional<Vec3>& measuring_from() const { return tools_.measuring_from(); }
  // The segment or object the mouse points at in the view ("" for none).
  const std::string& pointed() const { return flags_.pointed; }
  void key(const KeyPress& k);
  bool quit_requested() const { return files_.quit_requested(); }
  std::string message() const { return flags_.message; }
  void set_message(const std::string& m) { flags_.message = m; }
  double longest_frame_ms() const { return longest_frame_ms_; }

 private:
  void apply(const panels::UiRequests& r);
  void rebuild_scene();
  void show_scene(Scene scene);
  void opened();  // a new file: its picture and tools start afresh
  void run_command(const panels::KeyCommand& c);
  void apply_plan_edit(const std::optional<LayoutEdit>& e);
  void set_camera_preset();
  void fit_camera(const Box3& bounds);  // into the space between the panels
  void draw_dimensions(const ViewState& v) const;
  void judge_last_edit();
  void keep_view();
  void restore_view();
  bool restore_view_ = false;  // an opened session's camera waits for its scene
  size_t judged_edit_ = 0;     // the plan edit (1-based) whose fate the status line awaits
  void screenshot(const std::string& path);
  void answer_replace(panels::UiRequests::Answer a);
  bool dialog_needs_frames();
  ViewPreset shown_view() const { return plan_ ? ViewPreset::kTop : editor_.state().view; }

  panels::Editor editor_;
  panels::PanelModel model_;
  panels::PanelState flags_;
  AppFiles files_{editor_, flags_, [this] { opened(); }};
  SceneSync sync_;
  ViewTools tools_{editor_, flags_};
  std::unique_ptr<Renderer> renderer_;
  ImGuiContext* imgui_ = nullptr;
  Camera camera_;
  bool camera_fitted_ = false;
  ViewPreset last_view_ = ViewPreset::kIso;
  int width_, height_;
  std::unique_ptr<RenderTarget> target_;
  bool plan_ = false;
  PlanView plan_view_;
  Texture underlay_;  // the plan's evidence image
  bool underlay_stale_ = true;
  std::string logged_message_;  // the status line last written to stderr
  uint64_t logged_run_ = 0;     // the worker's last run written to stderr
  void log_news();
  double longest_frame_ms_ = 0;
  std::string dialogs_shown_;  // the dialogs waiting at the last frame (frame())
  int dialog_frames_ = 0;      // frames still to draw for a dialog that changed
};

}  // namespace holo::view
