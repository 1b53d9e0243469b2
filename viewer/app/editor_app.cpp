#include "editor_app.h"

#include <imgui.h>

#include <backends/imgui_impl_opengl3.h>
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "error.h"
#include "export/export.h"
#include "io/atomic_file.h"
#include "render/gl_api.h"
#include "render/png_io.h"
#include "render/snapshot.h"
#include "scene/scene_builder.h"

namespace holo::view {

using namespace holo::gl;

namespace {
std::filesystem::path recent_file() {
  const char* xdg = std::getenv("XDG_STATE_HOME");
  const char* home = std::getenv("HOME");
  if (xdg && *xdg) return std::filesystem::path(xdg) / "holorecon" / "recent.txt";
  if (home && *home) return std::filesystem::path(home) / ".local/state/holorecon/recent.txt";
  return std::filesystem::temp_directory_path() / "holorecon" / "recent.txt";
}
}  // namespace

EditorApp::EditorApp(int w, int h)
    : renderer_(std::make_unique<Renderer>()), width_(w), height_(h) {
  IMGUI_CHECKVERSION();
  imgui_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // a fixed layout: goldens and scripts see the same panels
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
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (colour_) glDeleteRenderbuffers(1, &colour_);
  if (depth_) glDeleteRenderbuffers(1, &depth_);
}

void EditorApp::open(const std::string& scan) {
  editor_.open_scan(scan);
  // Recent files: newest first, eight at most, kept between sessions.
  const std::string abs = std::filesystem::absolute(scan).string();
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
  camera_fitted_ = false;
  scene_ready_ = false;
}

void EditorApp::resize(int w, int h) {
  width_ = std::max(w, 16);
  height_ = std::max(h, 16);
}

void EditorApp::ensure_target() {
  if (fbo_ && fbo_w_ == width_ && fbo_h_ == height_) return;
  if (!fbo_) {
    glGenFramebuffers(1, &fbo_);
    glGenRenderbuffers(1, &colour_);
    glGenRenderbuffers(1, &depth_);
  }
  glBindRenderbuffer(GL_RENDERBUFFER, colour_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width_, height_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw Error("editor: framebuffer incomplete");
  fbo_w_ = width_;
  fbo_h_ = height_;
}

void EditorApp::rebuild_scene() {
  const panels::EditorState& s = editor_.state();
  // Only when the pipeline is not mid-stage: the UI never waits for it.
  editor_.worker().try_with([&](const Pipeline& p) {
    model_ = panels::build_panel_model(p, editor_.worker().status());
    if (p.valid_count() == 0) return;
    SceneOptions so;
    so.stage = Pipeline::stage_id(std::min(s.stage, p.valid_count() - 1));
    so.hidden = s.hidden;
    so.flat = s.flat;
    so.wireframe = s.wireframe;
    so.point_size = s.point_size;
    so.colour = s.colour == "normal"   ? SceneOptions::Colour::kNormal
                : s.colour == "height" ? SceneOptions::Colour::kHeight
                                       : SceneOptions::Colour::kSegment;
    Scene scene = build_scene(p, so);
    if (!s.solo.empty()) {
      std::vector<DrawItem> keep;
      for (auto& it : scene.items)
        if (it.segment.empty() || it.segment == s.solo) keep.push_back(std::move(it));
      scene.items = std::move(keep);
    }
    if (!camera_fitted_ || last_view_ != s.view) {
      camera_.set_preset(parse_view(s.view));
      camera_.fit(scene.bounds, float(width_) / float(height_));
      camera_fitted_ = true;
      last_view_ = s.view;
    }
    renderer_->set_scene(std::move(scene));
    scene_ready_ = true;
    seen_generation_ = editor_.worker().generation();
    seen_state_ = s;
  });
  if (!editor_.worker().busy()) model_.stages = editor_.worker().status();
}

bool EditorApp::frame(double dt) {
  const auto t0 = std::chrono::steady_clock::now();
  ImGui::SetCurrentContext(imgui_);
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(width_), float(height_));
  io.DeltaTime = float(dt > 0 ? dt : 1.0 / 60);
  if (editor_.worker().generation() != seen_generation_ || !(editor_.state() == seen_state_) ||
      !scene_ready_)
    rebuild_scene();
  if (editor_.worker().busy()) model_.stages = editor_.worker().status();
  ensure_target();
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  ViewState v;
  v.view = camera_.view();
  v.projection = camera_.projection(float(width_) / float(height_));
  v.eye = camera_.eye();
  v.width = width_;
  v.height = height_;
  v.cutaway = editor_.state().cutaway;
  v.cutaway_height = editor_.state().cutaway_height;
  renderer_->set_view(v);
  renderer_->draw(true);  // the panels are drawn over it every frame

  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  const panels::UiRequests r = panels::draw_editor_panels(
      editor_.state(), model_, flags_, width_, height_, editor_.can_undo(), editor_.can_redo());
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  apply(r);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  longest_frame_ms_ = std::max(longest_frame_ms_, ms);
  return true;
}

void EditorApp::apply(const panels::UiRequests& r) {
  try {
    for (const auto& a : r.actions) editor_.apply(a);
    if (r.undo) editor_.undo();
    if (r.redo) editor_.redo();
    if (!r.open_scan.empty()) open(r.open_scan);
    if (!r.save_session.empty()) {
      editor_.save_session(r.save_session);
      flags_.message = "saved " + r.save_session;
    }
    if (!r.open_session.empty()) {
      const auto warnings = editor_.open_session(r.open_session);
      flags_.message = warnings.empty() ? "opened " + r.open_session : warnings[0];
      camera_fitted_ = false;
    }
    if (!r.export_path.empty()) {
      bool ok = false;
      editor_.worker().try_with([&](const Pipeline& p) {
        if (!p.done(Pipeline::stage_index("final"))) return;
        export_mesh(p.data().mesh_to_scan(p.data().final_model), r.export_path);
        ok = true;
      });
      flags_.message =
          ok ? "exported " + r.export_path : "export: the final model is not ready yet";
    }
    if (!r.screenshot_path.empty()) {
      // The viewport alone, at the window's size.
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      const Image img = renderer_->render_image();
      write_png(r.screenshot_path, img);
      flags_.message = "wrote " + r.screenshot_path;
    }
    if (r.quit) quit_ = true;
  } catch (const std::exception& e) {
    flags_.message = e.what();
  }
}

Image EditorApp::read_window() {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  std::vector<uint8_t> px(size_t(width_) * size_t(height_) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  Image img{width_, height_, std::vector<uint8_t>(px.size())};
  const size_t row = size_t(width_) * 4;
  for (int y = 0; y < height_; ++y)
    std::copy_n(px.begin() + long(size_t(height_ - 1 - y) * row), row,
                img.rgba.begin() + long(size_t(y) * row));
  for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  return img;
}

void EditorApp::present(int fbw, int fbh) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, fbw, fbh, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void EditorApp::drag(int button, float dx, float dy) {
  if (button == 0)
    camera_.orbit(-dx * 0.01f, dy * 0.01f);
  else
    camera_.pan(-dx / float(height_), dy / float(height_));
}

void EditorApp::scroll(float dy) {
  camera_.zoom(dy > 0 ? 0.9f : 1.1f);
}

void EditorApp::click(int x, int y) {
  const std::string id = renderer_->pick(x, y);
  if (id.rfind("object-", 0) != 0) {
    if (!id.empty()) flags_.message = id;
    return;
  }
  std::string current = "discard";
  for (const auto& o : model_.objects)
    if (o.id == id) current = o.decision;
  editor_.apply(
      panels::act(panels::Action::Kind::kSetDecision, id, current == "keep" ? "discard" : "keep"));
  flags_.message = id + ": " + (current == "keep" ? "discard" : "keep");
}

void EditorApp::key(int key, bool ctrl, bool shift) {
  using K = panels::Action::Kind;
  const auto& s = editor_.state();
  try {
    if (ctrl && key == 'Z') {
      shift ? editor_.redo() : editor_.undo();
    } else if (ctrl && key == 'S') {
      const std::string path =
          editor_.session_path().empty() ? "room.holorecon.json" : editor_.session_path();
      editor_.save_session(path);
      flags_.message = "saved " + path;
    } else if (ctrl && key == 'O') {
      flags_.show_open = true;
    } else if (key >= '1' && key <= '4') {
      const char* views[] = {"iso", "top", "front", "side"};
      editor_.apply(panels::act(K::kSetView, "", views[key - '1']));
    } else if (key == 'F') {
      camera_fitted_ = false;
      scene_ready_ = false;
    } else if (key == 'C') {
      editor_.apply(panels::act(K::kSetCutaway, "", "", "", s.cutaway_height, !s.cutaway));
    } else if (key == 266 /* page up */ && s.stage > 0) {
      editor_.apply(panels::act(K::kSelectStage, Pipeline::stage_id(s.stage - 1)));
    } else if (key == 267 /* page down */ && s.stage + 1 < Pipeline::stage_count()) {
      editor_.apply(panels::act(K::kSelectStage, Pipeline::stage_id(s.stage + 1)));
    } else if (key == 290 /* F1 */) {
      flags_.show_help = !flags_.show_help;
    } else if (key == 256 /* escape */) {
      quit_ = true;
    }
  } catch (const std::exception& e) {
    flags_.message = e.what();
  }
}

}  // namespace holo::view
