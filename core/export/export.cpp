#include "export.h"

#include <cstring>
#include <filesystem>
#include <map>
#include <set>

#include "error.h"
#include "formats.h"
#include "ids.h"
#include "io/atomic_file.h"
#include "io/ply_writer.h"

namespace holo {

std::string material_of(const std::string& g) {
  switch (id_kind(g)) {
    case IdKind::kFloor:
    case IdKind::kCeiling:
    case IdKind::kObject:  // each kept object its own: a viewer can hide or recolour one
      return g;
    case IdKind::kGap:
      return "unseen_wall";
    case IdKind::kDoor:
    case IdKind::kWindow:
      return "frame";
    default:
      return "wall";  // wall-N, edit-N, boundary
  }
}

std::array<float, 3> material_colour(const std::string& material) {
  static const std::map<std::string, std::array<float, 3>> c = {
      {"floor", {0.55f, 0.45f, 0.35f}}, {"ceiling", {0.85f, 0.85f, 0.8f}},
      {"wall", {0.75f, 0.78f, 0.82f}},  {"unseen_wall", {0.9f, 0.72f, 0.6f}},
      {"frame", {0.45f, 0.32f, 0.22f}},
  };
  if (auto it = c.find(material); it != c.end()) return it->second;
  if (id_kind(material) == IdKind::kObject) {
    // Objects: blues and greens by number, told apart from each other and the shell.
    static const std::array<std::array<float, 3>, 6> objects = {{{0.35f, 0.55f, 0.75f},
                                                                 {0.3f, 0.65f, 0.5f},
                                                                 {0.5f, 0.45f, 0.75f},
                                                                 {0.25f, 0.6f, 0.7f},
                                                                 {0.55f, 0.7f, 0.35f},
                                                                 {0.4f, 0.4f, 0.6f}}};
    return objects[size_t(id_number(material)) % objects.size()];
  }
  return {0.6f, 0.6f, 0.6f};
}

std::vector<std::pair<std::string, std::vector<size_t>>> triangles_by_group(const Mesh& m) {
  std::vector<std::pair<std::string, std::vector<size_t>>> out;
  std::map<std::string, size_t> slot;
  const bool grouped = m.triangle_group.size() == m.triangles.size();
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const std::string g = grouped && m.triangle_group[t] < m.group_names.size()
                              ? m.group_names[m.triangle_group[t]]
                              : std::string("model");
    auto [it, fresh] = slot.emplace(g, out.size());
    if (fresh) out.emplace_back(g, std::vector<size_t>{});
    out[it->second].second.push_back(t);
  }
  return out;
}

std::string obj_text(const Mesh& m, const std::string& mtl_name, const Vec3d& offset) {
  std::string s = "# holorecon model: " + std::to_string(m.vertex_count()) + " vertices, " +
                  std::to_string(m.triangle_count()) + " triangles\n";
  if (!mtl_name.empty()) s += "mtllib " + mtl_name + "\n";
  char buf[128];
  for (const Vec3& vf : m.vertices) {
    const Vec3d v = vf.cast<double>() + offset;  // in double: the offset may be 1000 km
    std::snprintf(buf, sizeof buf, "v %.6f %.6f %.6f\n", v.x(), v.y(), v.z());
    s += buf;
  }
  for (const auto& [g, tris] : triangles_by_group(m)) {
    s += "g " + g + "\nusemtl " + material_of(g) + "\n";
    for (size_t t : tris) {
      const Tri& f = m.triangles[t];
      std::snprintf(buf, sizeof buf, "f %u %u %u\n", f[0] + 1, f[1] + 1, f[2] + 1);
      s += buf;
    }
  }
  return s;
}

std::string mtl_text(const Mesh& m) {
  std::set<std::string> mats;
  for (const auto& [g, tris] : triangles_by_group(m)) mats.insert(material_of(g));
  std::string s = "# holorecon materials\n";
  char buf[128];
  for (const auto& name : mats) {
    const auto c = material_colour(name);
    std::snprintf(buf, sizeof buf, "newmtl %s\nKd %.3f %.3f %.3f\nKa 0 0 0\nd 1\n\n", name.c_str(),
                  c[0], c[1], c[2]);
    s += buf;
  }
  return s;
}

// "<prefix>offset X Y Z\n": what a float format says of a recentred scan.
static std::string offset_note(const Vec3d& o, const std::string& prefix) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%soffset %.3f %.3f %.3f (add to every vertex)\n", prefix.c_str(),
                o.x(), o.y(), o.z());
  return buf;
}

std::string stl_bytes(const Mesh& m) {
  // Binary STL: 80-byte header, count, then per triangle normal, 3 vertices, attribute.
  std::string s(80, '\0');
  std::memcpy(s.data(), "holorecon", 9);
  const uint32_t n = uint32_t(m.triangles.size());
  s.append(reinterpret_cast<const char*>(&n), 4);
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    Vec3 nrm = m.face_cross(t);
    if (nrm.norm() > 0) nrm.normalize();
    float rec[12] = {nrm.x(), nrm.y(), nrm.z()};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) rec[3 + 3 * k + c] = m.vertices[m.triangles[t][size_t(k)]][c];
    s.append(reinterpret_cast<const char*>(rec), sizeof rec);
    s.append(2, '\0');
  }
  return s;
}

std::vector<std::string> export_mesh(const Mesh& m, const std::string& path, const Vec3d& offset) {
  const std::string ext = extension_of(path);
  if (!is_model_file(path))
    throw Error(path + ": unknown export format '." + ext + "' (use " + formats_list(false) + ")");
  if (ext == "obj") {
    const std::filesystem::path mtl = std::filesystem::path(path).replace_extension(".mtl");
    write_file_atomic(mtl.string(), mtl_text(m));
    write_file_atomic(path, obj_text(m, mtl.filename().string(), offset));
    return {path, mtl.string()};
  }
  // PLY and STL hold float32, which cannot carry a far offset to the
  // millimetre: they stay relative to it, and say so (a PLY comment, the STL
  // header).
  if (ext == "ply") {
    std::string bytes = ply_mesh(m);
    if (!offset.isZero())
      bytes.insert(bytes.find("comment holorecon\n"), offset_note(offset, "comment "));
    write_file_atomic(path, bytes);
  } else if (ext == "stl") {
    std::string bytes = stl_bytes(m);
    if (!offset.isZero()) {
      const std::string note = offset_note(offset, "holorecon ");
      bytes.replace(0, std::min<size_t>(note.size(), 79), note.substr(0, 79));
    }
    write_file_atomic(path, bytes);
  } else {
    write_file_atomic(path, glb_bytes(m, offset));
  }
  return {path};
}

}  // namespace holo
