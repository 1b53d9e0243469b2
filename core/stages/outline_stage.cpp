// outline: the concave hull (alpha shape) of the cloud, and of its projection
// onto the floor: the room's footprint. Both through PCL's ConcaveHull (qhull).
#include <cmath>

#include "mesh/concave_outline.h"
#include "stage.h"
#include "voxel_grid.h"

namespace holo {
namespace {

void footprint(PipelineData& d, double cell, double alpha) {
  std::vector<V2> flat;
  flat.reserve(d.down.size());
  for (const Vec3& p : d.down.positions) flat.emplace_back(p.x(), p.z());
  for (const Ring& r : concave_outline(flat, cell, alpha)) {  // largest first
    std::vector<Eigen::Vector2f> ring;
    for (const V2& q : r) ring.emplace_back(float(q.x()), float(q.y()));
    d.outline.footprint.push_back(std::move(ring));
  }
  if (!d.outline.footprint.empty())
    d.outline.footprint_area = std::abs(signed_area(to_ring(d.outline.footprint[0])));
}

void hull3d(PipelineData& d, double voxel, double alpha) {
  const PointCloud coarse = voxel_downsample(d.down, float(voxel));
  if (coarse.size() < 8) return;
  d.outline.hull = alpha_shape_3d(coarse.positions, alpha);
  d.outline.hull.group_names = {"hull"};
  d.outline.hull.triangle_group.assign(d.outline.hull.triangles.size(), 0);
}

void run_outline(PipelineData& d, const StageContext& ctx) {
  d.outline = {};
  footprint(d, ctx.p("cell"), ctx.p("alpha"));
  ctx.step(0.5);
  if (d.outline.footprint.empty()) d.warnings["outline"].push_back("no footprint polygon found");
  if (ctx.p("hull_voxel") > 0) hull3d(d, ctx.p("hull_voxel"), ctx.p("hull_alpha"));
}

}  // namespace

StageDef outline_stage() {
  return {"outline",
          "Outline",
          {
              real_param("outline.cell", "Footprint cell", "m", 0.02, 0.5, 0.1,
                         "the cloud is projected onto floor cells of this size before the hull"),
              real_param("outline.alpha", "Footprint alpha", "m", 0.05, 10, 0.5,
                         "alpha-shape radius of the footprint: smaller follows concavities closer"),
              real_param("outline.hull_voxel", "Hull voxel", "m", 0, 1, 0.2,
                         "voxel size of the cloud for the 3D hull (0: no 3D hull)"),
              real_param("outline.hull_alpha", "Hull alpha", "m", 0.05, 10, 0.6,
                         "alpha-shape radius of the 3D hull"),
          },
          run_outline};
}

}  // namespace holo
