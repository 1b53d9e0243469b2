#include "ply_writer.h"

#include <cstring>

namespace holo {
namespace {

template <typename T>
void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}

}  // namespace

std::string ply_points(const PointCloud& pc, const std::vector<Rgb>& colours) {
  const bool normals = pc.has_normals();
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment holorecon\nelement vertex " +
                    std::to_string(pc.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\n";
  if (normals) out += "property float nx\nproperty float ny\nproperty float nz\n";
  out += "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  out.reserve(out.size() + pc.size() * 27);
  for (size_t i = 0; i < pc.size(); ++i) {
    for (int k = 0; k < 3; ++k) put(out, pc.positions[i][k]);
    if (normals)
      for (int k = 0; k < 3; ++k) put(out, pc.normals[i][k]);
    const Rgb c = i < colours.size() ? colours[i] : Rgb{200, 200, 200};
    for (int k = 0; k < 3; ++k) put(out, c[size_t(k)]);
  }
  return out;
}

std::string ply_mesh(const Mesh& m) {
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment holorecon\nelement vertex " +
                    std::to_string(m.vertices.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                    std::to_string(m.triangles.size()) +
                    "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3& v : m.vertices)
    for (int k = 0; k < 3; ++k) put(out, v[k]);
  for (const Tri& f : m.triangles) {
    put(out, uint8_t(3));
    for (uint32_t i : f) put(out, int32_t(i));
  }
  return out;
}

}  // namespace holo
