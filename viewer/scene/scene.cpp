#include "scene.h"

#include "content_hash.h"

namespace holo::view {

int Scene::pick_index(const std::string& id) const {
  for (size_t i = 0; i < ids.size(); ++i)
    if (ids[i] == id) return int(i);
  return -1;
}

void stamp(DrawItem& it) {
  Fnv64 h;
  h.words(it.positions.data(), it.positions.size() * sizeof(Vec3));
  h.words(it.normals.data(), it.normals.size() * sizeof(Vec3));
  h.words(it.colors.data(), it.colors.size() * sizeof(Rgba));
  h.words(it.indices.data(), it.indices.size() * 4);
  h.words(it.edges.data(), it.edges.size() * 4);
  it.version = h.value();
}

}  // namespace holo::view
