// The OSMesa offscreen context: llvmpipe, GL 4.5 core, into a buffer in memory.
#include <GL/osmesa.h>

#include <vector>

#include "error.h"
#include "gl_api.h"
#include "offscreen_context.h"

namespace holo::view {
namespace {

class OsmesaContext : public OffscreenContext {
 public:
  OsmesaContext(int w, int h) : w_(w), h_(h), buffer_(size_t(w) * size_t(h) * 4) {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_STENCIL_BITS,
                           8,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw Error("OSMesa: could not create a GL 3.3 core context");
    make_current();
    const std::string missing =
        gl::load([](const char* n) { return reinterpret_cast<void*>(OSMesaGetProcAddress(n)); });
    if (!missing.empty()) throw Error("OSMesa: GL functions missing: " + missing);
  }
  ~OsmesaContext() override {
    if (ctx_) OSMesaDestroyContext(ctx_);
  }
  void make_current() override {
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, w_, h_))
      throw Error("OSMesa: could not make the context current");
  }
  std::string describe() const override {
    return std::string(reinterpret_cast<const char*>(gl::glGetString(GL_VERSION))) + ", " +
           reinterpret_cast<const char*>(gl::glGetString(GL_RENDERER));
  }

 private:
  int w_, h_;
  std::vector<unsigned char> buffer_;
  OSMesaContext ctx_ = nullptr;
};

}  // namespace

std::unique_ptr<OffscreenContext> create_offscreen_context(int width, int height) {
  return std::make_unique<OsmesaContext>(width, height);
}

}  // namespace holo::view
