// The body of libholorecon_poisson.so (see poisson_module.h): Debian's PCL
// Poisson, linked against libpcl_surface, behind one C entry point.
#include <pcl/point_types.h>
#include <pcl/surface/poisson.h>

#include <exception>

#include "poisson_module.h"

extern "C" __attribute__((visibility("default"))) void holorecon_poisson_v1(
    const holo::PoissonInput& in, holo::PoissonOutput& out) {
  try {
    pcl::PointCloud<pcl::PointNormal>::Ptr cloud(new pcl::PointCloud<pcl::PointNormal>);
    cloud->resize(in.count);
    for (size_t i = 0; i < in.count; ++i) {
      const float* p = in.points + 6 * i;
      auto& q = (*cloud)[i];
      q.x = p[0], q.y = p[1], q.z = p[2];
      q.normal_x = p[3], q.normal_y = p[4], q.normal_z = p[5];
    }
    pcl::Poisson<pcl::PointNormal> poisson;
    poisson.setDepth(in.depth);
    poisson.setInputCloud(cloud);
    pcl::PointCloud<pcl::PointNormal> mesh;
    std::vector<pcl::Vertices> polys;
    poisson.reconstruct(mesh, polys);
    out.vertices.reserve(3 * mesh.size());
    for (const auto& p : mesh) out.vertices.insert(out.vertices.end(), {p.x, p.y, p.z});
    for (const auto& poly : polys) {
      out.polygon_sizes.push_back(uint32_t(poly.vertices.size()));
      for (auto v : poly.vertices) out.polygon_indices.push_back(uint32_t(v));
    }
  } catch (const std::exception& e) {
    out.error = e.what();
  }
}
