#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <numeric>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "clean_stage.h"
#include "display.h"
#include "import_stage.h"
#include "io/output_files.h"
#include "io/ply_writer.h"
#include "mesh/room_frame.h"
#include "stage.h"
#include "union_find.h"
#include "voxel_grid.h"

namespace holo {
namespace {

// Vertices in the same cell of size `tol` become one. Exact seam duplicates
// (the HoloLens case) always share a cell; near-duplicates straddling a cell
// border are missed, which only leaves a harmless extra vertex. The welded
// vertices are numbered in the order the triangles first use them, unused
// ones dropped: the order every later filter keeps, so a scan with nothing
// to remove is not rebuilt again (at 3 million triangles a copy is 0.2 s).
// In place: a kept triangle moves only down its arrays; the vertices are
// gathered anew (a triangle may use one that lies before a later-numbered one).
void weld(Mesh& m, float tol, CleanStats& st) {
  std::vector<uint32_t> first;  // each vertex's cell, as the cell's first vertex
  if (tol > 0) {
    first = voxel_first_point(m.vertices, tol);
  } else {
    first.resize(m.vertices.size());
    std::iota(first.begin(), first.end(), 0);
  }
  std::vector<uint32_t> number(m.vertices.size(), UINT32_MAX);  // a cell's welded vertex
  std::vector<Vec3> vertices;
  vertices.reserve(m.vertices.size());
  const bool sourced = !m.triangle_source.empty();
  if (!sourced) m.triangle_source.resize(m.triangles.size());
  size_t w = 0;
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const Tri c{first[m.triangles[t][0]], first[m.triangles[t][1]], first[m.triangles[t][2]]};
    const Vec3 &a = m.vertices[c[0]], &b = m.vertices[c[1]], &d = m.vertices[c[2]];
    if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2] ||
        (b - a).cross(d - a).squaredNorm() == 0.0f) {
      ++st.degenerate_triangles;
      continue;
    }
    Tri f;
    for (size_t k = 0; k < 3; ++k) {
      uint32_t& n = number[c[k]];
      if (n == UINT32_MAX) {
        n = uint32_t(vertices.size());
        vertices.push_back(m.vertices[c[k]]);
      }
      f[k] = n;
    }
    m.triangles[w] = f;
    m.triangle_group[w] = m.triangle_group[t];
    m.triangle_source[w] = sourced ? m.triangle_source[t] : uint32_t(t);
    ++w;
  }
  m.triangles.resize(w);
  m.triangle_group.resize(w);
  m.triangle_source.resize(w);
  m.vertices = std::move(vertices);
}

// Keeps the triangles for which keep[t] is true, in place, and drops the
// vertices no kept triangle uses (the rest numbered in the order the kept
// triangles use them, as weld numbers them). In place: a filtered copy of 3
// million triangles took 50 ms, most of it faulting in the copy's pages.
void keep_triangles(Mesh& m, const std::vector<char>& keep) {
  const size_t n = m.triangles.size();
  if (m.triangle_source.empty()) {
    m.triangle_source.resize(n);
    std::iota(m.triangle_source.begin(), m.triangle_source.end(), 0u);
  }
  std::vector<uint32_t> remap(m.vertices.size(), UINT32_MAX);
  std::vector<Vec3> vertices;
  vertices.reserve(m.vertices.size());
  size_t w = 0;
  for (size_t t = 0; t < n; ++t) {
    if (!keep[t]) continue;
    Tri f;
    for (int k = 0; k < 3; ++k) {
      uint32_t& r = remap[m.triangles[t][k]];
      if (r == UINT32_MAX) {
        r = uint32_t(vertices.size());
        vertices.push_back(m.vertices[m.triangles[t][k]]);
      }
      f[k] = r;
    }
    m.triangles[w] = f;
    m.triangle_group[w] = m.triangle_group[t];
    m.triangle_source[w] = m.triangle_source[t];
    ++w;
  }
  m.triangles.resize(w);
  m.triangle_group.resize(w);
  m.triangle_source.resize(w);
  m.vertices = std::move(vertices);
}

// Connected pieces of the mesh: each vertex's piece, and each piece's area.
struct Pieces {
  std::vector<uint32_t> of_vertex;
  std::vector<double> area;
  size_t count() const { return area.size(); }
};

Pieces find_pieces(const Mesh& m) {
  UnionFind uf(m.vertices.size());
  for (const Tri& f : m.triangles) {
    uf.unite_low(f[0], f[1]);
    uf.unite_low(f[1], f[2]);
  }
  Pieces p;
  p.of_vertex.resize(m.vertices.size());
  // Pieces numbered in the order their first vertex comes (a root's number
  // in a dense array: no hashing per vertex).
  std::vector<uint32_t> id(m.vertices.size(), UINT32_MAX);
  uint32_t pieces = 0;
  for (uint32_t v = 0; v < m.vertices.size(); ++v) {
    uint32_t& n = id[uf.find(v)];
    if (n == UINT32_MAX) n = pieces++;
    p.of_vertex[v] = n;
  }
  p.area.assign(pieces, 0.0);
  for (size_t t = 0; t < m.triangles.size(); ++t)
    p.area[p.of_vertex[m.triangles[t][0]]] += 0.5 * m.face_cross(t).norm();
  return p;
}

// For each small piece, the pieces that come within `isolation` of it (a voxel
// apart at most).
std::vector<std::vector<uint32_t>> near_pieces(const Mesh& m, const Pieces& pc,
                                               const std::vector<char>& drop, double isolation,
                                               double max_isolated_area) {
  const float inv = float(1.0 / isolation);
  std::unordered_map<uint64_t, std::vector<uint32_t>> pieces_in;  // voxel -> pieces
  pieces_in.reserve(m.vertices.size() / 8);
  // The vertices come in the order the triangles use them: most lie in the
  // voxel and piece of the one before, which is listed already.
  uint64_t last_key = UINT64_MAX;
  uint32_t last_piece = UINT32_MAX;
  for (uint32_t v = 0; v < m.vertices.size(); ++v) {
    const uint32_t c = pc.of_vertex[v];
    if (drop[c]) continue;
    const uint64_t key = voxel_key(m.vertices[v], inv);
    if (key == last_key && c == last_piece) continue;
    last_key = key, last_piece = c;
    auto& list = pieces_in[key];
    if (std::find(list.begin(), list.end(), c) == list.end()) list.push_back(c);
  }
  std::vector<std::vector<uint32_t>> near(pc.count());
  for (const auto& [key, list] : pieces_in) {
    bool small = false;
    for (uint32_t c : list) small |= pc.area[c] < max_isolated_area;
    if (!small) continue;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = pieces_in.find(voxel_neighbour(key, dx, dy, dz));
          if (it == pieces_in.end()) continue;
          for (uint32_t a : list)
            for (uint32_t b : it->second)
              if (a != b && pc.area[a] < max_isolated_area) near[a].push_back(b);
        }
  }
  return near;
}

// Hallucinations float: a small piece is kept only if it is connected to a
// large piece through a chain of pieces that come within `isolation` of each
// other (a table leg touches the floor, clutter touches the table). Floating
// fragments, alone or in clusters, are not. Marks them with drop = 2.
void mark_isolated(const Mesh& m, const Pieces& pc, std::vector<char>& drop, double isolation,
                   double max_isolated_area, CleanStats& st) {
  const auto near = near_pieces(m, pc, drop, isolation, max_isolated_area);
  const size_t nc = pc.count();
  std::vector<char> anchored(nc, 0);
  std::vector<uint32_t> queue;
  for (uint32_t c = 0; c < nc; ++c)
    if (!drop[c] && pc.area[c] >= max_isolated_area) {
      anchored[c] = 1;
      queue.push_back(c);
    }
  if (queue.empty() && nc > 0) {  // a scan of small pieces only: trust the largest
    const uint32_t big =
        uint32_t(std::max_element(pc.area.begin(), pc.area.end()) - pc.area.begin());
    anchored[big] = 1;
    queue.push_back(big);
  }
  // near[] holds small -> any edges; walk them backwards from the anchors.
  std::vector<std::vector<uint32_t>> reached_by(nc);
  for (uint32_t a = 0; a < nc; ++a)
    for (uint32_t b : near[a]) reached_by[b].push_back(a);
  while (!queue.empty()) {
    const uint32_t c = queue.back();
    queue.pop_back();
    for (uint32_t s : reached_by[c])
      if (!anchored[s]) {
        anchored[s] = 1;
        queue.push_back(s);
      }
  }
  for (uint32_t c = 0; c < nc; ++c)
    if (!drop[c] && !anchored[c]) {
      drop[c] = 2;
      ++st.isolated_pieces;
    }
}

void remove_pieces(Mesh& m, const CleanOptions& o, CleanStats& st) {
  const Pieces pc = find_pieces(m);
  std::vector<char> drop(pc.count(), 0);  // 1: too small, 2: isolated
  for (size_t c = 0; c < pc.count(); ++c)
    if (pc.area[c] < o.min_piece_area) {
      drop[c] = 1;
      ++st.small_pieces;
    }
  if (o.isolation > 0) mark_isolated(m, pc, drop, o.isolation, o.max_isolated_area, st);
  std::vector<char> keep(m.triangles.size(), 1);
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const char d = drop[pc.of_vertex[m.triangles[t][0]]];
    if (d == 1) ++st.small_piece_triangles;
    if (d == 2) ++st.isolated_piece_triangles;
    keep[t] = d == 0;
  }
  // The welded mesh is numbered in use order already: nothing to do when all stay.
  if (std::find(keep.begin(), keep.end(), char(0)) != keep.end()) keep_triangles(m, keep);
}

// PCL's statistical outlier removal on voxel centroids (not on every vertex:
// HoloLens vertex density varies 10x, and the voxels bound the cost). A
// triangle goes when all three of its vertices lie in outlier voxels.
void remove_outliers(Mesh& m, int k, double std_mul, float voxel, CleanStats& st) {
  size_t nvox = 0;
  // Voxels of the mesh's own frame, not the file's axes: turned or moved, a
  // scan loses the same outliers.
  // Turned a vertex at a time: a turned copy of the vertices would be the
  // clean stage's peak (18 MB at 3 M triangles).
  const PlanFrame::Turn turn = mesh_plan_frame(m).turn();
  const float inv = 1.0f / voxel;
  std::vector<uint64_t> keys(m.vertices.size());
  for (size_t v = 0; v < keys.size(); ++v) keys[v] = voxel_key(turn(m.vertices[v]), inv);
  const std::vector<uint32_t> vox = voxel_numbers(std::move(keys), &nvox);
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->resize(nvox);
  std::vector<uint32_t> n(nvox, 0);
  for (auto& p : *cloud) p.x = p.y = p.z = 0;
  for (size_t v = 0; v < m.vertices.size(); ++v) {
    auto& p = (*cloud)[vox[v]];
    p.x += m.vertices[v].x();
    p.y += m.vertices[v].y();
    p.z += m.vertices[v].z();
    ++n[vox[v]];
  }
  for (size_t i = 0; i < nvox; ++i) {
    auto& p = (*cloud)[i];
    p.x /= float(n[i]);
    p.y /= float(n[i]);
    p.z /= float(n[i]);
  }
  if (nvox <= size_t(k) + 1) return;
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor(true);
  sor.setInputCloud(cloud);
  sor.setMeanK(k);
  sor.setStddevMulThresh(std_mul);
  pcl::Indices kept;
  sor.filter(kept);
  std::vector<char> outlier(nvox, 1);
  for (int i : kept) outlier[size_t(i)] = 0;
  std::vector<char> keep(m.triangles.size(), 1);
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const Tri& f = m.triangles[t];
    if (outlier[vox[f[0]]] && outlier[vox[f[1]]] && outlier[vox[f[2]]]) {
      keep[t] = 0;
      ++st.outlier_triangles;
    }
  }
  if (st.outlier_triangles) keep_triangles(m, keep);
}

void run_clean(const PipelineData& in, const CleanOptions& o, CleanOut& out,
               const StageContext& ctx) {
  // In a single pass the import's scan is taken and cleaned where it lies;
  // else a copy is (the import's stays for a re-run with other settings).
  const std::shared_ptr<Scan> taken = ctx.take_scan ? ctx.take_scan() : nullptr;
  const Scan& scan = taken ? *taken : in.get<ImportOut>().scan();
  CleanStats& st = out.stats;
  if (scan.is_point_cloud()) return;  // nothing to weld; sample takes the points as they are
  st.triangles_in = scan.mesh.triangle_count();
  st.vertices_in = scan.mesh.vertex_count();
  if (taken)
    out.mesh = std::move(taken->mesh);
  else
    out.mesh = scan.mesh;
  weld(out.mesh, float(o.weld), st);
  st.vertices_out = out.mesh.vertex_count();
  ctx.step(0.3);
  remove_pieces(out.mesh, o, st);
  ctx.step(0.6);
  if (o.sor_k > 0 && !out.mesh.empty())
    remove_outliers(out.mesh, o.sor_k, o.sor_std, float(o.sor_voxel), st);
  st.triangles_out = out.mesh.triangle_count();
  if (out.mesh.empty()) ctx.fail("nothing left after cleaning: every piece was removed");
}

void report_clean(const Pipeline&, const CleanOut& out, nlohmann::json& j) {
  const CleanStats& c = out.stats;
  j["clean"] = {{"triangles_in", c.triangles_in},
                {"triangles_out", c.triangles_out},
                {"vertices_in", c.vertices_in},
                {"vertices_welded", c.vertices_out},
                {"degenerate_triangles", c.degenerate_triangles},
                {"small_pieces", c.small_pieces},
                {"isolated_pieces", c.isolated_pieces},
                {"isolated_piece_triangles", c.isolated_piece_triangles},
                {"outlier_triangles", c.outlier_triangles}};
}

void summarise_clean(const Pipeline&, const CleanOut& out, std::vector<SummaryLine>& lines) {
  const CleanStats& c = out.stats;
  lines.push_back({"clean", std::to_string(c.triangles_in) + " -> " +
                                std::to_string(c.triangles_out) + " triangles (" +
                                std::to_string(c.isolated_pieces) + " isolated pieces removed)"});
}

void write_clean(const Pipeline&, const CleanOut& out, OutputFiles& files) {
  if (!out.mesh.empty()) files.intermediate("clean.ply", [&] { return ply_mesh(out.mesh); });
}

void show_clean(const Pipeline&, const CleanOut& out, Display& d) {
  d.mesh({.key = "clean", .mesh = &out.mesh, .scan_surface = true});
}

const OptionTable<CleanOptions>& clean_options() {
  using O = CleanOptions;
  static const OptionTable<O> t(
      "clean",
      {
          opt::real(&O::weld, "weld", "Weld tolerance", "m", 0, 0.01,
                    "vertices closer than this are merged (HoloLens duplicates chunk seams)"),
          opt::real(&O::min_piece_area, "min_piece_area", "Min piece area", "m2", 0, 5,
                    "connected pieces with less surface than this are removed"),
          opt::real(&O::isolation, "isolation", "Isolation distance", "m", 0, 2,
                    "a small piece not within this of a chain of pieces reaching a large one is "
                    "a hallucination (0: off)"),
          opt::real(&O::max_isolated_area, "max_isolated_area", "Max isolated area", "m2", 0, 20,
                    "pieces larger than this are never removed as isolated"),
          opt::integer(&O::sor_k, "sor_k", "Outlier neighbours", 0, 64,
                       "neighbours for the statistical outlier filter (0: off)"),
          opt::real(&O::sor_std, "sor_std", "Outlier std-dev factor", "", 0.5, 20,
                    "voxels whose mean neighbour distance exceeds mean + this many std-devs go"),
          opt::real(&O::sor_voxel, "sor_voxel", "Outlier voxel", "m", 0.01, 0.5,
                    "voxel size the outlier filter works on"),
      });
  return t;
}

}  // namespace

StageDef clean_stage() {
  return Stage<CleanOptions, CleanOut>("clean", "Clean", clean_options(), run_clean)
      .about(
          "Welds the seams between chunks and removes small or isolated pieces and outliers "
          "(hallucinations).")
      .report(report_clean)
      .summary(summarise_clean)
      .files(write_clean)
      .display(show_clean);
}

}  // namespace holo
