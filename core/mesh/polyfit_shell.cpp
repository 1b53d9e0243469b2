#include "polyfit_shell.h"

#define CGAL_USE_GLPK 1
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/GLPK_mixed_integer_program_traits.h>
#include <CGAL/Polygonal_surface_reconstruction.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/property_map.h>

#include <array>
#include <cmath>
#include <map>
#include <tuple>

#include "error.h"

namespace holo {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using PNI = std::tuple<K::Point_3, K::Vector_3, int>;
using Point_map = CGAL::Nth_of_tuple_property_map<0, PNI>;
using Normal_map = CGAL::Nth_of_tuple_property_map<1, PNI>;
using Plane_map = CGAL::Nth_of_tuple_property_map<2, PNI>;
using PSR = CGAL::Polygonal_surface_reconstruction<K>;
using Solver = CGAL::GLPK_mixed_integer_program_traits<double>;
}  // namespace

Mesh polyfit_shell(const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
                   const std::vector<int>& plane, const std::vector<std::string>& ids,
                   const std::vector<Plane>& planes, const PolyfitWeights& w) {
  std::vector<PNI> in;
  for (size_t i = 0; i < points.size(); ++i)
    if (plane[i] >= 0)
      in.emplace_back(K::Point_3(points[i].x(), points[i].y(), points[i].z()),
                      K::Vector_3(normals[i].x(), normals[i].y(), normals[i].z()), plane[i]);
  if (in.size() < 10) throw Error("PolyFit: too few points on planes");
  PSR psr(in, Point_map(), Normal_map(), Plane_map());
  CGAL::Surface_mesh<K::Point_3> sm;
  if (!psr.reconstruct<Solver>(sm, w.fitting, w.coverage, w.complexity) ||
      sm.number_of_faces() == 0)
    throw Error("PolyFit found no closed surface: " + psr.error_message());
  Mesh m;
  m.group_names = ids;
  // PolyFit's faces do not share their corner vertices: weld them (1 mm grid).
  std::vector<uint32_t> index(sm.number_of_vertices() + sm.number_of_removed_vertices(), 0);
  std::map<std::array<int64_t, 3>, uint32_t> welded;
  for (auto v : sm.vertices()) {
    const auto& p = sm.point(v);
    const std::array<int64_t, 3> key = {std::llround(p.x() * 1000), std::llround(p.y() * 1000),
                                        std::llround(p.z() * 1000)};
    auto [it, fresh] = welded.emplace(key, uint32_t(m.vertices.size()));
    if (fresh) m.vertices.emplace_back(float(p.x()), float(p.y()), float(p.z()));
    index[v.idx()] = it->second;
  }
  for (auto f : sm.faces()) {
    std::vector<uint32_t> poly;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) poly.push_back(index[v.idx()]);
    if (poly.size() < 3) continue;
    // The face's plane: the input plane it lies on (nearest by normal and offset).
    Vec3d c = Vec3d::Zero();
    for (uint32_t v : poly) c += m.vertices[v].cast<double>();
    c /= double(poly.size());
    const Vec3d n = (m.vertices[poly[1]] - m.vertices[poly[0]])
                        .cross(m.vertices[poly[2]] - m.vertices[poly[0]])
                        .cast<double>()
                        .normalized();
    size_t best = 0;
    double score = 1e30;
    for (size_t k = 0; k < planes.size(); ++k) {
      const double s =
          std::abs(planes[k].signed_distance(c)) + (1 - std::abs(n.dot(planes[k].normal)));
      if (s < score) score = s, best = k;
    }
    for (size_t i = 1; i + 1 < poly.size(); ++i) {
      m.triangles.push_back({poly[0], poly[i], poly[i + 1]});
      m.triangle_group.push_back(uint32_t(best));
    }
  }
  return m;
}

}  // namespace holo
