#include "concave_outline.h"

#include <pcl/point_types.h>
#include <pcl/surface/concave_hull.h>

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace holo {
namespace {

// PCL's ConcaveHull of the points in 2 or 3 dimensions: its points and polygons.
void concave_hull(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud, double alpha, int dimension,
                  pcl::PointCloud<pcl::PointXYZ>& pts, std::vector<pcl::Vertices>& polys) {
  pcl::ConcaveHull<pcl::PointXYZ> hull;
  hull.setInputCloud(cloud);
  hull.setAlpha(alpha);
  hull.setDimension(dimension);
  hull.reconstruct(pts, polys);
}

}  // namespace

std::vector<Ring> concave_outline(const std::vector<V2>& points, double cell, double alpha) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr flat(new pcl::PointCloud<pcl::PointXYZ>);
  std::unordered_set<uint64_t> seen;
  for (const V2& p : points) {
    const int64_t i = int64_t(std::floor(p.x() / cell)), j = int64_t(std::floor(p.y() / cell));
    if (seen.insert((uint64_t(i + (1 << 30)) << 32) ^ uint64_t(j + (1 << 30))).second)
      flat->push_back(
          pcl::PointXYZ(float((double(i) + 0.5) * cell), 0.0f, float((double(j) + 0.5) * cell)));
  }
  std::vector<Ring> rings;
  if (flat->size() < 4) return rings;
  pcl::PointCloud<pcl::PointXYZ> pts;
  std::vector<pcl::Vertices> polys;
  concave_hull(flat, alpha, 2, pts, polys);
  for (const auto& poly : polys) {
    Ring r;
    for (auto i : poly.vertices) r.emplace_back(pts[i].x, pts[i].z);
    if (r.size() >= 3) rings.push_back(std::move(r));
  }
  std::sort(rings.begin(), rings.end(), [](const Ring& a, const Ring& b) {
    return std::abs(signed_area(a)) > std::abs(signed_area(b));
  });
  return rings;
}

Mesh alpha_shape_3d(const std::vector<Vec3>& pts, double alpha) {
  Mesh m;
  if (pts.size() < 5) return m;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const Vec3& p : pts) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  pcl::PointCloud<pcl::PointXYZ> out;
  std::vector<pcl::Vertices> polys;
  concave_hull(cloud, alpha, 3, out, polys);
  for (const auto& p : out) m.vertices.emplace_back(p.x, p.y, p.z);
  for (const auto& poly : polys)
    for (size_t i = 1; i + 1 < poly.vertices.size(); ++i)
      m.triangles.push_back(
          {uint32_t(poly.vertices[0]), uint32_t(poly.vertices[i]), uint32_t(poly.vertices[i + 1])});
  return m;
}

}  // namespace holo
