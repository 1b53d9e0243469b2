#include "triangulate.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <list>

namespace holo {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<int, K>;  // nesting depth
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Exact intersections: rings from concave hulls may touch or cross.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_intersections_tag>;

// CGAL's documented "mark domains" walk: flood the faces from the infinite
// face, crossing a constraint increments the depth.
void mark_domains(Cdt& cdt, Cdt::Face_handle start, int depth, std::list<Cdt::Edge>& border) {
  if (start->info() != -1) return;
  std::list<Cdt::Face_handle> queue{start};
  while (!queue.empty()) {
    Cdt::Face_handle f = queue.front();
    queue.pop_front();
    if (f->info() != -1) continue;
    f->info() = depth;
    for (int i = 0; i < 3; ++i) {
      Cdt::Edge e(f, i);
      Cdt::Face_handle n = f->neighbor(i);
      if (n->info() == -1) {
        if (cdt.is_constrained(e))
          border.push_back(e);
        else
          queue.push_back(n);
      }
    }
  }
}

}  // namespace

double Triangulation2::area() const {
  double a = 0;
  for (const auto& t : triangles) {
    const V2 u = points[t[1]] - points[t[0]], v = points[t[2]] - points[t[0]];
    a += 0.5 * std::abs(u.x() * v.y() - u.y() * v.x());
  }
  return a;
}

Triangulation2 triangulate_rings(const std::vector<Ring>& rings) {
  Triangulation2 out;
  Cdt cdt;
  for (const Ring& r : rings) {
    if (r.size() < 3) continue;
    for (size_t i = 0; i < r.size(); ++i) {
      const V2 &p = r[i], &q = r[(i + 1) % r.size()];
      if ((p - q).squaredNorm() > 0)
        cdt.insert_constraint(K::Point_2(p.x(), p.y()), K::Point_2(q.x(), q.y()));
    }
  }
  // Vertices are numbered after all insertions: a constraint crossing another
  // adds a vertex, whose info would otherwise be unset.
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    v->info() = int(out.points.size());
    out.points.emplace_back(v->point().x(), v->point().y());
  }
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
  std::list<Cdt::Edge> border;
  mark_domains(cdt, cdt.infinite_face(), 0, border);
  while (!border.empty()) {
    Cdt::Edge e = border.front();
    border.pop_front();
    Cdt::Face_handle n = e.first->neighbor(e.second);
    if (n->info() == -1) mark_domains(cdt, n, e.first->info() + 1, border);
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->info() % 2 == 1)
      out.triangles.push_back({uint32_t(f->vertex(0)->info()), uint32_t(f->vertex(1)->info()),
                               uint32_t(f->vertex(2)->info())});
  return out;
}

}  // namespace holo
