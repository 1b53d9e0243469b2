#include "concave_outline.h"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <pcl/point_types.h>
#include <pcl/surface/concave_hull.h>

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace holo {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<uint32_t, K>;
using Fb = CGAL::Triangulation_face_base_with_info_2<bool, K>;  // in the alpha shape
using Delaunay = CGAL::Delaunay_triangulation_2<K, CGAL::Triangulation_data_structure_2<Vb, Fb>>;

// PCL's ConcaveHull of the points in 2 or 3 dimensions: its points and polygons.
void concave_hull(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud, double alpha, int dimension,
                  pcl::PointCloud<pcl::PointXYZ>& pts, std::vector<pcl::Vertices>& polys) {
  pcl::ConcaveHull<pcl::PointXYZ> hull;
  hull.setInputCloud(cloud);
  hull.setAlpha(alpha);
  hull.setDimension(dimension);
  hull.reconstruct(pts, polys);
}

// One point per cell of size `cell`, at its centre: bounds the cost whatever the density.
std::vector<V2> cell_centres(const std::vector<V2>& points, double cell) {
  std::vector<V2> out;
  std::unordered_set<uint64_t> seen;
  for (const V2& p : points) {
    const int64_t i = int64_t(std::floor(p.x() / cell)), j = int64_t(std::floor(p.y() / cell));
    if (seen.insert((uint64_t(i + (1 << 30)) << 32) ^ uint64_t(j + (1 << 30))).second)
      out.emplace_back((double(i) + 0.5) * cell, (double(j) + 0.5) * cell);
  }
  return out;
}

void sort_largest_first(std::vector<Ring>& rings) {
  std::sort(rings.begin(), rings.end(), [](const Ring& a, const Ring& b) {
    return std::abs(signed_area(a)) > std::abs(signed_area(b));
  });
}

// The alpha shape's boundary edges, directed with the shape on their left,
// chained into rings.
class Boundary {
 public:
  explicit Boundary(size_t vertices) : out_(vertices), at_(vertices) {}

  void add(Delaunay::Vertex_handle a, Delaunay::Vertex_handle b) {
    at_[a->info()] = V2(a->point().x(), a->point().y());
    at_[b->info()] = V2(b->point().x(), b->point().y());
    out_[a->info()].push_back({b->info(), false});
  }

  std::vector<Ring> rings() {
    std::vector<Ring> rings;
    for (uint32_t s = 0; s < out_.size(); ++s)
      for (auto& first : out_[s]) {
        if (first.used) continue;
        first.used = true;
        Ring r = walk(s, first.to);
        if (r.size() < 3) continue;
        // Starting at the lowest-leftmost vertex: what is simplified from the
        // ring later does not depend on the triangulation's vertex order.
        std::rotate(r.begin(),
                    std::min_element(r.begin(), r.end(),
                                     [](const V2& a, const V2& b) {
                                       return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
                                     }),
                    r.end());
        rings.push_back(std::move(r));
      }
    return rings;
  }

 private:
  struct Out {
    uint32_t to;
    bool used;
  };

  // From s along s -> v until back at s. Where parts touch at a vertex (two
  // edges leave it) the walk takes the edge that bounds the same part: the
  // first one clockwise from the edge it came in by.
  Ring walk(uint32_t s, uint32_t v) {
    Ring r{at_[s]};
    uint32_t prev = s;
    while (v != s) {
      r.push_back(at_[v]);
      Out* pick = nullptr;
      for (Out& e : out_[v])
        if (!e.used && (!pick || clockwise(prev, v, e.to) < clockwise(prev, v, pick->to)))
          pick = &e;
      if (!pick) break;  // cannot happen on a closed boundary; stop, not loop
      pick->used = true;
      prev = v;
      v = pick->to;
    }
    return r;
  }

  // The clockwise angle at v from the direction to `from` to the direction to `to`, in (0, 2 pi].
  double clockwise(uint32_t from, uint32_t v, uint32_t to) const {
    const V2 a = at_[from] - at_[v], b = at_[to] - at_[v];
    double d = std::atan2(a.y(), a.x()) - std::atan2(b.y(), b.x());
    while (d <= 0) d += 2 * 3.14159265358979323846;
    return d;
  }

  std::vector<std::vector<Out>> out_;
  std::vector<V2> at_;
};

}  // namespace

std::vector<Ring> concave_outline(const std::vector<V2>& points, double cell, double alpha) {
  std::vector<std::pair<K::Point_2, uint32_t>> flat;
  for (const V2& c : cell_centres(points, cell))
    flat.emplace_back(K::Point_2(c.x(), c.y()), uint32_t(flat.size()));
  if (flat.size() < 4) return {};
  // The alpha shape as PCL's 2D ConcaveHull defines it (Delaunay triangles
  // whose circumradius is at most alpha, their boundary edges), on CGAL's
  // Delaunay triangulation: PCL runs qhull with joggling, 2-3x slower on
  // these grids, and chains the edges greedily. CGAL's Alpha_shape_2 would
  // compute every face's critical alpha and sort them, more than one alpha needs.
  Delaunay dt(flat.begin(), flat.end());
  const double r2 = alpha * alpha;
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f)
    f->info() = K::Compute_squared_radius_2()(f->vertex(0)->point(), f->vertex(1)->point(),
                                              f->vertex(2)->point()) <= r2;
  Boundary b(flat.size());
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    if (!f->info()) continue;
    for (int i = 0; i < 3; ++i) {
      const auto n = f->neighbor(i);
      if (dt.is_infinite(n) || !n->info())
        b.add(f->vertex(Delaunay::ccw(i)), f->vertex(Delaunay::cw(i)));
    }
  }
  std::vector<Ring> rings = b.rings();
  sort_largest_first(rings);
  return rings;
}

std::vector<Ring> concave_outline_pcl(const std::vector<V2>& points, double cell, double alpha) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr flat(new pcl::PointCloud<pcl::PointXYZ>);
  for (const V2& c : cell_centres(points, cell))
    flat->push_back(pcl::PointXYZ(float(c.x()), 0.0f, float(c.y())));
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
  sort_largest_first(rings);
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
