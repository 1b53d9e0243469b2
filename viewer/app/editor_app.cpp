#include "editor_app.h"

#include "stages/layout_stage.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <backends/imgui_impl_opengl3.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "editor/script_writes.h"
#include "error.h"
#include "io/atomic_file.h"
#include "render/gl_api.h"
#include "render/png_io.h"
#include "stages/layout_stage.h"

namespace holo::view {

using namespace holo::gl;

EditorApp::EditorApp(int w, int h)
    : renderer_(std::make_unique<Renderer>()),
      width_(w),
      height_(h),
      target_(std::make_unique<RenderTarget>()) {
  IMGUI_CHECKVERSION();
  imgui_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // a fixed layout: goldens and scripts see the same panels
  files_.set_before_save([this] { keep_view(); });
  // Held keys repeat at the window system's pace and after its delay (each
  // GLFW_REPEAT is a new press, gui.cpp), not ImGui's on top of it.
  io.KeyRepeatDelay = 1e9f;
  io.DisplaySize = ImVec2(float(w), float(h));
  ImGui::StyleColorsLight();
  ImGui::GetStyle().WindowRounding = 0;
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

EditorApp::~EditorApp() {
  ImGui::SetCurrentContext(imgui_);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(imgui_);
  renderer_.reset();
  target_.reset();
}

void EditorApp::opened() {
  tools_.clear();
  camera_fitted_ = false;
  restore_view_ = editor_.state().pose.set;  // a session saved with its view
  sync_.forget();
}

// What a session is saved with: the camera and whether the plan was on.
void EditorApp::keep_view() {
  panels::CameraPose pose;
  pose.set = true;
  pose.yaw = camera_.yaw(), pose.pitch = camera_.pitch(), pose.distance = camera_.distance();
  for (int k = 0; k < 3; ++k) pose.target[k] = camera_.target()[k];
  editor_.apply(panels::action::SetCameraPose{pose, plan_});
}

// A session's view back, once its scene is there: the plan view as it was,
// the camera where it was (no fit).
void EditorApp::restore_view() {
  restore_view_ = false;
  const panels::EditorState& s = editor_.state();
  if (s.plan != plan_) toggle_plan();
  const auto& t = s.pose.target;
  camera_.set_pose(s.pose.yaw, s.pose.pitch, s.pose.distance, Vec3(t[0], t[1], t[2]));
  camera_fitted_ = true;
  last_view_ = shown_view();
}

void EditorApp::resize(int w, int h) {
  width_ = std::max(w, 16);
  height_ = std::max(h, 16);
}

void EditorApp::rebuild_scene() {
  SceneSync::Update u = sync_.rebuild(editor_, plan_, model_);
  if (u.kind == SceneSync::Update::Kind::kNothing) return;
  underlay_stale_ = true;
  if (u.kind == SceneSync::Update::Kind::kScene) return show_scene(std::move(u.scene));
  renderer_->set_scene(Scene{});
  sync_.shown();
}

void EditorApp::show_scene(Scene scene) {
  const panels::EditorState& s = editor_.state();
  if (!s.solo.empty()) {
    std::vector<DrawItem> keep;
    for (auto& it : scene.items)
      if (it.segment.empty() || it.segment == s.solo) keep.push_back(std::move(it));
    scene.items = std::move(keep);
  }
  if (restore_view_ && scene.bounds.valid()) restore_view();
  if (!camera_fitted_ || last_view_ != shown_view()) {
    set_camera_preset();
    fit_camera(scene.bounds);
    camera_fitted_ = true;
    last_view_ = shown_view();
  }
  tools_.add_measure_overlay(scene);
  model_.height_lo = scene.height_lo;
  model_.height_hi = scene.height_hi;
  model_.height_above_floor = scene.has_floor;
  renderer_->set_scene(std::move(scene));
  sync_.shown();
}

bool EditorApp::frame(double dt) {
  const auto t0 = std::chrono::steady_clock::now();
  ImGui::SetCurrentContext(imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(width_), float(height_));
  io.DeltaTime = float(dt > 0 ? dt : 1.0 / 60);
  // A view preset turns the camera at once, over the scene on screen, even
  // while a long stage holds the pipeline (the rebuild below must wait for it).
  if (sync_.ready() && camera_fitted_ && last_view_ != shown_view() &&
      renderer_->scene().bounds.valid()) {
    set_camera_preset();
    fit_camera(renderer_->scene().bounds);
    last_view_ = shown_view();
  }
  files_.sync_session_field();
  if (stale()) rebuild_scene();
  if (editor_.worker().busy()) model_.stages = editor_.worker().status(model_.stages_scan);
  files_.note_import(model_.stages, model_.stages_scan);
  judge_last_edit();
  ViewState v;
  v.view = camera_.view();
  v.projection = camera_.projection(float(width_) / float(height_));
  v.eye = camera_.eye();
  v.width = width_;
  v.height = height_;
  v.cutaway = editor_.state().cutaway || plan_;  // the plan view is cut at a height
  v.cutaway_height = editor_.state().cutaway_height;
  renderer_->set_view(v);
  if (plan_) plan_view_.update(model_.plan, v);
  tools_.point_at_view(*renderer_, model_, width_, height_);
  target_->bind(width_, height_);
  renderer_->draw_cached();  // the panels are drawn over it every frame

  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  const panels::UiRequests r = panels::draw_editor_panels(
      editor_.state(), model_, flags_, width_, height_, editor_.can_undo(), editor_.can_redo());
  if (plan_) {
    if (underlay_stale_ && !model_.plan.evidence.empty())
      underlay_.upload(evidence_image(model_.plan.evidence));
    underlay_stale_ = false;
    plan_view_.draw(ImGui::GetBackgroundDrawList(),
                    underlay_.empty() ? nullptr : (void*)(intptr_t)underlay_.id());
  }
  if (editor_.state().dimensions || plan_) draw_dimensions(v);
  tools_.draw_measurements(v);
  if (plan_) apply_plan_edit(plan_view_.draw_menu());
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  // A row under the mouse first (the next frame's picture), else what the mouse points at.
  renderer_->set_highlight(!flags_.hovered.empty() ? flags_.hovered : flags_.pointed);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  apply(r);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  longest_frame_ms_ = std::max(longest_frame_ms_, ms);
  log_news();
  return dialog_needs_frames();
}

// Which dialogs wait: a change is drawn on the next frames, not at the next
// input. A popup shows a frame or two after it is opened, more when it was
// open before (ImGui sizes it hidden first): a few frames more, whatever comes.
bool EditorApp::dialog_needs_frames() {
  std::string dialogs = flags_.replace_what + '\n' + flags_.pending + '\n' + flags_.recovery;
  dialog_frames_ = dialogs != dialogs_shown_ ? 6 : std::max(0, dialog_frames_ - 1);
  dialogs_shown_ = std::move(dialogs);
  return dialog_frames_ > 0;
}

// The status line's news, and each run that went through, go to the
// terminal: a log of the session for whoever started the editor from one
// (how long an edit took to show), and for the window tests.
void EditorApp::log_news() {
  if (flags_.message != logged_message_) {
    logged_message_ = flags_.message;
    if (!logged_message_.empty()) std::fprintf(stderr, "holorecon: %s\n", logged_message_.c_str());
  }
  const panels::RunSummary run = editor_.worker().last_run();
  if (run.run == logged_run_) return;
  logged_run_ = run.run;
  if (run.stages_run > 0 && run.last_stage >= 0)
    std::fprintf(
        stderr, "holorecon: ran %d stage(s) up to %s in %.0f ms, ready %.0f ms after the edit\n",
        run.stages_run, Pipeline::stage_id(run.last_stage).c_str(), run.compute_ms, run.ready_ms);
}

// The view preset; the plan view turns north-up so the room's dominant
// direction runs across the screen (its walls level or upright: corners
// are dragged along the mouse's axes), by the smallest turn that does.
void EditorApp::set_camera_preset() {
  camera_.set_preset(shown_view());
  if (!plan_ || model_.plan.directions.empty()) return;
  const V2 d = model_.plan.directions[0];
  const Vec3d s = model_.plan.to_scan * Vec3d(d.x(), 0, d.y());
  float best = 0;
  for (int k = 0; k < 4; ++k) {
    const float yaw = float(std::remainder(std::atan2(-s.z(), s.x()) + k * M_PI / 2, 2 * M_PI));
    if (k == 0 || std::abs(yaw) < std::abs(best)) best = yaw;
  }
  camera_.set_yaw(best);
}

void EditorApp::toggle_plan() {
  plan_ = !plan_;
  plan_view_.cancel();
  flags_.plan = plan_;
  camera_.set_orthographic(plan_);
  set_camera_preset();
  last_view_ = shown_view();
  if (renderer_->scene().bounds.valid()) fit_camera(renderer_->scene().bounds);
  sync_.invalidate();
}

std::vector<std::array<float, 2>> EditorApp::plan_corners() const {
  std::vector<std::array<float, 2>> out;
  for (const V2& q : model_.plan.outline) out.push_back(plan_view_.on_screen(q));
  return out;
}

// The walls' labels and the room's figures, clear of the panels as the
// last frame drew them.
void EditorApp::draw_dimensions(const ViewState& v) const {
  std::vector<LabelBox> panels;
  for (const PanelRect& p : panel_rects()) panels.push_back({p.x, p.y, p.x + p.w, p.y + p.h});
  tools_.draw_dimensions(v, model_, plan_, panels);
}

void EditorApp::write_plan_geometry(const std::string& path) const {
  if (!plan_) throw Error("plan-geometry: the plan view is not on (plan on)");
  nlohmann::json j = plan_view_.geometry();
  j["labels"] = nlohmann::json::array();  // the wall labels drawn, pixel boxes
  for (const ViewTools::DrawnLabel& l : tools_.drawn_labels())
    j["labels"].push_back({{"text", l.text}, {"box", {l.box.x0, l.box.y0, l.box.x1, l.box.y1}}});
  write_file_atomic(path, j.dump(1) + "\n");
}

bool EditorApp::press(int x, int y) {
  return plan_ && plan_view_.press(float(x), float(y));
}

void EditorApp::move_to(int x, int y, bool free) {
  if (plan_) plan_view_.move_to(float(x), float(y), free);
}

void EditorApp::release(int x, int y, bool free) {
  if (plan_) apply_plan_edit(plan_view_.release(float(x), float(y), free));
}

void EditorApp::mouse_over_panel() {
  plan_view_.hover(-1e4f, -1e4f);
}

void EditorApp::context_menu(int x, int y) {
  if (plan_) plan_view_.open_menu(float(x), float(y));
}

// An edit the plan view made goes through the action layer (undo, sessions,
// the worker); the status line says what it was.
void EditorApp::apply_plan_edit(const std::optional<LayoutEdit>& e) {
  if (!e) return;
  editor_.apply(panels::action::AddLayoutEdit{*e});
  flags_.message = plan_view_.message();
  judged_edit_ = editor_.state().layout_edits.size();
}

// Once the layout stage has applied the plan's last edit: if it skipped it,
// the status line says so and why ("deleted wall-2" while nothing changed).
void EditorApp::judge_last_edit() {
  if (!judged_edit_ || editor_.worker().busy()) return;
  editor_.worker().try_with([&](const Pipeline& p) {
    const LayoutOut* lay = p.find<LayoutOut>();
    if (!lay || lay->edit_results.size() != judged_edit_) return;
    if (!lay->edit_results.back().empty())
      flags_.message =
          "nothing changed: " + flags_.message + " was skipped, " + lay->edit_results.back();
    judged_edit_ = 0;
  });
  if (editor_.state().layout_edits.size() != judged_edit_)
    judged_edit_ = 0;  // undone, or more came
}

// Fits the scene into the columns the panels leave free: those docked at the
// left and right edges (the overlays at the top and bottom middle do not
// count), the whole window before the panels are laid out. The plan keeps
// room for its wall labels beside the outline, the figures above it and the
// scale bar and legend below (pixels, at the font the editor draws).
void EditorApp::fit_camera(const Box3& scene_bounds) {
  // The plan fits the room's outline (with its other rooms), not what the
  // scan saw far off (fragments, the corridor through a door) that made a
  // hall a stamp in the middle of the view.
  Box3 bounds = scene_bounds;
  std::vector<Vec3> corners;
  if (plan_ && model_.plan.valid && model_.plan.outline.size() >= 3) {
    Box3 room;
    auto add = [&](const V2& q) {
      corners.push_back(model_.plan.scan(q).cast<float>());
      room.extend(corners.back());
    };
    for (const V2& q : model_.plan.outline) add(q);
    for (const auto& other : model_.plan.other_rooms)
      for (const V2& q : other.polygon) add(q);
    room.extend(Vec3(room.min.x(), scene_bounds.min.y(), room.min.z()));
    room.extend(Vec3(room.max.x(), scene_bounds.max.y(), room.max.z()));
    bounds = room;
  }
  float x0 = 0, x1 = float(width_);
  for (const PanelRect& r : panel_rects()) {
    if (r.x < 20) x0 = std::max(x0, r.x + r.w);
    if (r.x + r.w > float(width_) - 20) x1 = std::min(x1, r.x);
  }
  if (x1 - x0 < 0.25f * float(width_)) x0 = 0, x1 = float(width_);  // panels over everything
  // Beside the room, as wide as a wall's label (at most an eighth of the space each).
  const float side = plan_ ? std::min(110.0f, (x1 - x0) / 8) : 0.0f, top = plan_ ? 40.0f : 0.0f,
              bottom = plan_ ? 110.0f : 0.0f;
  const float free[4] = {x0 + side, top, x1 - side, float(height_) - bottom};
  camera_.fit_between(bounds, float(width_), float(height_), free, corners);
}

std::vector<EditorApp::PanelRect> EditorApp::panel_rects() const {
  std::vector<PanelRect> out;
  for (const ImGuiWindow* w : imgui_->Windows)
    if (w->WasActive && !w->Hidden && !(w->Flags & ImGuiWindowFlags_ChildWindow) &&
        !(w->Flags & ImGuiWindowFlags_Tooltip) && std::string(w->Name).rfind("Debug##", 0) != 0)
      out.push_back({w->Name, w->Pos.x, w->Pos.y, w->Size.x, w->Size.y});
  return out;
}

void EditorApp::apply(const panels::UiRequests& r) {
  try {
    for (const auto& a : r.actions) editor_.apply(a);
    if (r.undo) editor_.undo();
    if (r.redo) editor_.redo();
    files_.answer_dialogs(r);
    answer_replace(r.replace);
    if (!r.open_scan.empty()) request_open(r.open_scan);
    if (!r.save_session.empty()) {
      flags_.session_path = r.save_session;  // Save As
      files_.request_save();
    }
    if (!r.open_session.empty()) request_open(r.open_session);
    if (!r.export_path.empty()) files_.request_export(files_.beside_session(r.export_path));
    const std::string shot = files_.beside_session(r.screenshot_path);
    if (!shot.empty() && !files_.must_ask("screenshot", shot)) screenshot(shot);
    if (r.toggle_plan) toggle_plan();
    if (r.quit) request_quit();
  } catch (const std::exception& e) {
    flags_.message = e.what();
  }
}

// The replace dialog's answer: the write it held goes ahead, or the file stays.
void EditorApp::answer_replace(panels::UiRequests::Answer a) {
  if (a == panels::UiRequests::kNone) return;
  const std::string what = flags_.replace_what, path = flags_.replace_path;
  flags_.replace_what.clear();
  flags_.replace_path.clear();
  if (a != panels::UiRequests::kYes) {
    flags_.message = "kept " + path + " as it was";
    return;
  }
  panels::note_script_write(path);
  if (what == "save") files_.save_session();
  if (what == "export") files_.export_model(path);
  if (what == "screenshot") screenshot(path);
}

void EditorApp::screenshot(const std::string& path) {
  // The viewport alone, at the window's size.
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  write_png(path, renderer_->render_image());
  flags_.message = "wrote " + path;
}

Image EditorApp::read_window() {
  target_->bind(width_, height_);
  Image img{width_, height_, target_->read_rgba()};
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  return img;
}

void EditorApp::present(int fbw, int fbh) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, target_->framebuffer());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, fbw, fbh, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void EditorApp::drag(int button, float dx, float dy) {
  if (button == 0 && !plan_)
    camera_.orbit(-dx * 0.01f, dy * 0.01f);
  else
    camera_.pan(dx / float(height_), dy / float(height_));  // the scene follows the mouse
}

void EditorApp::scroll(float dy, int x, int y) {
  // About the cursor, as maps zoom: what is under it stays there.
  camera_.zoom_at(dy > 0 ? 0.9f : 1.1f, 2.0f * float(x) / float(width_) - 1,
                  1 - 2.0f * float(y) / float(height_), float(width_) / float(height_));
}

void EditorApp::click(int x, int y, bool shift, bool free) {
  if (tools_.click(*renderer_, model_, plan_ ? &plan_view_ : nullptr, x, y, shift, free))
    sync_.invalidate();  // the measuring overlay changed
}

}  // namespace holo::view
