// An OpenGL 3.3+ core context with no window, for snapshots and tests. Behind
// this small interface so an EGL surfaceless context can stand beside OSMesa
// (Mesa 25.1 removes OSMesa).
#pragma once

#include <memory>
#include <string>

namespace holo::view {

class OffscreenContext {
 public:
  virtual ~OffscreenContext() = default;
  virtual void make_current() = 0;
  virtual std::string describe() const = 0;  // GL version and renderer
};

// The best available offscreen context (OSMesa today), current on return, GL
// functions loaded. Throws holo::Error saying what failed.
std::unique_ptr<OffscreenContext> create_offscreen_context(int width, int height);

}  // namespace holo::view
