// The scan's own triangles of the object, its convex hull, an alpha shape,
// CGAL's advancing front or Poisson.
#include "meshes_stage.h"

#include <nlohmann/json.hpp>

#include <unordered_map>

#include "align_stage.h"
#include "clean_stage.h"
#include "display.h"
#include "downsample_stage.h"
#include "mesh/concave_outline.h"
#include "mesh/mesh_ops.h"
#include "object_mesh_methods.h"
#include "objects_stage.h"
#include "shell_stage.h"
#include "stage.h"
#include "voxel_grid.h"

namespace holo {
namespace {

const std::vector<std::string> kMethods = {"convex", "scan", "alpha", "advancing", "poisson"};

// The cleaned scan's triangles whose centre lies in one of the object's voxels.
void scan_triangles(const PipelineData& in, MeshesOut& out) {
  const DownsampleOut& ds = in.get<DownsampleOut>();
  const auto& objects = in.get<ObjectsOut>().objects;
  const Mesh& mesh = in.get<CleanOut>().mesh;
  const float inv = float(1.0 / std::max(ds.voxel, 1e-3));
  std::unordered_map<uint64_t, uint32_t> owner;
  for (uint32_t k = 0; k < objects.size(); ++k)
    for (uint32_t i : objects[k].points) owner.emplace(voxel_key(ds.cloud.positions[i], inv), k);
  const AlignOut& al = in.get<AlignOut>();
  std::vector<std::unordered_map<uint32_t, uint32_t>> remap(objects.size());
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Tri& f = mesh.triangles[t];
    const Vec3 c = al.to_aligned_frame(
        Vec3((mesh.vertices[f[0]] + mesh.vertices[f[1]] + mesh.vertices[f[2]]) / 3));
    const auto it = owner.find(voxel_key(c, inv));
    if (it == owner.end()) continue;
    Mesh& m = out.meshes[it->second];
    auto& rm = remap[it->second];
    Tri tri;
    for (int k = 0; k < 3; ++k) {
      auto [pos, fresh] = rm.emplace(f[size_t(k)], uint32_t(m.vertices.size()));
      if (fresh) m.vertices.push_back(al.to_aligned_frame(mesh.vertices[f[size_t(k)]]));
      tri[size_t(k)] = pos->second;
    }
    m.triangles.push_back(tri);
  }
}

Mesh object_mesh(const PointCloud& down, const RoomObject& o, const MeshesOptions& opt) {
  std::vector<Vec3> pts, nrm;
  for (uint32_t i : o.points) {
    pts.push_back(down.positions[i]);
    nrm.push_back(down.normals[i]);
  }
  switch (opt.method) {
    case MeshesOptions::Method::kAlpha:
      return alpha_shape_3d(pts, opt.alpha);
    case MeshesOptions::Method::kAdvancing:
      return advancing_front_mesh(pts);
    case MeshesOptions::Method::kPoisson:
      return poisson_mesh(pts, nrm, opt.poisson_depth, opt.poisson_trim);
    default:
      return convex_hull_mesh(pts);
  }
}

void run_meshes(const PipelineData& in, const MeshesOptions& o, MeshesOut& out,
                const StageContext& ctx) {
  const auto& objects = in.get<ObjectsOut>().objects;
  out.method = kMethods[size_t(o.method)];
  out.meshes.resize(objects.size());
  if (o.method == MeshesOptions::Method::kScan) {
    scan_triangles(in, out);
  } else {
    const PointCloud& down = in.get<DownsampleOut>().cloud;
    for (size_t k = 0; k < objects.size(); ++k) {
      ctx.step(double(k) / double(objects.size()));
      out.meshes[k] = object_mesh(down, objects[k], o);
    }
  }
  for (size_t k = 0; k < objects.size(); ++k) {
    out.meshes[k] = single_group(std::move(out.meshes[k]), objects[k].id);
    if (out.meshes[k].empty()) ctx.warn(objects[k].id + ": no mesh (" + out.method + ")");
  }
}

void report_meshes(const Pipeline&, const MeshesOut& out, nlohmann::json& j) {
  for (size_t k = 0; k < out.meshes.size() && k < j["objects"].size(); ++k)
    j["objects"][k]["mesh_triangles"] = out.meshes[k].triangle_count();
}

void show_meshes(const Pipeline& p, const MeshesOut& out, Display& d) {
  show_shell_ghost(p, d);
  show_object_meshes(p, out, d);
}

const OptionTable<MeshesOptions>& meshes_options() {
  using O = MeshesOptions;
  static const OptionTable<O> t(
      "meshes",
      {
          opt::choice(&O::method, "method", "Method", kMethods,
                      "convex hull, the scan's triangles, alpha shape, advancing front, Poisson"),
          opt::real(&O::alpha, "alpha", "Alpha", "m", 0.02, 2, "alpha-shape radius (method alpha)"),
          opt::integer(&O::poisson_depth, "poisson_depth", "Poisson depth", 4, 12,
                       "octree depth of Poisson reconstruction (method poisson)"),
          opt::real(&O::poisson_trim, "poisson_trim", "Poisson trim", "m", 0.01, 1,
                    "Poisson triangles farther than this from the points are dropped"),
      });
  return t;
}

}  // namespace

void show_object_meshes(const Pipeline& p, const MeshesOut& out, Display& d) {
  const auto& objects = p.get<ObjectsOut>().objects;
  for (size_t k = 0; k < objects.size() && k < out.meshes.size(); ++k)
    d.mesh({.key = "object-mesh",
            .mesh = &out.meshes[k],
            .frame = Frame::kAligned,
            .ghost = decision_of(p, objects[k]) == Decision::kDiscard});
}

StageDef meshes_stage() {
  return Stage<MeshesOptions, MeshesOut>("meshes", "Object meshes", meshes_options(), run_meshes)
      .about("A mesh per object: convex hull, alpha shape, Poisson, or the scan's own triangles.")
      .shows_inside()
      .report(report_meshes)
      .display(show_meshes);
}

}  // namespace holo
