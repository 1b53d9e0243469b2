#include "mesh_ops.h"

namespace holo {

void append_mesh(Mesh& to, const Mesh& from) {
  const uint32_t base = uint32_t(to.vertices.size()), gbase = uint32_t(to.group_names.size());
  to.vertices.insert(to.vertices.end(), from.vertices.begin(), from.vertices.end());
  for (const Tri& t : from.triangles)
    to.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  if (from.group_names.empty())
    to.group_names.emplace_back();
  else
    to.group_names.insert(to.group_names.end(), from.group_names.begin(), from.group_names.end());
  const bool grouped = from.triangle_group.size() == from.triangles.size();
  for (size_t i = 0; i < from.triangles.size(); ++i)
    to.triangle_group.push_back(gbase + (grouped ? from.triangle_group[i] : 0));
}

Mesh single_group(Mesh m, const std::string& name) {
  m.group_names = {name};
  m.triangle_group.assign(m.triangles.size(), 0);
  return m;
}

std::vector<Vec3> vertex_normals(const Mesh& m) {
  std::vector<Vec3> n(m.vertices.size(), Vec3::Zero());
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const Vec3 c = m.face_cross(t);
    for (uint32_t v : m.triangles[t]) n[v] += c;
  }
  for (Vec3& v : n) v = v.norm() > 0 ? Vec3(v.normalized()) : Vec3::UnitY();
  return n;
}

}  // namespace holo
