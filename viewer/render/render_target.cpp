#include "render_target.h"

#include <algorithm>

#include "error.h"
#include "gl_api.h"

namespace holo::view {

using namespace holo::gl;

RenderTarget::~RenderTarget() {
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (colour_) glDeleteRenderbuffers(1, &colour_);
  if (depth_) glDeleteRenderbuffers(1, &depth_);
}

void RenderTarget::bind(int w, int h) {
  if (!fbo_ || w_ != w || h_ != h) {
    if (!fbo_) {
      glGenFramebuffers(1, &fbo_);
      glGenRenderbuffers(1, &colour_);
      glGenRenderbuffers(1, &depth_);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, colour_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw Error("renderer: offscreen framebuffer incomplete");
    w_ = w;
    h_ = h;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
}

std::vector<float> RenderTarget::read_depth(int x, int y, int r) const {
  const int n = 2 * r + 1;
  std::vector<float> out(size_t(n) * size_t(n), 1.0f);
  // Clamped to the target: GL leaves pixels outside it undefined.
  const int x0 = std::max(x - r, 0), x1 = std::min(x + r, w_ - 1);
  const int y0 = std::max(y - r, 0), y1 = std::min(y + r, h_ - 1);
  if (x0 > x1 || y0 > y1) return out;
  std::vector<float> block(size_t(x1 - x0 + 1) * size_t(y1 - y0 + 1));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x0, h_ - 1 - y1, x1 - x0 + 1, y1 - y0 + 1, GL_DEPTH_COMPONENT, GL_FLOAT,
               block.data());
  for (int yy = y0; yy <= y1; ++yy)
    for (int xx = x0; xx <= x1; ++xx)
      out[size_t(yy - y + r) * size_t(n) + size_t(xx - x + r)] =
          block[size_t(y1 - yy) * size_t(x1 - x0 + 1) + size_t(xx - x0)];
  return out;
}

std::vector<uint8_t> RenderTarget::read_rgba(int x, int y, int r) const {
  const int n = 2 * r + 1;
  std::vector<uint8_t> out(size_t(n) * size_t(n) * 4, 0);
  const int x0 = std::max(x - r, 0), x1 = std::min(x + r, w_ - 1);
  const int y0 = std::max(y - r, 0), y1 = std::min(y + r, h_ - 1);
  if (x0 > x1 || y0 > y1) return out;
  const int bw = x1 - x0 + 1;
  std::vector<uint8_t> block(size_t(bw) * size_t(y1 - y0 + 1) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(x0, h_ - 1 - y1, bw, y1 - y0 + 1, GL_RGBA, GL_UNSIGNED_BYTE, block.data());
  for (int yy = y0; yy <= y1; ++yy)
    std::copy_n(block.begin() + long(size_t(y1 - yy) * size_t(bw) * 4), size_t(bw) * 4,
                out.begin() + long((size_t(yy - y + r) * size_t(n) + size_t(x0 - x + r)) * 4));
  return out;
}

std::vector<uint8_t> RenderTarget::read_rgba() const {
  std::vector<uint8_t> px(size_t(w_) * size_t(h_) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, w_, h_, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  // GL's first row is the bottom one.
  std::vector<uint8_t> flipped(px.size());
  const size_t row = size_t(w_) * 4;
  for (int y = 0; y < h_; ++y)
    std::copy_n(px.begin() + long(size_t(h_ - 1 - y) * row), row,
                flipped.begin() + long(size_t(y) * row));
  return flipped;
}

}  // namespace holo::view
