#include "object_mesh_methods.h"

#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <tuple>

#include "mesh/poisson_module.h"

namespace holo {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

// CGAL's hull comes out in an order that changes from run to run (the same
// hull, its vertices and faces listed otherwise: the exported model's bytes
// differed between two runs of one scan). Vertices sorted by position,
// each triangle from its least vertex on (its orientation kept), triangles
// sorted: one order for one hull.
Mesh in_canonical_order(Mesh m) {
  std::vector<uint32_t> order(m.vertices.size());
  std::iota(order.begin(), order.end(), 0u);
  auto less = [&](uint32_t a, uint32_t b) {
    const Vec3 &p = m.vertices[a], &q = m.vertices[b];
    return std::tie(p.x(), p.y(), p.z()) < std::tie(q.x(), q.y(), q.z());
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<uint32_t> rank(order.size());
  std::vector<Vec3> vertices(order.size());
  for (uint32_t r = 0; r < order.size(); ++r)
    rank[order[r]] = r, vertices[r] = m.vertices[order[r]];
  for (Tri& t : m.triangles) {
    for (auto& v : t) v = rank[v];
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  }
  std::sort(m.triangles.begin(), m.triangles.end());
  m.vertices = std::move(vertices);
  return m;
}

}  // namespace

Mesh convex_hull_mesh(const std::vector<Vec3>& pts) {
  Mesh m;
  if (pts.size() < 4) return m;
  std::vector<K::Point_3> in;
  for (const Vec3& p : pts) in.emplace_back(p.x(), p.y(), p.z());
  CGAL::Surface_mesh<K::Point_3> sm;
  CGAL::convex_hull_3(in.begin(), in.end(), sm);
  std::vector<uint32_t> index(sm.number_of_vertices() + sm.number_of_removed_vertices(), 0);
  for (auto v : sm.vertices()) {
    index[v.idx()] = uint32_t(m.vertices.size());
    const auto& p = sm.point(v);
    m.vertices.emplace_back(float(p.x()), float(p.y()), float(p.z()));
  }
  for (auto f : sm.faces()) {
    std::vector<uint32_t> poly;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) poly.push_back(index[v.idx()]);
    for (size_t i = 1; i + 1 < poly.size(); ++i)
      m.triangles.push_back({poly[0], poly[i], poly[i + 1]});
  }
  return in_canonical_order(std::move(m));
}

Mesh advancing_front_mesh(const std::vector<Vec3>& pts) {
  Mesh m;
  if (pts.size() < 4) return m;
  std::vector<K::Point_3> in;
  for (const Vec3& p : pts) in.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::array<std::size_t, 3>> facets;
  CGAL::advancing_front_surface_reconstruction(in.begin(), in.end(), std::back_inserter(facets));
  m.vertices = pts;
  for (const auto& f : facets)
    m.triangles.push_back({uint32_t(f[0]), uint32_t(f[1]), uint32_t(f[2])});
  return m;
}

Mesh poisson_mesh(const std::vector<Vec3>& pts, const std::vector<Vec3>& normals, int depth,
                  double trim) {
  Mesh m;
  if (pts.size() < 10) return m;
  std::vector<float> flat;
  flat.reserve(6 * pts.size());
  for (size_t i = 0; i < pts.size(); ++i)
    flat.insert(flat.end(), {pts[i].x(), pts[i].y(), pts[i].z(), normals[i].x(), normals[i].y(),
                             normals[i].z()});
  PoissonOutput res;
  run_poisson({flat.data(), pts.size(), depth}, res);
  pcl::PointCloud<pcl::PointXYZ> out;
  for (size_t i = 0; i + 2 < res.vertices.size(); i += 3)
    out.push_back(pcl::PointXYZ(res.vertices[i], res.vertices[i + 1], res.vertices[i + 2]));
  // Poisson closes every surface, ballooning over what was never scanned (the
  // underside of a table): keep only the part near the points.
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const Vec3& p : pts) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  std::vector<int> nn(1);
  std::vector<float> d2(1);
  std::vector<bool> near(out.size(), false);
  for (size_t i = 0; i < out.size(); ++i)
    near[i] = tree.nearestKSearch(out[i], 1, nn, d2) > 0 && d2[0] < trim * trim;
  std::vector<int64_t> index(out.size(), -1);  // only the vertices kept triangles use
  auto vertex = [&](uint32_t i) {
    if (index[i] < 0) {
      index[i] = int64_t(m.vertices.size());
      m.vertices.emplace_back(out[i].x, out[i].y, out[i].z);
    }
    return uint32_t(index[i]);
  };
  for (size_t p = 0, start = 0; p < res.polygon_sizes.size(); start += res.polygon_sizes[p++]) {
    const uint32_t* poly = res.polygon_indices.data() + start;
    for (size_t i = 1; i + 1 < res.polygon_sizes[p]; ++i) {
      const uint32_t a = poly[0], b = poly[i], c = poly[i + 1];
      if (near[a] && near[b] && near[c]) m.triangles.push_back({vertex(a), vertex(b), vertex(c)});
    }
  }
  return m;
}

}  // namespace holo
