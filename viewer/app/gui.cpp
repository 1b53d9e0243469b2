#include "gui.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <backends/imgui_impl_glfw.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "editor/script.h"
#include "editor_app.h"
#include "error.h"
#include "import/import.h"
#include "render/gl_api.h"
#include "render/offscreen_context.h"
#include "render/png_io.h"

namespace holo::view {
namespace {

constexpr int kNoDisplay = 4;

bool parse_size(const std::string& s, int& w, int& h) {
  char x = 0;
  std::istringstream in(s);
  return bool(in >> w >> x >> h) && x == 'x' && w >= 64 && h >= 64 && w <= 8192 && h <= 8192;
}

std::vector<panels::ScriptLine> load_script(const std::string& path) {
  if (path.empty()) return {};
  return panels::parse_script(read_file_bytes(path), path);
}

// Lets the worker finish and the UI catch up: frames until idle and drawn.
void settle(EditorApp& app) {
  app.editor().worker().wait_idle();
  for (int i = 0; i < 3; ++i) app.frame(1.0 / 60);
}

int run_offscreen(const GuiOptions& o, int w, int h) {
  auto ctx = create_offscreen_context(w, h);
  EditorApp app(w, h);
  if (!o.scan.empty()) app.open(o.scan);
  const auto lines = load_script(o.script);
  panels::ScriptHost host;
  host.frame = [&] { settle(app); };
  host.screenshot = [&](const std::string& path) { write_png(path, app.read_window()); };
  for (const auto& l : lines)
    if (!panels::run_script_line(app.editor(), l, host, o.script)) break;
  settle(app);
  return 0;
}

struct Mouse {
  bool down[3] = {false, false, false};
  double x = 0, y = 0, press_x = 0, press_y = 0;
  bool moved = false;
};

int run_window(const GuiOptions& o, int w, int h) {
  if (!glfwInit()) {
    std::fprintf(
        stderr,
        "holorecon: no display (GLFW could not start): use `holorecon run SCAN --out DIR`, "
        "`holorecon snapshot SCAN --out FILE.png`, `holorecon SCAN --offscreen --script FILE`, "
        "or run the editor under `xvfb-run`\n");
    return kNoDisplay;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* win = glfwCreateWindow(w, h, "holorecon", nullptr, nullptr);
  if (!win) {
    glfwTerminate();
    std::fprintf(stderr,
                 "holorecon: could not open an OpenGL 3.3 window; see `holorecon run` and "
                 "`holorecon snapshot`\n");
    return kNoDisplay;
  }
  glfwMakeContextCurrent(win);
  glfwSwapInterval(1);
  const std::string missing =
      gl::load([](const char* n) { return reinterpret_cast<void*>(glfwGetProcAddress(n)); });
  if (!missing.empty()) {
    std::fprintf(stderr, "holorecon: OpenGL functions missing: %s\n", missing.c_str());
    return kNoDisplay;
  }
  int status = 0;
  {
    EditorApp app(w, h);
    static EditorApp* current = nullptr;
    static Mouse mouse;
    // Draw only when something changed: input (a few frames, for ImGui's
    // hover and focus), news from the worker, or a script line.
    static int pending = 3;
    current = &app;
    // Our callbacks first; ImGui's backend chains to them.
    glfwSetCursorPosCallback(win, [](GLFWwindow*, double x, double y) {
      if (!ImGui::GetIO().WantCaptureMouse)
        for (int b = 0; b < 2; ++b)
          if (mouse.down[b]) current->drag(b, float(x - mouse.x), float(y - mouse.y));
      if (std::abs(x - mouse.press_x) + std::abs(y - mouse.press_y) > 3) mouse.moved = true;
      pending = 3;
      mouse.x = x;
      mouse.y = y;
    });
    glfwSetMouseButtonCallback(win, [](GLFWwindow*, int button, int action, int) {
      pending = 3;
      if (button > 1) return;
      if (action == GLFW_PRESS) {
        if (ImGui::GetIO().WantCaptureMouse) return;
        mouse.down[button] = true;
        mouse.press_x = mouse.x;
        mouse.press_y = mouse.y;
        mouse.moved = false;
      } else {
        if (mouse.down[button] && !mouse.moved && button == 0)
          current->click(int(mouse.x), int(mouse.y));
        mouse.down[button] = false;
      }
    });
    glfwSetScrollCallback(win, [](GLFWwindow*, double, double dy) {
      pending = 3;
      if (!ImGui::GetIO().WantCaptureMouse) current->scroll(float(dy));
    });
    glfwSetKeyCallback(win, [](GLFWwindow*, int key, int, int action, int mods) {
      pending = 3;
      if (action == GLFW_RELEASE || ImGui::GetIO().WantCaptureKeyboard) return;
      current->key(key, mods & GLFW_MOD_CONTROL, mods & GLFW_MOD_SHIFT);
    });
    glfwSetWindowRefreshCallback(win, [](GLFWwindow*) { pending = 3; });
    glfwSetFramebufferSizeCallback(win, [](GLFWwindow*, int, int) { pending = 3; });
    glfwSetDropCallback(win, [](GLFWwindow*, int n, const char** paths) {
      pending = 3;
      if (n > 0) {
        try {
          current->open(paths[0]);
        } catch (const std::exception& e) {
          current->set_message(e.what());
        }
      }
    });
    ImGui_ImplGlfw_InitForOpenGL(win, true);
    if (!o.scan.empty()) app.open(o.scan);
    const auto lines = load_script(o.script);
    size_t next = 0;
    panels::ScriptHost host;
    auto draw = [&] {
      int fw = 0, fh = 0;
      glfwGetFramebufferSize(win, &fw, &fh);
      app.resize(fw, fh);
      ImGui_ImplGlfw_NewFrame();
      app.frame(1.0 / 60);
      app.present(fw, fh);
      glfwSwapBuffers(win);
    };
    host.frame = [&] {
      app.editor().worker().wait_idle();
      for (int i = 0; i < 3; ++i) {
        glfwPollEvents();
        draw();
      }
    };
    host.screenshot = [&](const std::string& path) { write_png(path, app.read_window()); };
    uint64_t drawn_generation = ~0ull;
    while (!glfwWindowShouldClose(win) && !app.quit_requested()) {
      // Idle: sleep until input or until the worker has news; busy: keep drawing progress.
      const bool busy = app.editor().worker().busy();
      if (next < lines.size() || busy)
        glfwPollEvents();
      else
        glfwWaitEventsTimeout(0.25);
      const uint64_t gen = app.editor().worker().generation();
      if (pending > 0 || busy || gen != drawn_generation || next < lines.size()) {
        draw();
        drawn_generation = gen;
        if (pending > 0) --pending;
      }
      if (next < lines.size()) {
        try {
          if (!panels::run_script_line(app.editor(), lines[next++], host, o.script)) break;
        } catch (const Error& e) {
          std::fprintf(stderr, "holorecon: %s\n", e.what());
          status = 2;
          break;
        }
      }
    }
    ImGui_ImplGlfw_Shutdown();
  }
  glfwDestroyWindow(win);
  glfwTerminate();
  return status;
}

}  // namespace

int run_gui(const GuiOptions& o) {
  int w = 0, h = 0;
  if (!parse_size(o.size, w, h)) {
    std::fprintf(stderr, "holorecon: --size expects WxH (64..8192), got '%s'\n", o.size.c_str());
    return 1;
  }
  try {
    return o.offscreen ? run_offscreen(o, w, h) : run_window(o, w, h);
  } catch (const InputError& e) {
    std::fprintf(stderr, "holorecon: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "holorecon: %s\n", e.what());
    return 3;
  }
}

}  // namespace holo::view
