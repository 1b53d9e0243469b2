// outline: the concave hull (alpha shape) of the cloud, and of its projection
// onto the floor: the room's footprint. Both through PCL's ConcaveHull (qhull).
#include <pcl/point_types.h>
#include <pcl/surface/concave_hull.h>

#include <algorithm>
#include <unordered_set>

#include "stage.h"
#include "voxel_grid.h"

namespace holo {
namespace {

double polygon_area(const std::vector<Eigen::Vector2f>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const auto& u = p[i];
    const auto& v = p[(i + 1) % p.size()];
    a += double(u.x()) * v.y() - double(v.x()) * u.y();
  }
  return 0.5 * std::abs(a);
}

void footprint(PipelineData& d, double cell, double alpha) {
  // One point per occupied floor cell bounds the hull's cost, whatever the density.
  pcl::PointCloud<pcl::PointXYZ>::Ptr flat(new pcl::PointCloud<pcl::PointXYZ>);
  std::unordered_set<uint64_t> cells;
  const float inv = float(1.0 / cell);
  for (const Vec3& p : d.down.positions) {
    const Vec3 q(p.x(), 0, p.z());
    if (cells.insert(voxel_key(q, inv)).second)
      flat->push_back(pcl::PointXYZ((std::floor(p.x() * inv) + 0.5f) / inv, 0.0f,
                                    (std::floor(p.z() * inv) + 0.5f) / inv));
  }
  if (flat->size() < 4) return;
  pcl::ConcaveHull<pcl::PointXYZ> hull;
  hull.setInputCloud(flat);
  hull.setAlpha(alpha);
  hull.setDimension(2);
  pcl::PointCloud<pcl::PointXYZ> pts;
  std::vector<pcl::Vertices> polys;
  hull.reconstruct(pts, polys);
  for (const auto& poly : polys) {
    std::vector<Eigen::Vector2f> ring;
    for (auto i : poly.vertices) ring.emplace_back(pts[i].x, pts[i].z);
    if (ring.size() >= 3) d.outline.footprint.push_back(std::move(ring));
  }
  std::sort(d.outline.footprint.begin(), d.outline.footprint.end(),
            [](const auto& a, const auto& b) { return polygon_area(a) > polygon_area(b); });
  if (!d.outline.footprint.empty()) d.outline.footprint_area = polygon_area(d.outline.footprint[0]);
}

void hull3d(PipelineData& d, double voxel, double alpha) {
  const PointCloud coarse = voxel_downsample(d.down, float(voxel));
  if (coarse.size() < 8) return;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const Vec3& p : coarse.positions) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  pcl::ConcaveHull<pcl::PointXYZ> hull;
  hull.setInputCloud(cloud);
  hull.setAlpha(alpha);
  hull.setDimension(3);
  pcl::PointCloud<pcl::PointXYZ> pts;
  std::vector<pcl::Vertices> polys;
  hull.reconstruct(pts, polys);
  Mesh& m = d.outline.hull;
  for (const auto& p : pts) m.vertices.emplace_back(p.x, p.y, p.z);
  m.group_names = {"hull"};
  for (const auto& poly : polys)
    for (size_t i = 1; i + 1 < poly.vertices.size(); ++i) {
      m.triangles.push_back(
          {uint32_t(poly.vertices[0]), uint32_t(poly.vertices[i]), uint32_t(poly.vertices[i + 1])});
      m.triangle_group.push_back(0);
    }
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
