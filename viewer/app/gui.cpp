#include "gui.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <backends/imgui_impl_glfw.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "editor/script.h"
#include "editor_app.h"
#include "error.h"
#include "import/import.h"
#include "input_queue.h"
#include "io/atomic_file.h"
#include "io/read_file.h"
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

// The panels' rectangles and the window's size, as JSON.
void write_panel_rects(const EditorApp& app, const std::string& path) {
  nlohmann::json panels = nlohmann::json::array();
  for (const auto& r : app.panel_rects())
    panels.push_back({{"title", r.title}, {"x", r.x}, {"y", r.y}, {"w", r.w}, {"h", r.h}});
  const nlohmann::json j = {{"width", app.width()}, {"height", app.height()}, {"panels", panels}};
  write_file_atomic(path, j.dump(2) + "\n");
}

// What scripts ask of the app, whichever host draws it.
panels::ScriptHost app_script_host(EditorApp& app) {
  panels::ScriptHost host;
  host.screenshot = [&app](const std::string& path) { write_png(path, app.read_window()); };
  host.open = [&app](const std::string& path) { app.request_open(path); };
  host.panel_rects = [&app](const std::string& path) { write_panel_rects(app, path); };
  host.plan_geometry = [&app](const std::string& path) { app.write_plan_geometry(path); };
  host.plan = [&app](bool on) {
    if (app.plan() != on) app.toggle_plan();
  };
  return host;
}

int run_offscreen(const GuiOptions& o, int w, int h) {
  auto ctx = create_offscreen_context(w, h);
  EditorApp app(w, h);
  if (!o.scan.empty()) app.open(o.scan);
  const auto lines = load_script(o.script);
  panels::ScriptHost host = app_script_host(app);
  host.frame = [&] { settle(app); };
  host.pump = [&] { app.frame(1.0 / 60); };
  // The app draws into its own framebuffer: the context's stays as it is.
  host.resize = [&](int width, int height) { app.resize(width, height); };
  for (const auto& l : lines)
    if (!panels::run_script_line(app.editor(), l, host, o.script)) break;
  settle(app);
  return 0;
}

Key translate(int glfw_key) {
  switch (glfw_key) {
    case GLFW_KEY_Z:
      return Key::kZ;
    case GLFW_KEY_S:
      return Key::kS;
    case GLFW_KEY_O:
      return Key::kO;
    case GLFW_KEY_1:
      return Key::k1;
    case GLFW_KEY_2:
      return Key::k2;
    case GLFW_KEY_3:
      return Key::k3;
    case GLFW_KEY_4:
      return Key::k4;
    case GLFW_KEY_F:
      return Key::kF;
    case GLFW_KEY_C:
      return Key::kC;
    case GLFW_KEY_D:
      return Key::kD;
    case GLFW_KEY_P:
      return Key::kP;
    case GLFW_KEY_M:
      return Key::kM;
    case GLFW_KEY_PAGE_UP:
      return Key::kPageUp;
    case GLFW_KEY_PAGE_DOWN:
      return Key::kPageDown;
    case GLFW_KEY_F1:
      return Key::kF1;
    case GLFW_KEY_ESCAPE:
      return Key::kEscape;
    case GLFW_KEY_W:
      return Key::kW;
    case GLFW_KEY_I:
      return Key::kI;
    case GLFW_KEY_INSERT:
      return Key::kInsert;
    case GLFW_KEY_DELETE:
    case GLFW_KEY_BACKSPACE:
      return Key::kDelete;
    default:
      return Key::kOther;
  }
}

// What the window's callbacks share, reached through the window's user pointer.
struct WindowHost {
  EditorApp& app;
  bool down[2] = {false, false};
  double x = 0, y = 0, press_x = 0, press_y = 0;
  bool moved = false;
  bool dragging_corner = false;  // a plan-view corner follows the mouse
  // Draw only when something changed: input (a few frames, for ImGui's hover
  // and focus), news from the worker, or a script line.
  int pending = 3;
  InputQueue keys;  // keys and characters, handed to ImGui a frame's worth at a time
};

WindowHost& host_of(GLFWwindow* w) {
  return *static_cast<WindowHost*>(glfwGetWindowUserPointer(w));
}

// Alt held: a plan-view corner or wall goes where the mouse is, unsnapped.
bool alt_held(GLFWwindow* w) {
  return glfwGetKey(w, GLFW_KEY_LEFT_ALT) == GLFW_PRESS ||
         glfwGetKey(w, GLFW_KEY_RIGHT_ALT) == GLFW_PRESS;
}

void on_cursor(GLFWwindow* w, double x, double y) {
  WindowHost& h = host_of(w);
  if (h.dragging_corner || !ImGui::GetIO().WantCaptureMouse)
    h.app.move_to(int(x), int(y), alt_held(w));  // a drag in the plan, or what is under the mouse
  else
    h.app.mouse_over_panel();  // a key then acts on nothing of the plan beneath it
  if (!h.dragging_corner && !ImGui::GetIO().WantCaptureMouse)
    for (int b = 0; b < 2; ++b)
      if (h.down[b]) h.app.drag(b, float(x - h.x), float(y - h.y));
  if (std::abs(x - h.press_x) + std::abs(y - h.press_y) > 3) h.moved = true;
  h.pending = 3;
  h.x = x;
  h.y = y;
}

void on_button(GLFWwindow* w, int button, int action, int mods) {
  WindowHost& h = host_of(w);
  h.pending = 3;
  if (button > 1) return;
  if (action == GLFW_PRESS) {
    InputEvent click;
    click.kind = InputEvent::Kind::kClick;
    h.keys.push(click);
    if (ImGui::GetIO().WantCaptureMouse) return;
    // Shift+click measures, on a wall too: no drag starts.
    if (button == 0 && !(mods & GLFW_MOD_SHIFT) && h.app.press(int(h.x), int(h.y))) {
      h.dragging_corner = true;
      return;
    }
    h.down[button] = true;
    h.press_x = h.x;
    h.press_y = h.y;
    h.moved = false;
  } else {
    if (button == 0 && h.dragging_corner) {
      h.app.release(int(h.x), int(h.y), alt_held(w));
      h.dragging_corner = false;
      return;
    }
    if (h.down[button] && !h.moved && button == 0)
      h.app.click(int(h.x), int(h.y), (mods & GLFW_MOD_SHIFT) != 0, alt_held(w));
    if (h.down[button] && !h.moved && button == 1) h.app.context_menu(int(h.x), int(h.y));
    h.down[button] = false;
  }
}

void on_scroll(GLFWwindow* w, double, double dy) {
  WindowHost& h = host_of(w);
  h.pending = 3;
  if (!ImGui::GetIO().WantCaptureMouse) h.app.scroll(float(dy), int(h.x), int(h.y));
}

void on_key(GLFWwindow* w, int key, int scancode, int action, int mods) {
  WindowHost& h = host_of(w);
  h.pending = 3;
  InputEvent e;
  e.key = key, e.scancode = scancode, e.mods = mods;
  e.action = action == GLFW_PRESS     ? InputEvent::Action::kPress
             : action == GLFW_RELEASE ? InputEvent::Action::kRelease
                                      : InputEvent::Action::kRepeat;
  e.printable = key >= GLFW_KEY_SPACE && key <= GLFW_KEY_GRAVE_ACCENT &&
                !(mods & (GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER));
  e.modifier = (key >= GLFW_KEY_LEFT_SHIFT && key <= GLFW_KEY_RIGHT_SUPER);
  h.keys.push(e);
}

void on_char(GLFWwindow* w, unsigned codepoint) {
  WindowHost& h = host_of(w);
  h.pending = 3;
  InputEvent e;
  e.kind = InputEvent::Kind::kChar;
  e.codepoint = codepoint;
  h.keys.push(e);
}

// One frame's keys to ImGui (through its GLFW backend) and to the shortcuts.
void hand_over_keys(GLFWwindow* w, WindowHost& h) {
  h.keys.drain([&](const InputEvent& e) {
    if (e.kind == InputEvent::Kind::kChar) return ImGui_ImplGlfw_CharCallback(w, e.codepoint);
    const int action = e.action == InputEvent::Action::kPress     ? GLFW_PRESS
                       : e.action == InputEvent::Action::kRelease ? GLFW_RELEASE
                                                                  : GLFW_REPEAT;
    ImGui_ImplGlfw_KeyCallback(w, e.key, e.scancode, action, e.mods);
    ImGuiIO& io = ImGui::GetIO();
    // A repeat is a new press to ImGui 1.86: its "just pressed" is a duration of 0.
    if (action == GLFW_REPEAT && e.key >= 0 && e.key < IM_ARRAYSIZE(io.KeysDown))
      io.KeysDownDuration[e.key] = -1.0f;
    // An open popup (the plan's right-click menu, a dialog) takes the keys:
    // Escape closes it, and does not go on to quit the editor.
    if (action != GLFW_RELEASE && !io.WantCaptureKeyboard &&
        !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId))
      h.app.key(
          {translate(e.key), (e.mods & GLFW_MOD_CONTROL) != 0, (e.mods & GLFW_MOD_SHIFT) != 0});
  });
}

void on_drop(GLFWwindow* w, int n, const char** paths) {
  WindowHost& h = host_of(w);
  h.pending = 3;
  if (n <= 0) return;
  try {
    h.app.request_open(paths[0]);
  } catch (const std::exception& e) {
    h.app.set_message(e.what());
  }
}

// Our callbacks first; ImGui's backend, installed after, chains to them. Keys
// and characters go through our queue instead (hand_over_keys).
void install_callbacks(GLFWwindow* win, WindowHost& host) {
  glfwSetWindowUserPointer(win, &host);
  glfwSetCursorPosCallback(win, on_cursor);
  glfwSetMouseButtonCallback(win, on_button);
  glfwSetScrollCallback(win, on_scroll);
  glfwSetWindowRefreshCallback(win, [](GLFWwindow* w) { host_of(w).pending = 3; });
  glfwSetFramebufferSizeCallback(win, [](GLFWwindow* w, int, int) { host_of(w).pending = 3; });
  glfwSetDropCallback(win, on_drop);
  // Closing the window with unsaved edits asks first (the unsaved-edits dialog).
  glfwSetWindowCloseCallback(win, [](GLFWwindow* w) {
    WindowHost& h = host_of(w);
    h.app.request_quit();
    if (!h.app.quit_requested()) glfwSetWindowShouldClose(w, GLFW_FALSE);
    h.pending = 3;
  });
  ImGui_ImplGlfw_InitForOpenGL(win, true);
  glfwSetKeyCallback(win, on_key);
  glfwSetCharCallback(win, on_char);
}

// A GL 3.3 core window with the functions loaded, or null (said why on stderr).
GLFWwindow* open_window(int w, int h) {
  if (!glfwInit()) {
    std::fprintf(
        stderr,
        "holorecon: no display (GLFW could not start): use `holorecon run SCAN --out DIR`, "
        "`holorecon snapshot SCAN --out FILE.png`, `holorecon SCAN --offscreen --script FILE`, "
        "or run the editor under `xvfb-run`\n");
    return nullptr;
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
    return nullptr;
  }
  glfwMakeContextCurrent(win);
  glfwSwapInterval(1);
  const std::string missing =
      gl::load([](const char* n) { return reinterpret_cast<void*>(glfwGetProcAddress(n)); });
  if (!missing.empty()) {
    std::fprintf(stderr, "holorecon: OpenGL functions missing: %s\n", missing.c_str());
    glfwDestroyWindow(win);
    glfwTerminate();
    return nullptr;
  }
  return win;
}

// What scripts ask of the window: frames drawn (after the pipeline, or not
// waiting for it), and a resize through the window system, as a user's: the
// framebuffer follows when the server says so (a second at most, then it
// goes on as it is).
panels::ScriptHost window_script_host(GLFWwindow* win, EditorApp& app,
                                      const std::function<void()>& draw) {
  panels::ScriptHost script = app_script_host(app);
  script.frame = [&app, draw] {
    app.editor().worker().wait_idle();
    for (int i = 0; i < 3; ++i) {
      glfwPollEvents();
      draw();
    }
  };
  script.pump = [draw] {
    glfwPollEvents();
    draw();
  };
  script.resize = [win](int width, int height) {
    glfwSetWindowSize(win, width, height);
    for (int i = 0; i < 40; ++i) {
      int fw = 0, fh = 0;
      glfwGetFramebufferSize(win, &fw, &fh);
      if (fw == width && fh == height) break;
      glfwWaitEventsTimeout(0.025);
    }
  };
  return script;
}

// The event loop: script lines one per frame, then input until the window closes.
int event_loop(GLFWwindow* win, WindowHost& host, const GuiOptions& o) {
  EditorApp& app = host.app;
  const auto lines = load_script(o.script);
  size_t next = 0;
  std::string title;
  const std::function<void()> draw = [&] {
    if (app.title() != title) {
      title = app.title();
      glfwSetWindowTitle(win, title.c_str());
    }
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(win, &fw, &fh);
    app.resize(fw, fh);
    hand_over_keys(win, host);
    ImGui_ImplGlfw_NewFrame();
    if (app.frame(1.0 / 60)) host.pending = std::max(host.pending, 3);
    app.present(fw, fh);
    glfwSwapBuffers(win);
  };
  const panels::ScriptHost script = window_script_host(win, app, draw);
  uint64_t drawn_generation = ~0ull;
  while (!glfwWindowShouldClose(win) && !app.quit_requested()) {
    // Idle: sleep until input or until the worker has news; busy: keep drawing progress.
    const bool busy = app.editor().worker().busy();
    // A picture behind the pipeline (its last stage ended while the worker
    // still held it) is drawn again soon, not at the next mouse move.
    const bool stale = app.stale();
    // Busy: the progress bars move 20 times a second; a finished stage
    // (the worker's empty event) and input wake the loop at once.
    // Frames still owed (input just came, a dialog is opening) are drawn at
    // once, not a wait's timeout apart.
    if (next < lines.size() || !host.keys.empty() || host.pending > 0)
      glfwPollEvents();
    else
      glfwWaitEventsTimeout(busy ? 0.05 : stale ? 0.03 : 0.25);
    const uint64_t gen = app.editor().worker().generation();
    if (host.pending > 0 || busy || stale || gen != drawn_generation || next < lines.size() ||
        !host.keys.empty()) {
      draw();
      drawn_generation = gen;
      if (host.pending > 0) --host.pending;
    }
    if (next < lines.size()) {
      try {
        if (!panels::run_script_line(app.editor(), lines[next++], script, o.script)) break;
      } catch (const Error& e) {
        std::fprintf(stderr, "holorecon: %s\n", e.what());
        return 2;
      }
    }
  }
  return 0;
}

int run_window(const GuiOptions& o, int w, int h) {
  GLFWwindow* win = open_window(w, h);
  if (!win) return kNoDisplay;
  int status = 0;
  {
    EditorApp app(w, h);
    WindowHost host{app};
    install_callbacks(win, host);
    // The worker's news wakes the event loop (glfwPostEmptyEvent may be
    // called from any thread); the app, and its worker, end before the window.
    app.editor().worker().set_notify([] { glfwPostEmptyEvent(); });
    if (!o.scan.empty()) app.open(o.scan);
    status = event_loop(win, host, o);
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
