// meshes: one mesh per interior object, by the method the user picks: the
// scan's own triangles of the object, its convex hull, an alpha shape, CGAL's
// advancing front or Poisson.
#include <unordered_map>

#include "mesh/concave_outline.h"
#include "object_mesh_methods.h"
#include "stage.h"
#include "voxel_grid.h"

namespace holo {
namespace {

const std::vector<std::string> kMethods = {"convex", "scan", "alpha", "advancing", "poisson"};

// The cleaned scan's triangles whose centre lies in one of the object's voxels.
void scan_triangles(PipelineData& d) {
  const float inv = float(1.0 / std::max(d.voxel, 1e-3));
  std::unordered_map<uint64_t, uint32_t> owner;
  for (uint32_t k = 0; k < d.objects.size(); ++k)
    for (uint32_t i : d.objects[k].points) owner.emplace(voxel_key(d.down.positions[i], inv), k);
  const Eigen::Matrix3f rot = d.to_aligned.cast<float>();
  std::vector<std::unordered_map<uint32_t, uint32_t>> remap(d.objects.size());
  for (size_t t = 0; t < d.mesh.triangles.size(); ++t) {
    const Tri& f = d.mesh.triangles[t];
    const Vec3 c =
        rot * ((d.mesh.vertices[f[0]] + d.mesh.vertices[f[1]] + d.mesh.vertices[f[2]]) / 3);
    const auto it = owner.find(voxel_key(c, inv));
    if (it == owner.end()) continue;
    Mesh& m = d.objects[it->second].mesh;
    auto& rm = remap[it->second];
    Tri out;
    for (int k = 0; k < 3; ++k) {
      auto [pos, fresh] = rm.emplace(f[size_t(k)], uint32_t(m.vertices.size()));
      if (fresh) m.vertices.push_back(rot * d.mesh.vertices[f[size_t(k)]]);
      out[size_t(k)] = pos->second;
    }
    m.triangles.push_back(out);
  }
}

void run_meshes(PipelineData& d, const StageContext& ctx) {
  const std::string& method = ctx.params.get_choice("meshes.method");
  d.object_method = method;
  for (auto& o : d.objects) o.mesh = {};
  if (method == "scan") {
    scan_triangles(d);
  } else {
    for (size_t k = 0; k < d.objects.size(); ++k) {
      ctx.step(double(k) / double(std::max<size_t>(1, d.objects.size())));
      RoomObject& o = d.objects[k];
      std::vector<Vec3> pts, nrm;
      for (uint32_t i : o.points) {
        pts.push_back(d.down.positions[i]);
        nrm.push_back(d.down.normals[i]);
      }
      if (method == "convex")
        o.mesh = convex_hull_mesh(pts);
      else if (method == "alpha")
        o.mesh = alpha_shape_3d(pts, ctx.p("alpha"));
      else if (method == "advancing")
        o.mesh = advancing_front_mesh(pts);
      else
        o.mesh = poisson_mesh(pts, nrm, ctx.params.get_int("meshes.poisson_depth"),
                              ctx.p("poisson_trim"));
    }
  }
  for (auto& o : d.objects) {
    o.mesh.group_names = {o.id};
    o.mesh.triangle_group.assign(o.mesh.triangles.size(), 0);
    if (o.mesh.empty()) d.warnings["meshes"].push_back(o.id + ": no mesh (" + method + ")");
  }
}

}  // namespace

StageDef meshes_stage() {
  return {"meshes",
          "Object meshes",
          {
              choice_param("meshes.method", "Method", kMethods, 0,
                           "convex hull, the scan's triangles, alpha shape, advancing front, "
                           "Poisson"),
              real_param("meshes.alpha", "Alpha", "m", 0.02, 2, 0.15,
                         "alpha-shape radius (method alpha)"),
              int_param("meshes.poisson_depth", "Poisson depth", 4, 12, 7,
                        "octree depth of Poisson reconstruction (method poisson)"),
              real_param("meshes.poisson_trim", "Poisson trim", "m", 0.01, 1, 0.1,
                         "Poisson triangles farther than this from the points are dropped"),
          },
          run_meshes};
}

}  // namespace holo
