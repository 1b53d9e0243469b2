#include "mesh_check.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <deque>
#include <map>

#include "union_find.h"

namespace holo {

std::string MeshCheck::describe() const {
  if (watertight()) return "watertight";
  std::string s;
  if (bad_faces) s += std::to_string(bad_faces) + " faces with a repeated or missing corner; ";
  if (boundary_edges) s += std::to_string(boundary_edges) + " open edges; ";
  if (nonmanifold_edges) s += std::to_string(nonmanifold_edges) + " edges in more than two faces; ";
  if (pinched_vertices)
    s += std::to_string(pinched_vertices) + " vertices where separate parts touch; ";
  if (misoriented_edges) s += std::to_string(misoriented_edges) + " edges with flipped faces; ";
  if (self_intersecting) s += "faces cross each other; ";
  if (closed && oriented && !outward && !self_intersecting) s += "faces point inward; ";
  return s.empty() ? "empty" : s.substr(0, s.size() - 2);
}

namespace {

bool bad_face(const Tri& t, size_t vertices) {
  return t[0] >= vertices || t[1] >= vertices || t[2] >= vertices || t[0] == t[1] || t[1] == t[2] ||
         t[0] == t[2];
}

// Each edge once per face using it: open, in more than two faces, or run the
// same way by its two faces.
void check_edges(const Mesh& m, MeshCheck& c) {
  struct E {
    uint64_t key;
    bool forward;
  };
  std::vector<E> edges;
  edges.reserve(m.triangles.size() * 3);
  for (const Tri& t : m.triangles) {
    if (bad_face(t, m.vertices.size())) continue;
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
      edges.push_back({(uint64_t(std::min(a, b)) << 32) | std::max(a, b), a < b});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const E& x, const E& y) { return x.key < y.key; });
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    if (j - i == 1)
      ++c.boundary_edges;
    else if (j - i > 2)
      ++c.nonmanifold_edges;
    else if (edges[i].forward == edges[i + 1].forward)
      ++c.misoriented_edges;
    i = j;
  }
}

// A vertex is pinched when its faces fall into more than one fan: the
// other two corners of each face round it (its link) do not form one
// connected chain. Two closed parts that touch at a corner pass every edge
// test; this finds them.
size_t pinched_vertices(const Mesh& m) {
  struct Wedge {
    uint32_t v, a, b;
  };
  std::vector<Wedge> w;
  w.reserve(m.triangles.size() * 3);
  for (const Tri& t : m.triangles) {
    if (bad_face(t, m.vertices.size())) continue;
    for (int k = 0; k < 3; ++k)
      w.push_back({t[size_t(k)], t[size_t((k + 1) % 3)], t[size_t((k + 2) % 3)]});
  }
  std::sort(w.begin(), w.end(), [](const Wedge& x, const Wedge& y) { return x.v < y.v; });
  size_t pinched = 0;
  std::vector<uint32_t> ends;
  for (size_t i = 0; i < w.size();) {
    size_t j = i;
    while (j < w.size() && w[j].v == w[i].v) ++j;
    ends.clear();
    for (size_t k = i; k < j; ++k) ends.push_back(w[k].a), ends.push_back(w[k].b);
    std::sort(ends.begin(), ends.end());
    ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
    auto local = [&](uint32_t v) {
      return uint32_t(std::lower_bound(ends.begin(), ends.end(), v) - ends.begin());
    };
    UnionFind link(ends.size());
    size_t parts = ends.size();
    for (size_t k = i; k < j; ++k) {
      const uint32_t a = link.find(local(w[k].a)), b = link.find(local(w[k].b));
      if (a != b) link.unite(a, b), --parts;
    }
    pinched += parts > 1;
    i = j;
  }
  return pinched;
}

bool self_intersects(const Mesh& m) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> v;
  v.reserve(m.vertices.size());
  for (const Vec3& p : m.vertices) v.push_back(sm.add_vertex(Kernel::Point_3(p.x(), p.y(), p.z())));
  for (const Tri& t : m.triangles)
    if (sm.add_face(v[t[0]], v[t[1]], v[t[2]]) == SurfaceMesh::null_face())
      return true;  // not a surface CGAL can hold: faces meet where they should not
  return CGAL::Polygon_mesh_processing::does_self_intersect(sm);
}

// By the divergence theorem, over the faces with three good corners.
double signed_volume(const Mesh& m) {
  double v = 0;
  for (const Tri& t : m.triangles) {
    if (bad_face(t, m.vertices.size())) continue;
    const Vec3d a = m.vertices[t[0]].cast<double>(), b = m.vertices[t[1]].cast<double>(),
                d = m.vertices[t[2]].cast<double>();
    v += a.dot(b.cross(d)) / 6.0;
  }
  return v;
}

}  // namespace

MeshCheck check_mesh(const Mesh& m) {
  MeshCheck c;
  if (m.empty()) return c;
  for (const Tri& t : m.triangles) c.bad_faces += bad_face(t, m.vertices.size());
  check_edges(m, c);
  c.pinched_vertices = pinched_vertices(m);
  c.closed = c.boundary_edges == 0 && c.nonmanifold_edges == 0 && c.pinched_vertices == 0 &&
             c.bad_faces == 0;
  c.oriented = c.misoriented_edges == 0;
  c.volume = signed_volume(m);
  c.outward = c.volume > 0;
  if (c.closed && c.oriented) c.self_intersecting = self_intersects(m);
  return c;
}

void orient_outward(Mesh& m) {
  std::map<std::pair<uint32_t, uint32_t>, std::vector<size_t>> by_edge;  // undirected -> triangles
  auto key = [](uint32_t a, uint32_t b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  for (size_t t = 0; t < m.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      by_edge[key(m.triangles[t][size_t(k)], m.triangles[t][size_t((k + 1) % 3)])].push_back(t);
  auto runs = [&](size_t t, uint32_t a, uint32_t b) {  // does t run the edge a -> b?
    const Tri& f = m.triangles[t];
    for (int k = 0; k < 3; ++k)
      if (f[size_t(k)] == a && f[size_t((k + 1) % 3)] == b) return true;
    return false;
  };
  std::vector<bool> seen(m.triangles.size(), false);
  for (size_t start = 0; start < m.triangles.size(); ++start) {
    if (seen[start]) continue;
    seen[start] = true;
    std::deque<size_t> q{start};
    while (!q.empty()) {
      const size_t t = q.front();
      q.pop_front();
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = m.triangles[t][size_t(k)], b = m.triangles[t][size_t((k + 1) % 3)];
        for (size_t n : by_edge[key(a, b)]) {
          if (n == t || seen[n]) continue;
          if (runs(n, a, b)) std::swap(m.triangles[n][1], m.triangles[n][2]);  // must run b -> a
          seen[n] = true;
          q.push_back(n);
        }
      }
    }
  }
  if (signed_volume(m) < 0)
    for (Tri& t : m.triangles) std::swap(t[1], t[2]);
}

}  // namespace holo
