// patches: what the scan saw of each floor, ceiling and wall segment. Its
// inliers projected onto its plane, their concave outline (holes included),
// triangulated with CGAL's constrained Delaunay triangulation into a flat patch.
// The shell stage adds each patch's coverage of its segment.
#include "mesh/concave_outline.h"
#include "mesh/triangulate.h"
#include "stage.h"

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

Patch make_patch(const PipelineData& d, const Segment& s, double cell, double alpha) {
  Patch p;
  p.id = s.id;
  const PlaneFrame f = frame_of(s.plane);
  std::vector<V2> q;
  q.reserve(s.inliers.size());
  for (uint32_t i : s.inliers) q.push_back(f.coords(d.down.positions[i].cast<double>()));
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

void run_patches(PipelineData& d, const StageContext& ctx) {
  d.patches.clear();
  std::vector<const Segment*> segs;
  if (d.floor) segs.push_back(&*d.floor);
  if (d.ceiling) segs.push_back(&*d.ceiling);
  for (const auto& w : d.walls) segs.push_back(&w);
  const double cell = std::max(ctx.p("cell"), 0.5 * d.voxel), alpha = ctx.p("alpha");
  for (size_t k = 0; k < segs.size(); ++k) {
    ctx.step(double(k) / double(segs.size()));
    d.patches.push_back(make_patch(d, *segs[k], cell, alpha));
    if (d.patches.back().mesh.empty())
      d.warnings["patches"].push_back(segs[k]->id + ": too few points for an outline");
  }
}

}  // namespace

StageDef patches_stage() {
  return {"patches",
          "Plane patches",
          {
              real_param("patches.cell", "Patch cell", "m", 0.01, 0.5, 0.1,
                         "inliers are snapped to cells of this size on their plane"),
              real_param("patches.alpha", "Patch alpha", "m", 0.05, 5, 0.2,
                         "alpha-shape radius of each outline: holes wider than this show"),
          },
          run_patches};
}

}  // namespace holo
