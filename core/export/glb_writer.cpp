// glTF 2.0 binary through tinygltf: one node and mesh per group, one material
// per kind, positions, flat normals and indices in a single buffer.
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include <cmath>
#include <map>
#include <sstream>

#include "error.h"
#include "export.h"

namespace holo {

namespace {

// One group's own vertices (the file stays simple to read back), their
// normals and the indices. A vertex is shared only by triangles facing the
// same way: flat shading, so a box's faces stay faces, while a wall or a
// floor keeps one vertex per corner.
struct GroupArrays {
  std::vector<float> pos, nrm;
  std::vector<uint32_t> idx;
  float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
};

Vec3 face_normal(const Mesh& m, size_t t) {
  const Vec3 n = m.face_cross(t);
  const float len = n.norm();
  // A degenerate triangle has no direction: any unit normal is as good (glTF
  // wants unit normals on every vertex).
  return len > 1e-12f && std::isfinite(len) ? Vec3(n / len) : Vec3(0, 1, 0);
}

GroupArrays group_arrays(const Mesh& m, const std::vector<size_t>& tris) {
  GroupArrays a;
  // (vertex, the face normal quantized to a thousandth): the same direction
  // within about 0.06 deg shares.
  std::map<std::array<int32_t, 4>, uint32_t> remap;
  for (size_t t : tris) {
    const Vec3 n = face_normal(m, t);
    const std::array<int32_t, 3> q = {int32_t(std::lround(n.x() * 1000)),
                                      int32_t(std::lround(n.y() * 1000)),
                                      int32_t(std::lround(n.z() * 1000))};
    for (uint32_t v : m.triangles[t]) {
      auto [it, fresh] = remap.emplace(std::array<int32_t, 4>{int32_t(v), q[0], q[1], q[2]},
                                       uint32_t(remap.size()));
      if (fresh)
        for (int c = 0; c < 3; ++c) {
          const float x = m.vertices[v][c];
          a.pos.push_back(x);
          a.nrm.push_back(n[c]);
          a.lo[c] = std::min(a.lo[c], x);
          a.hi[c] = std::max(a.hi[c], x);
        }
      a.idx.push_back(it->second);
    }
  }
  return a;
}

class GlbBuilder {
 public:
  GlbBuilder() {
    model_.asset.version = "2.0";
    model_.asset.generator = "holorecon";
  }

  void add_group(const std::string& name, const GroupArrays& a) {
    tinygltf::Accessor pa;
    pa.bufferView = add_view(a.pos.data(), a.pos.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER);
    pa.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    pa.count = a.pos.size() / 3;
    pa.type = TINYGLTF_TYPE_VEC3;
    pa.minValues = {a.lo[0], a.lo[1], a.lo[2]};
    pa.maxValues = {a.hi[0], a.hi[1], a.hi[2]};
    model_.accessors.push_back(pa);
    tinygltf::Accessor na;
    na.bufferView = add_view(a.nrm.data(), a.nrm.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER);
    na.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    na.count = a.nrm.size() / 3;
    na.type = TINYGLTF_TYPE_VEC3;
    model_.accessors.push_back(na);
    tinygltf::Accessor ia;
    ia.bufferView = add_view(a.idx.data(), a.idx.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    ia.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    ia.count = a.idx.size();
    ia.type = TINYGLTF_TYPE_SCALAR;
    model_.accessors.push_back(ia);
    tinygltf::Primitive prim;
    prim.attributes["POSITION"] = int(model_.accessors.size() - 3);
    prim.attributes["NORMAL"] = int(model_.accessors.size() - 2);
    prim.indices = int(model_.accessors.size() - 1);
    prim.material = material(material_of(name));
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    tinygltf::Mesh mesh;
    mesh.name = name;
    mesh.primitives.push_back(prim);
    model_.meshes.push_back(mesh);
    tinygltf::Node node;
    node.name = name;
    node.mesh = int(model_.meshes.size() - 1);
    model_.nodes.push_back(node);
    scene_.nodes.push_back(int(model_.nodes.size() - 1));
  }

  // A recentred scan's offset, as the translation of one root node: glTF
  // keeps node transforms in double, so the far-away position survives.
  void set_offset(const Vec3d& offset) { offset_ = offset; }

  std::string bytes() {
    if (!offset_.isZero()) {
      tinygltf::Node root;
      root.name = "offset";
      root.translation = {offset_.x(), offset_.y(), offset_.z()};
      root.children = scene_.nodes;
      model_.nodes.push_back(root);
      scene_.nodes = {int(model_.nodes.size() - 1)};
    }
    model_.buffers.push_back(buffer_);
    model_.scenes.push_back(scene_);
    model_.defaultScene = 0;
    std::ostringstream out;
    tinygltf::TinyGLTF gltf;
    if (!gltf.WriteGltfSceneToStream(&model_, out, false, true)) throw Error("glTF export failed");
    return out.str();
  }

 private:
  int add_view(const void* data, size_t bytes, int target) {
    while (buffer_.data.size() % 4) buffer_.data.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer_.data.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    buffer_.data.insert(buffer_.data.end(), p, p + bytes);
    model_.bufferViews.push_back(view);
    return int(model_.bufferViews.size() - 1);
  }

  // One material per kind (material_of). Double-sided: a room is seen from
  // inside, its shell's faces point out, and a headset culls back faces.
  int material(const std::string& mat) {
    if (!material_index_.count(mat)) {
      tinygltf::Material mt;
      mt.name = mat;
      const auto c = material_colour(mat);
      mt.pbrMetallicRoughness.baseColorFactor = {c[0], c[1], c[2], 1.0};
      mt.pbrMetallicRoughness.metallicFactor = 0;
      mt.pbrMetallicRoughness.roughnessFactor = 0.9;  // plaster and wood, not metal
      mt.doubleSided = true;
      model_.materials.push_back(mt);
      material_index_[mat] = int(model_.materials.size() - 1);
    }
    return material_index_[mat];
  }

  tinygltf::Model model_;
  tinygltf::Buffer buffer_;
  tinygltf::Scene scene_;
  std::map<std::string, int> material_index_;
  Vec3d offset_ = Vec3d::Zero();
};

}  // namespace

std::string glb_bytes(const Mesh& m, const Vec3d& offset) {
  GlbBuilder b;
  b.set_offset(offset);
  for (const auto& [g, tris] : triangles_by_group(m)) b.add_group(g, group_arrays(m, tris));
  return b.bytes();
}

}  // namespace holo
