// glTF 2.0 binary through tinygltf: one node and mesh per group, one material
// per label, positions and indices in a single buffer.
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <map>
#include <sstream>

#include "error.h"
#include "export.h"

namespace holo {

std::string glb_bytes(const Mesh& m) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "holorecon";
  tinygltf::Buffer buffer;
  std::map<std::string, int> material_index;
  tinygltf::Scene scene;
  for (const auto& [g, tris] : triangles_by_group(m)) {
    // Each group gets its own vertices: the file stays simple to read back.
    std::vector<float> pos;
    std::vector<uint32_t> idx;
    std::map<uint32_t, uint32_t> remap;
    float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
    for (size_t t : tris)
      for (uint32_t v : m.triangles[t]) {
        auto [it, fresh] = remap.emplace(v, uint32_t(remap.size()));
        if (fresh)
          for (int c = 0; c < 3; ++c) {
            const float x = m.vertices[v][c];
            pos.push_back(x);
            lo[c] = std::min(lo[c], x);
            hi[c] = std::max(hi[c], x);
          }
        idx.push_back(it->second);
      }
    auto add_view = [&](const void* data, size_t bytes, int target) {
      while (buffer.data.size() % 4) buffer.data.push_back(0);
      tinygltf::BufferView view;
      view.buffer = 0;
      view.byteOffset = buffer.data.size();
      view.byteLength = bytes;
      view.target = target;
      const auto* p = static_cast<const unsigned char*>(data);
      buffer.data.insert(buffer.data.end(), p, p + bytes);
      model.bufferViews.push_back(view);
      return int(model.bufferViews.size() - 1);
    };
    tinygltf::Accessor pa;
    pa.bufferView = add_view(pos.data(), pos.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER);
    pa.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    pa.count = pos.size() / 3;
    pa.type = TINYGLTF_TYPE_VEC3;
    pa.minValues = {lo[0], lo[1], lo[2]};
    pa.maxValues = {hi[0], hi[1], hi[2]};
    model.accessors.push_back(pa);
    tinygltf::Accessor ia;
    ia.bufferView = add_view(idx.data(), idx.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    ia.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    ia.count = idx.size();
    ia.type = TINYGLTF_TYPE_SCALAR;
    model.accessors.push_back(ia);

    const std::string mat = material_of(g);
    if (!material_index.count(mat)) {
      tinygltf::Material mt;
      mt.name = mat;
      const auto c = material_colour(mat);
      mt.pbrMetallicRoughness.baseColorFactor = {c[0], c[1], c[2], 1.0};
      mt.pbrMetallicRoughness.metallicFactor = 0;
      mt.doubleSided = false;
      model.materials.push_back(mt);
      material_index[mat] = int(model.materials.size() - 1);
    }
    tinygltf::Primitive prim;
    prim.attributes["POSITION"] = int(model.accessors.size() - 2);
    prim.indices = int(model.accessors.size() - 1);
    prim.material = material_index[mat];
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh mesh;
    mesh.name = g;
    mesh.primitives.push_back(prim);
    model.meshes.push_back(mesh);
    tinygltf::Node node;
    node.name = g;
    node.mesh = int(model.meshes.size() - 1);
    model.nodes.push_back(node);
    scene.nodes.push_back(int(model.nodes.size() - 1));
  }
  model.buffers.push_back(buffer);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  std::ostringstream out;
  tinygltf::TinyGLTF gltf;
  if (!gltf.WriteGltfSceneToStream(&model, out, false, true)) throw Error("glTF export failed");
  return out.str();
}

}  // namespace holo
