#include "mesh_check.h"

#include <algorithm>
#include <deque>
#include <map>

namespace holo {

std::string MeshCheck::describe() const {
  if (watertight()) return "watertight";
  std::string s;
  if (boundary_edges) s += std::to_string(boundary_edges) + " open edges; ";
  if (nonmanifold_edges) s += std::to_string(nonmanifold_edges) + " edges in more than two faces; ";
  if (misoriented_edges) s += std::to_string(misoriented_edges) + " edges with flipped faces; ";
  if (closed && oriented && !outward) s += "faces point inward; ";
  return s.empty() ? "empty" : s.substr(0, s.size() - 2);
}

MeshCheck check_mesh(const Mesh& m) {
  MeshCheck c;
  if (m.empty()) return c;
  // Directed edges (from, to), sorted by the undirected key.
  struct E {
    uint64_t key;
    bool forward;
  };
  std::vector<E> edges;
  edges.reserve(m.triangles.size() * 3);
  for (const Tri& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = t[size_t(k)], b = t[size_t((k + 1) % 3)];
      edges.push_back({(uint64_t(std::min(a, b)) << 32) | std::max(a, b), a < b});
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
  c.closed = c.boundary_edges == 0 && c.nonmanifold_edges == 0;
  c.oriented = c.misoriented_edges == 0;
  double v = 0;
  for (const Tri& t : m.triangles) {
    const Vec3d a = m.vertices[t[0]].cast<double>(), b = m.vertices[t[1]].cast<double>(),
                d = m.vertices[t[2]].cast<double>();
    v += a.dot(b.cross(d)) / 6.0;
  }
  c.volume = v;
  c.outward = v > 0;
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
  if (check_mesh(m).volume < 0)
    for (Tri& t : m.triangles) std::swap(t[1], t[2]);
}

}  // namespace holo
