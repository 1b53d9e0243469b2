#include "editor_app.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <backends/imgui_impl_opengl3.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "editor/state_dir.h"
#include "error.h"
#include "export/pipeline_exports.h"
#include "ids.h"
#include "io/atomic_file.h"
#include "render/gl_api.h"
#include "render/png_io.h"
#include "render/snapshot.h"
#include "scene/scene_builder.h"

namespace holo::view {

using namespace holo::gl;

namespace {
std::filesystem::path recent_file() {
  return panels::state_dir() / "recent.txt";
}
}  // namespace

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
  // Held keys repeat at the window system's pace and after its delay (each
  // GLFW_REPEAT is a new press, gui.cpp), not ImGui's on top of it.
  io.KeyRepeatDelay = 1e9f;
  io.DisplaySize = ImVec2(float(w), float(h));
  ImGui::StyleColorsLight();
  ImGui::GetStyle().WindowRounding = 0;
  ImGui_ImplOpenGL3_Init("#version 330 core");
  std::ifstream in(recent_file());
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) flags_.recent.push_back(line);
}

EditorApp::~EditorApp() {
  ImGui::SetCurrentContext(imgui_);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(imgui_);
  renderer_.reset();
  target_.reset();
}

void EditorApp::open(const std::string& path) {
  if (path.ends_with(".holorecon.json")) {
    const auto warnings = editor_.open_session(path);
    flags_.message = warnings.empty() ? "opened " + editor_.session_path() : warnings[0];
  } else {
    editor_.open_scan(path);
    flags_.message.clear();  // an earlier file's news is not this one's
    flags_.recovery = editor_.recovery_path();
  }
  sync_session_field();
  flags_.pending.clear();
  // Into Recent once the scan has been read (a file that fails to import
  // stays out: see note_import).
  recent_candidate_ = path;
  measure_.clear();
  camera_fitted_ = false;
  scene_ready_ = false;
  shown_stage_ = -1;
}

std::string EditorApp::title() const {
  const std::string& session = editor_.session_path();
  const std::string& scan = editor_.state().scan_path;
  std::string name = !session.empty() ? std::filesystem::path(session).filename().string()
                     : !scan.empty()
                         ? std::filesystem::path(scan).filename().string() + " (unsaved session)"
                         : "";
  std::string t = "holorecon";
  if (!name.empty()) t += " - " + name;
  if (editor_.unsaved()) t += " *";
  return t;
}

void EditorApp::request_quit() {
  if (editor_.unsaved())
    flags_.pending = "quit";
  else
    quit_ = true;
}

void EditorApp::request_open(const std::string& path) {
  if (editor_.unsaved())
    flags_.pending = path;
  else
    open(path);
}

// What the session dialogs answered.
void EditorApp::answer_dialogs(const panels::UiRequests& r) {
  if (r.recover == panels::UiRequests::kYes) {
    const auto warnings = editor_.recover();
    flags_.message = warnings.empty() ? "recovered the unsaved edits" : warnings[0];
  } else if (r.recover == panels::UiRequests::kNo) {
    editor_.discard_recovery();
  }
  if (r.unsaved == panels::UiRequests::kNone) return;
  const std::string next = flags_.pending;
  flags_.pending.clear();
  if (r.unsaved == panels::UiRequests::kCancel) return;
  if (r.unsaved == panels::UiRequests::kYes) save_session();
  if (r.unsaved == panels::UiRequests::kNo) editor_.discard_recovery();
  if (next == "quit")
    quit_ = true;
  else
    open(next);
}

// The Save field follows the open session, or names one beside a scan opened
// without: whichever way it was opened (panels, keys, scripts), Save never
// writes into another scan's session. A name typed there (Save As) stays
// until another file is opened.
void EditorApp::sync_session_field() {
  const std::string& scan = editor_.state().scan_path;
  const std::string& session = editor_.session_path();
  if (scan == field_scan_ && session == field_session_) return;
  field_scan_ = scan;
  field_session_ = session;
  if (!session.empty()) {
    flags_.session_path = session;
  } else if (!scan.empty()) {
    const std::filesystem::path p(scan);
    flags_.session_path = (p.parent_path() / p.stem()).string() + ".holorecon.json";
  }
}

void EditorApp::remember_recent(const std::string& path) {
  // Recent files: newest first, eight at most, kept between sessions.
  const std::string abs = std::filesystem::absolute(path).lexically_normal().string();
  flags_.recent.erase(std::remove(flags_.recent.begin(), flags_.recent.end(), abs),
                      flags_.recent.end());
  flags_.recent.insert(flags_.recent.begin(), abs);
  if (flags_.recent.size() > 8) flags_.recent.resize(8);
  try {
    std::string text;
    for (const auto& r : flags_.recent) text += r + "\n";
    std::filesystem::create_directories(recent_file().parent_path());
    write_file_atomic(recent_file().string(), text);
  } catch (const std::exception&) {
    // Not being able to remember recent files must not stop opening one.
  }
}

void EditorApp::resize(int w, int h) {
  width_ = std::max(w, 16);
  height_ = std::max(h, 16);
}

// How long a run may leave the view empty before the UI asks for a turn.
constexpr std::chrono::milliseconds kTurnAfter{250};

void EditorApp::rebuild_scene() {
  const panels::EditorState& s = editor_.state();
  // Only when the pipeline is not mid-stage: the UI never waits for it.
  std::optional<Scene> built;  // shown once the pipeline is let go (uploading holds no lock)
  const bool got = editor_.worker().try_with([&](const Pipeline& p) {
    // The latest stage done up to the selected one (-1: none).
    const int stage = std::min(s.stage, p.valid_count() - 1);
    // The picture and the panels stay as they are (stale: looked at again next frame).
    if (stage >= 0 && keep_picture(stage, s.stage)) return;
    // What this picture shows (taken first: a stage ending now is news for the next frame).
    seen_generation_ = editor_.worker().generation();
    seen_state_ = s;
    model_ = panels::build_panel_model(p, editor_.worker().status());
    underlay_stale_ = true;
    model_.unmatched = panels::unmatched_decisions(p, s.decisions);
    if (p.valid_count() == 0) {
      // Nothing run yet, or the import failed: no model of an earlier scan
      // stays on screen under this one's name.
      renderer_->set_scene(Scene{});
      scene_ready_ = true;
      shown_stage_ = -1;
      return;
    }
    shown_stage_ = stage;
    SceneOptions so;
    so.stage = Pipeline::stage_id(stage);
    so.hidden = s.hidden;
    so.flat = s.flat;
    so.wireframe = s.wireframe;
    so.point_size = s.point_size;
    so.colour = s.colour;
    so.grid = !plan_;  // the plan has its scale bar; the scan frame's grid would lie askew
    built = build_scene(p, so);
  });
  if (built) show_scene(std::move(*built));
  // Nothing of this scan on screen yet while its run goes on: the worker
  // hands over the pipeline after its next stage (the import shows, not an
  // empty view until the final model). Not in a run's first quarter second:
  // a short open shows its final model as soon without it (a turn costs the
  // run the time the picture takes to build: 60 ms at 300k triangles).
  const auto now = std::chrono::steady_clock::now();
  if (shown_stage_ >= 0 || !editor_.worker().busy())
    empty_since_.reset();
  else if (!empty_since_)
    empty_since_ = now;
  if (!got && empty_since_ && now - *empty_since_ > kTurnAfter) editor_.worker().want_turn();
  if (!editor_.worker().busy()) model_.stages = editor_.worker().status();
}

void EditorApp::show_scene(Scene scene) {
  const panels::EditorState& s = editor_.state();
  if (!s.solo.empty()) {
    std::vector<DrawItem> keep;
    for (auto& it : scene.items)
      if (it.segment.empty() || it.segment == s.solo) keep.push_back(std::move(it));
    scene.items = std::move(keep);
  }
  if (!camera_fitted_ || last_view_ != shown_view()) {
    set_camera_preset();
    camera_.fit(scene.bounds, float(width_) / float(height_));
    camera_fitted_ = true;
    last_view_ = shown_view();
  }
  add_measure_overlay(scene);
  model_.height_lo = scene.height_lo;
  model_.height_hi = scene.height_hi;
  model_.height_above_floor = scene.has_floor;
  renderer_->set_scene(std::move(scene));
  scene_ready_ = true;
}

// While the worker reruns the stages up to the one on screen (a slider
// moved), that stage's picture stays, older but whole, instead of stepping
// through the earlier stages' pictures: each would be built and uploaded in
// vain, holding the pipeline from the worker, and the view would flicker. A
// rerun longer than half a second shows what is done meanwhile.
bool EditorApp::keep_picture(int can_show, int selected) {
  if (can_show >= selected || shown_stage_ != selected || !scene_ready_ ||
      !editor_.worker().busy()) {
    kept_since_.reset();
    return false;
  }
  const auto now = std::chrono::steady_clock::now();
  if (!kept_since_) kept_since_ = now;
  return now - *kept_since_ < std::chrono::milliseconds(500);
}

// The open scan's import, once it ended: a good one goes into Recent.
void EditorApp::note_import(const std::vector<panels::StageStatus>& stages) {
  if (recent_candidate_.empty() || stages.empty()) return;
  if (stages[0].state == panels::StageStatus::State::kDone) {
    remember_recent(recent_candidate_);
    recent_candidate_.clear();
  } else if (stages[0].state == panels::StageStatus::State::kFailed) {
    // The view is empty (rebuild_scene); the status line says why.
    flags_.message = "could not open " + editor_.state().scan_path + ": " + stages[0].message;
    recent_candidate_.clear();
  }
}

bool EditorApp::stale() const {
  return !scene_ready_ || seen_generation_ != editor_.worker().generation() ||
         !(seen_state_ == editor_.state());
}

bool EditorApp::frame(double dt) {
  const auto t0 = std::chrono::steady_clock::now();
  ImGui::SetCurrentContext(imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(width_), float(height_));
  io.DeltaTime = float(dt > 0 ? dt : 1.0 / 60);
  // A view preset turns the camera at once, over the scene on screen, even
  // while a long stage holds the pipeline (the rebuild below must wait for it).
  if (scene_ready_ && camera_fitted_ && last_view_ != shown_view() &&
      renderer_->scene().bounds.valid()) {
    set_camera_preset();
    camera_.fit(renderer_->scene().bounds, float(width_) / float(height_));
    last_view_ = shown_view();
  }
  sync_session_field();
  if (stale()) rebuild_scene();
  if (editor_.worker().busy()) model_.stages = editor_.worker().status();
  note_import(model_.stages);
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
  point_at_view();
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
  return true;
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

namespace {
// Where a point of the scene (scan frame) is drawn, in pixels from the top left.
std::optional<ImVec2> on_screen(const ViewState& v, const Vec3d& p) {
  const auto px = to_pixels(v, p);
  if (!px) return std::nullopt;
  return ImVec2(float(px->x()), float(px->y()));
}
}  // namespace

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
  if (renderer_->scene().bounds.valid())
    camera_.fit(renderer_->scene().bounds, float(width_) / float(height_));
  scene_ready_ = false;
}

std::vector<std::array<float, 2>> EditorApp::plan_corners() const {
  std::vector<std::array<float, 2>> out;
  for (const V2& q : model_.plan.outline) out.push_back(plan_view_.on_screen(q));
  return out;
}

void EditorApp::write_plan_geometry(const std::string& path) const {
  if (!plan_) throw Error("plan-geometry: the plan view is not on (plan on)");
  write_file_atomic(path, plan_view_.geometry().dump(1) + "\n");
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
}

// The dimensions overlay: each wall's label and length where the wall's
// middle is on screen, and the room's figures at the top of the view; drawn
// under the panels (ImGui's background list), in the window's screenshots.
void EditorApp::draw_dimensions(const ViewState& v) const {
  if (!model_.has_shell) return;
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  auto label = [&](const std::string& text, float x, float y) {
    const ImVec2 size = ImGui::CalcTextSize(text.c_str());
    const ImVec2 p0(x - size.x / 2 - 4, y - size.y / 2 - 2),
        p1(x + size.x / 2 + 4, y + size.y / 2 + 2);
    dl->AddRectFilled(p0, p1, IM_COL32(255, 255, 255, 225), 3);
    dl->AddRect(p0, p1, IM_COL32(70, 70, 70, 255), 3);
    dl->AddText(ImVec2(p0.x + 4, p0.y + 2), IM_COL32(20, 20, 20, 255), text.c_str());
  };
  char buf[160];
  for (const auto& w : model_.wall_spans) {
    const auto at = on_screen(v, w.middle);
    if (!at || at->x < 0 || at->y < 0 || at->x > float(width_) || at->y > float(height_)) continue;
    const float x = at->x, y = at->y;
    std::snprintf(buf, sizeof buf, "%s %.2f m", w.id.c_str(), w.length);
    label(buf, x, y);
  }
  std::snprintf(buf, sizeof buf,
                "floor %.2f m2   perimeter %.2f m   ceiling %.2f m   volume %.1f m3",
                model_.floor_area, model_.perimeter, model_.ceiling_height, model_.volume);
  label(buf, float(width_) / 2, 22);
}

// The segment or object under the mouse in the view (not over a panel, no
// button held): highlighted there, and its row in the lists. Picked again
// when the mouse moves (the pick draws a few pixels only).
void EditorApp::point_at_view() {
  const ImGuiIO& io = ImGui::GetIO();
  const ImVec2 m = io.MousePos;
  const bool over_view = !io.WantCaptureMouse && !io.MouseDown[0] && !io.MouseDown[1] && m.x >= 0 &&
                         m.y >= 0 && m.x < float(width_) && m.y < float(height_);
  std::string id;
  if (over_view) {
    if (m.x == pointed_from_[0] && m.y == pointed_from_[1]) return;
    id = renderer_->pick(int(m.x), int(m.y));
    pointed_from_[0] = m.x;
    pointed_from_[1] = m.y;
  } else {
    pointed_from_[0] = pointed_from_[1] = -1;
  }
  const bool has_row = std::any_of(model_.segments.begin(), model_.segments.end(),
                                   [&](const auto& r) { return r.id == id; }) ||
                       std::any_of(model_.objects.begin(), model_.objects.end(),
                                   [&](const auto& r) { return r.id == id; });
  if (!has_row) id.clear();  // the scan itself, or nothing
  if (id == flags_.pointed) return;
  flags_.pointed = id;
  flags_.scroll_to_pointed = !id.empty();
  if (flags_.hovered.empty()) renderer_->set_highlight(id);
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
    answer_dialogs(r);
    if (!r.open_scan.empty()) request_open(r.open_scan);
    if (!r.save_session.empty()) {
      flags_.session_path = r.save_session;  // Save As
      save_session();
    }
    if (!r.open_session.empty()) request_open(r.open_session);
    if (!r.export_path.empty()) export_model(r.export_path);
    if (!r.screenshot_path.empty()) screenshot(r.screenshot_path);
    if (r.toggle_plan) toggle_plan();
    if (r.quit) request_quit();
  } catch (const std::exception& e) {
    flags_.message = e.what();
  }
}

void EditorApp::export_model(const std::string& path) {
  // Only when the pipeline is not mid-stage: the UI never waits for it.
  const bool idle = editor_.worker().try_with([&](const Pipeline& p) { export_pipeline(p, path); });
  flags_.message = idle ? "exported " + path : "export: the pipeline is still running";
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
    camera_.pan(-dx / float(height_), dy / float(height_));
}

void EditorApp::scroll(float dy) {
  camera_.zoom(dy > 0 ? 0.9f : 1.1f);
}

namespace {
std::string at_text(const Vec3& p) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f) m", double(p.x()), double(p.y()),
                double(p.z()));
  return buf;
}
}  // namespace

void EditorApp::click(int x, int y, bool shift) {
  if (shift) return measure(x, y);
  const std::string id = renderer_->pick(x, y);
  if (id_kind(id) != IdKind::kObject) {
    const auto p = renderer_->pick_point(x, y);
    std::string what = id.empty() ? "scan" : id;
    // A wall of the shell says its length (the layout's edge).
    for (const auto& [wall, kind, len] : model_.wall_lengths)
      if (wall == id) {
        char buf[64];
        std::snprintf(buf, sizeof buf, " (%.2f m long, %.2f m high)", len, model_.ceiling_height);
        what += buf;
      }
    if (!id.empty() || p) flags_.message = what + (p ? " at " + at_text(*p) : "");
    return;
  }
  Decision current = Decision::kDiscard;
  for (const auto& o : model_.objects)
    if (o.id == id) current = o.decision;
  const Decision next = current == Decision::kKeep ? Decision::kDiscard : Decision::kKeep;
  editor_.apply(panels::action::SetDecision{id, next});
  flags_.message = id + ": " + decision_name(next);
}

// Shift+click: a first point, then a second one and their distance, split
// into its part along the floor's normal (vertical) and across it.
void EditorApp::measure(int x, int y) {
  // In the plan view, on the floor: a plan's distances are across the room.
  const auto p = plan_ && model_.plan.valid
                     ? std::optional<Vec3>(
                           model_.plan.scan(plan_view_.under(float(x), float(y))).cast<float>())
                     : renderer_->pick_point(x, y);
  if (!p) {
    flags_.message = "measure: nothing drawn there";
    return;
  }
  if (measure_.size() == 2) measure_.clear();
  measure_.push_back(*p);
  scene_ready_ = false;  // the overlay changes
  if (measure_.size() == 1) {
    flags_.message = "measure from " + at_text(*p) + ": Shift+click the second point";
    return;
  }
  const Vec3 d = measure_[1] - measure_[0];
  const Scene& sc = renderer_->scene();
  const Vec3 up = sc.has_floor ? Vec3(sc.floor.normal.cast<float>()) : Vec3::UnitY();
  const float v = std::abs(d.dot(up)), h = std::sqrt(std::max(d.squaredNorm() - v * v, 0.0f));
  char buf[120];
  std::snprintf(buf, sizeof buf, "distance %.3f m (across %.3f m, vertical %.3f m)",
                double(d.norm()), double(h), double(v));
  flags_.message = buf;
}

// The measuring points and the line between them, over the scene (not framed).
void EditorApp::add_measure_overlay(Scene& scene) const {
  if (measure_.empty()) return;
  DrawItem it;
  it.kind = DrawItem::Kind::kLines;
  it.key = "measure";
  const float r = 0.05f;
  auto seg = [&](const Vec3& a, const Vec3& b) {
    it.indices.push_back(uint32_t(it.positions.size()));
    it.positions.push_back(a);
    it.indices.push_back(uint32_t(it.positions.size()));
    it.positions.push_back(b);
    it.colors.insert(it.colors.end(), 2, Rgba{220, 30, 30, 255});
  };
  for (const Vec3& p : measure_)
    for (int k = 0; k < 3; ++k) seg(p - r * Vec3::Unit(k), p + r * Vec3::Unit(k));
  if (measure_.size() == 2) seg(measure_[0], measure_[1]);
  stamp(it);
  scene.items.push_back(std::move(it));
}

// The plan view's own keys (W, I, O, Delete, Esc while drawing): true when
// the key was one of them.
bool EditorApp::plan_key(const KeyPress& k) {
  if (!plan_ || k.ctrl) return false;
  bool used = false;
  const auto e = plan_view_.key(k.key, k.shift, used);
  if (!used) return false;
  apply_plan_edit(e);
  if (!e) flags_.message = plan_view_.message();
  return true;
}

void EditorApp::key(const KeyPress& k) {
  namespace a = panels::action;
  const auto& s = editor_.state();
  try {
    if (plan_key(k)) return;
    switch (k.key) {
      case Key::kZ:
        if (k.ctrl) k.shift ? editor_.redo() : editor_.undo();
        break;
      case Key::kS:
        if (k.ctrl) save_session();
        break;
      case Key::kO:
        if (k.ctrl) {
          flags_.show_open = true;
          flags_.message = "open: type or paste the path of a scan or a session, then Enter";
        }
        break;
      case Key::k1:
      case Key::k2:
      case Key::k3:
      case Key::k4:
        editor_.apply(a::SetView{ViewPreset(int(k.key) - int(Key::k1))});
        break;
      case Key::kF:
        camera_fitted_ = false;
        scene_ready_ = false;
        break;
      case Key::kC:
        editor_.apply(a::SetCutaway{!s.cutaway, s.cutaway_height});
        break;
      case Key::kD:
        editor_.apply(a::SetDimensions{!s.dimensions});
        break;
      case Key::kP:
        toggle_plan();
        break;
      case Key::kPageUp:
        if (s.stage > 0) editor_.apply(a::SelectStage{Pipeline::stage_id(s.stage - 1)});
        break;
      case Key::kPageDown:
        if (s.stage + 1 < Pipeline::stage_count())
          editor_.apply(a::SelectStage{Pipeline::stage_id(s.stage + 1)});
        break;
      case Key::kF1:
        flags_.show_help = !flags_.show_help;
        break;
      case Key::kEscape:
        request_quit();
        break;
      default:
        break;
    }
  } catch (const std::exception& e) {
    flags_.message = e.what();
  }
}

// Where the Save field says: the open session's file, or the one beside the scan.
void EditorApp::save_session() {
  editor_.save_session(flags_.session_path);
  flags_.session_path = editor_.session_path();
  flags_.message = "saved " + editor_.session_path();
}

}  // namespace holo::view
