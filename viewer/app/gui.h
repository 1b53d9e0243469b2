// `holorecon [SCAN] [--script FILE] [--offscreen] [--size WxH]`: the editor in
// a GLFW window, or (--offscreen) the same editor drawn through OSMesa with no
// display, for scripts and golden images of the whole UI.
#pragma once

#include <string>

namespace holo::view {

struct GuiOptions {
  std::string scan, script, size = "1280x800";
  bool offscreen = false;
};

// Returns the process exit status (4: no display; the message names the headless commands).
int run_gui(const GuiOptions& o);

}  // namespace holo::view
