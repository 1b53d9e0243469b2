// Serialising synthetic rooms: the scan as Device-Portal-style OBJ and the
// ground truth as JSON.
#include <nlohmann/json.hpp>

#include <cstdio>

#include "synth_room.h"

namespace holo {
namespace {

nlohmann::json vec(const Vec3d& v) {
  return {v.x(), v.y(), v.z()};
}
nlohmann::json plane(const Plane& p) {
  return {p.normal.x(), p.normal.y(), p.normal.z(), p.d};
}

}  // namespace

std::string ground_truth_json(const GroundTruth& gt) {
  nlohmann::json j;
  j["layout"] = gt.layout;
  j["seed"] = gt.seed;
  j["session"] = gt.session;
  j["frame"] = "scan (metres, Y up before tilt; planes a*x+b*y+c*z+d=0, normals into the room)";
  j["up"] = vec(gt.up);
  j["floor"] = {{"plane", plane(gt.floor)}};
  j["ceiling"] = {{"plane", plane(gt.ceiling)}};
  j["walls"] = nlohmann::json::array();
  for (const auto& w : gt.walls)
    j["walls"].push_back({{"id", w.id},
                          {"plane", plane(w.plane)},
                          {"a", vec(w.a)},
                          {"b", vec(w.b)},
                          {"length_m", w.length}});
  j["objects"] = nlohmann::json::array();
  for (const auto& o : gt.objects)
    j["objects"].push_back({{"id", o.id},
                            {"kind", o.kind},
                            {"what", o.what},
                            {"decision", o.decision},
                            {"centroid", vec(o.centroid)},
                            {"bbox_min", vec(o.bbox_min)},
                            {"bbox_max", vec(o.bbox_max)}});
  j["openings"] = nlohmann::json::array();
  for (const auto& o : gt.openings)
    j["openings"].push_back({{"kind", o.kind},
                             {"wall", gt.walls.at(o.wall).id},
                             {"offset_m", o.offset},
                             {"width_m", o.width},
                             {"sill_m", o.sill},
                             {"head_m", o.head}});
  j["hallucinations"] = nlohmann::json::array();
  for (const auto& h : gt.hallucinations) j["hallucinations"].push_back(vec(h));
  j["floor_area_m2"] = gt.floor_area;
  j["ceiling_height_m"] = gt.ceiling_height;
  j["volume_m3"] = gt.volume;
  j["wall_area_m2"] = gt.wall_area;
  j["head_in_room_frame"] = vec(gt.head);
  nlohmann::json r = nlohmann::json::array();
  for (int i = 0; i < 3; ++i)
    r.push_back({gt.rotation(i, 0), gt.rotation(i, 1), gt.rotation(i, 2)});
  j["room_to_scan_rotation"] = r;
  nlohmann::json fp = nlohmann::json::array();
  for (const auto& p : gt.footprint) fp.push_back({p.x(), p.y()});
  j["footprint_room_frame_xz"] = fp;
  return j.dump(2) + "\n";
}

std::string mesh_to_obj(const Mesh& mesh) {
  std::string out;
  out.reserve(mesh.vertices.size() * 40 + mesh.triangles.size() * 40);
  out += "# holorecon synthetic scan (Device Portal style)\r\n";
  char buf[128];
  // Device Portal numbers vertices globally and emits the group's faces after its vertices.
  std::vector<std::vector<uint32_t>> by_group(mesh.group_names.size());
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t)
    by_group[mesh.triangle_group[t]].push_back(t);
  std::vector<uint32_t> id(mesh.vertices.size(), 0);
  uint32_t next = 1;
  for (size_t g = 0; g < by_group.size(); ++g) {
    if (by_group[g].empty()) continue;
    out += "o " + mesh.group_names[g] + "\r\n";
    for (uint32_t t : by_group[g])
      for (uint32_t v : mesh.triangles[t])
        if (id[v] == 0) {
          id[v] = next++;
          const Vec3& p = mesh.vertices[v];
          std::snprintf(buf, sizeof buf, "v %.6f %.6f %.6f\r\n", p.x(), p.y(), p.z());
          out += buf;
        }
    for (uint32_t t : by_group[g]) {
      const Tri& f = mesh.triangles[t];
      std::snprintf(buf, sizeof buf, "f %u//%u %u//%u %u//%u\r\n", id[f[0]], id[f[0]], id[f[1]],
                    id[f[1]], id[f[2]], id[f[2]]);
      out += buf;
    }
    out += "\r\n";
  }
  return out;
}

}  // namespace holo
