#include "scene.h"

#include <cstring>

namespace holo::view {

int Scene::pick_index(const std::string& id) const {
  for (size_t i = 0; i < ids.size(); ++i)
    if (ids[i] == id) return int(i);
  return -1;
}

void stamp(DrawItem& it) {
  // FNV-1a over 8-byte words of every array: a few ms for a million vertices.
  uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* data, size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    size_t i = 0;
    for (; i + 8 <= bytes; i += 8) {
      uint64_t w;
      std::memcpy(&w, p + i, 8);
      h = (h ^ w) * 1099511628211ull;
    }
    for (; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
    h = (h ^ bytes) * 1099511628211ull;
  };
  mix(it.positions.data(), it.positions.size() * sizeof(Vec3));
  mix(it.normals.data(), it.normals.size() * sizeof(Vec3));
  mix(it.colors.data(), it.colors.size() * sizeof(Rgba));
  mix(it.indices.data(), it.indices.size() * 4);
  mix(it.edges.data(), it.edges.size() * 4);
  it.version = h;
}

}  // namespace holo::view
