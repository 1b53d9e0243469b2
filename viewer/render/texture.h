// An RGBA image as a GL texture, for what ImGui draws over the viewport (the
// plan view's evidence image). Needs a current context with the functions loaded.
#pragma once

#include <cstdint>

#include "renderer.h"

namespace holo::view {

class Texture {
 public:
  Texture() = default;
  ~Texture();
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;
  // Replaces the texture's pixels (nearest filtering: a cell stays a cell).
  void upload(const Image& img);
  uint32_t id() const { return id_; }
  bool empty() const { return id_ == 0; }

 private:
  uint32_t id_ = 0;
};

}  // namespace holo::view
