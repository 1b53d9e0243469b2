// A segment's inliers projected onto its plane, their concave outline (holes
// included), triangulated with CGAL's constrained Delaunay triangulation. The
// shell stage measures how much of each segment in the room its patch covers.
#include "patches_stage.h"

#include <nlohmann/json.hpp>

#include "align_stage.h"
#include "display.h"
#include "downsample_stage.h"
#include "floor_stage.h"
#include "io/output_files.h"
#include "io/ply_writer.h"
#include "mesh/concave_outline.h"
#include "mesh/mesh_ops.h"
#include "mesh/triangulate.h"
#include "outline_stage.h"
#include "stage.h"
#include "walls_stage.h"

namespace holo {
namespace {

// In-plane axes: u, v with u x v = the plane's normal, and the plane's origin.
struct PlaneFrame {
  Vec3d origin, u, v;
  Vec3d at(const V2& q) const { return origin + q.x() * u + q.y() * v; }
  V2 coords(const Vec3d& p) const { return V2((p - origin).dot(u), (p - origin).dot(v)); }
};

PlaneFrame frame_of(const Plane& pl) {
  PlaneFrame f;
  f.origin = -pl.d * pl.normal;
  const Vec3d n = pl.normal;
  // Walls: u runs along the wall, v up. Floor and ceiling: u = x-ish.
  const Vec3d ref = std::abs(n.y()) > 0.7 ? Vec3d::UnitZ() : Vec3d::UnitY();
  f.v = (ref - ref.dot(n) * n).normalized();
  f.u = f.v.cross(n).normalized();
  return f;
}

Patch make_patch(const PointCloud& down, const Segment& s, double cell, double alpha) {
  Patch p;
  p.id = s.id;
  const PlaneFrame f = frame_of(s.plane);
  std::vector<V2> q;
  q.reserve(s.inliers.size());
  for (uint32_t i : s.inliers) q.push_back(f.coords(down.positions[i].cast<double>()));
  const std::vector<Ring> rings = concave_outline(q, cell, alpha);
  if (rings.empty()) return p;
  const Triangulation2 t = triangulate_rings(rings);
  p.mesh.group_names = {s.id};
  for (const V2& v : t.points) p.mesh.vertices.push_back(f.at(v).cast<float>());
  for (const auto& tri : t.triangles) {
    // Counter-clockwise in (u, v) faces along the normal: into the room.
    p.mesh.triangles.push_back({tri[0], tri[1], tri[2]});
    p.mesh.triangle_group.push_back(0);
  }
  p.area = t.area();
  return p;
}

void run_patches(const PipelineData& in, const PatchesOptions& o, PatchesOut& out,
                 const StageContext& ctx) {
  const DownsampleOut& ds = in.get<DownsampleOut>();
  const FloorOut& fl = in.get<FloorOut>();
  std::vector<const Segment*> segs;
  if (fl.floor) segs.push_back(&*fl.floor);
  if (fl.ceiling) segs.push_back(&*fl.ceiling);
  for (const auto& w : in.get<WallsOut>().walls) segs.push_back(&w);
  const double cell = std::max(o.cell, 0.5 * ds.voxel);
  for (size_t k = 0; k < segs.size(); ++k) {
    ctx.step(double(k) / double(segs.size()));
    out.patches.push_back(make_patch(ds.cloud, *segs[k], cell, o.alpha));
    if (out.patches.back().mesh.empty()) ctx.warn(segs[k]->id + ": too few points for an outline");
  }
}

void report_patches(const Pipeline&, const PatchesOut& out, nlohmann::json& j) {
  j["patches"] = nlohmann::json::array();
  for (const auto& pa : out.patches)
    j["patches"].push_back(
        {{"id", pa.id}, {"area_m2", pa.area}, {"triangles", pa.mesh.triangle_count()}});
}

void write_patches(const Pipeline& p, const PatchesOut& out, OutputFiles& files) {
  Mesh all;
  for (const Patch& pa : out.patches) append_mesh(all, pa.mesh);
  if (!all.empty()) files.write("patches.ply", ply_mesh(p.get<AlignOut>().mesh_to_scan(all)));
}

void show_patches(const Pipeline& p, const PatchesOut& out, Display& d) {
  for (const Patch& pa : out.patches)
    d.mesh({.key = "patch", .mesh = &pa.mesh, .frame = Frame::kAligned, .segment = pa.id});
  show_footprint(p, d);
}

const OptionTable<PatchesOptions>& patches_options() {
  using O = PatchesOptions;
  static const OptionTable<O> t(
      "patches", {
                     opt::real(&O::cell, "cell", "Patch cell", "m", 0.01, 0.5,
                               "inliers are snapped to cells of this size on their plane"),
                     opt::real(&O::alpha, "alpha", "Patch alpha", "m", 0.05, 5,
                               "alpha-shape radius of each outline: holes wider than this show"),
                 });
  return t;
}

}  // namespace

StageDef patches_stage() {
  return Stage<PatchesOptions, PatchesOut>("patches", "Plane patches", patches_options(),
                                           run_patches)
      .about(
          "What the scan saw of each plane: its points' concave outline on the plane, "
          "triangulated.")
      .shows_inside()
      .report(report_patches)
      .files(write_patches)
      .display(show_patches);
}

}  // namespace holo
