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

Rgb segment_colour(int32_t label) {
  static const Rgb kPalette[] = {{214, 39, 40},   {31, 119, 180},  {44, 160, 44},
                                 {255, 127, 14},  {148, 103, 189}, {140, 86, 75},
                                 {227, 119, 194}, {188, 189, 34},  {23, 190, 207},
                                 {255, 187, 120}, {152, 223, 138}, {197, 176, 213}};
  if (label < 0) return {150, 150, 150};
  if (label == 0) return {200, 180, 120};  // floor
  if (label == 1) return {120, 170, 220};  // ceiling
  return kPalette[size_t(label - 2) % (sizeof kPalette / sizeof kPalette[0])];
}

Rgb id_colour(const std::string& id) {
  auto number = [&](size_t at) {
    try {
      return std::stoi(id.substr(at));
    } catch (...) {
      return 0;
    }
  };
  if (id == "floor") return segment_colour(0);
  if (id == "ceiling") return segment_colour(1);
  if (id.rfind("wall-", 0) == 0) return segment_colour(1 + number(5));
  if (id.rfind("gap-", 0) == 0) return {230, 160, 60};
  if (id.rfind("object-", 0) == 0) return segment_colour(4 + 3 * number(7));
  return {150, 150, 150};
}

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
