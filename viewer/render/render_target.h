// An offscreen framebuffer (colour and depth renderbuffers) of a given size,
// and reading its pixels back: what the renderer's snapshots and id pass and
// the editor's frame draw into.
#pragma once

#include <cstdint>
#include <vector>

namespace holo::view {

class RenderTarget {
 public:
  RenderTarget() = default;  // needs a current GL context when first bound
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  // Binds it, (re)made at this size first if needed. Throws holo::Error if incomplete.
  void bind(int width, int height);
  // RGBA of the bound target, top row first.
  std::vector<uint8_t> read_rgba() const;
  // The depth buffer's values (0 near .. 1 far) of the (2r+1)^2 pixels around
  // one (x, y from the top left), top row first; 1 outside the target.
  std::vector<float> read_depth(int x, int y, int r) const;
  // The same block of RGBA pixels (0 outside the target).
  std::vector<uint8_t> read_rgba(int x, int y, int r) const;
  unsigned framebuffer() const { return fbo_; }
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  unsigned fbo_ = 0, colour_ = 0, depth_ = 0;
  int w_ = 0, h_ = 0;
};

}  // namespace holo::view
