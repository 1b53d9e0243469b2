// HoloLens vertex density is very uneven, so area-weighted sampling is the
// default; normals come from the faces because the exported vertex normals are
// unreliable.
#include <pcl/features/normal_3d_omp.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include <nlohmann/json.hpp>

#include "clean_stage.h"
#include "display.h"
#include "import_stage.h"
#include "io/output_files.h"
#include "io/ply_writer.h"
#include "sample_stage.h"
#include "stage.h"
#include "worker_threads.h"

namespace holo {
namespace {

// The draws of one triangle: splitmix64 (Steele et al. 2014) seeded by the
// seed and the triangle's index in the file, so a triangle's samples do not
// depend on which triangles before it cleaning removed (a scan moved or turned
// loses a different sliver or two, and keeps its samples everywhere else).
// Written by hand: <random>'s engines cost a 2.5 kB state per triangle.
class TriangleDraws {
 public:
  TriangleDraws(uint32_t seed, uint32_t triangle)
      : s_((uint64_t(seed) << 32 | triangle) * 0x9E3779B97F4A7C15ull) {}
  float next() {  // uniform in [0, 1)
    uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return float((z ^ (z >> 31)) >> 40) * 0x1.0p-24f;
  }

 private:
  uint64_t s_;
};

// Triangles [t0, t1)'s points, appended to `out`.
void sample_triangles(const Mesh& m, size_t t0, size_t t1, double density, uint32_t seed,
                      PointCloud& out) {
  for (size_t t = t0; t < t1; ++t) {
    const Vec3 c = m.face_cross(t);
    const float len = c.norm();
    if (len <= 0) continue;
    TriangleDraws rng(seed, m.triangle_source.empty() ? uint32_t(t) : m.triangle_source[t]);
    const double expected = 0.5 * len * density;
    size_t n = size_t(expected);
    if (rng.next() < expected - double(n)) ++n;
    const Vec3 normal = c / len;
    const Tri& f = m.triangles[t];
    const Vec3 &a = m.vertices[f[0]], &b = m.vertices[f[1]], &cc = m.vertices[f[2]];
    for (size_t k = 0; k < n; ++k) {
      // Uniform point in a triangle (Osada et al. 2002).
      const float r1 = std::sqrt(rng.next()), r2 = rng.next();
      out.push_back((1 - r1) * a + r1 * (1 - r2) * b + r1 * r2 * cc, normal);
    }
  }
}

// Each triangle draws from its own generator (its index as read), so the
// triangles split into a range per thread give the points one thread would,
// in the same order once joined.
// `area`: the mesh's (run_sample has it already: a pass over 3 M triangles is 10 ms).
void sample_area(const Mesh& m, double area, double density, uint32_t seed, PointCloud& out) {
  constexpr size_t kMinPart = 1 << 16;  // triangles: below this a thread costs more than it saves
  const size_t n = m.triangles.size();
  const size_t threads = std::max<size_t>(1, std::min<size_t>(worker_threads(), n / kMinPart));
  const size_t budget = size_t(area * density * 1.05) + 16;  // within it: see run_sample
  std::vector<PointCloud> parts(threads);
  on_threads(threads, [&](size_t k) {
    const auto [t0, t1] = part_of(n, threads, k);
    PointCloud& part = k == 0 ? out : parts[k];
    part.reserve(k == 0 ? budget : budget / threads + 16);
    sample_triangles(m, t0, t1, density, seed, part);
  });
  for (size_t k = 1; k < threads; ++k) {
    out.positions.insert(out.positions.end(), parts[k].positions.begin(), parts[k].positions.end());
    out.normals.insert(out.normals.end(), parts[k].normals.begin(), parts[k].normals.end());
  }
}

void sample_vertices(const Mesh& m, PointCloud& out) {
  std::vector<Vec3> n(m.vertices.size(), Vec3::Zero());
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const Vec3 c = m.face_cross(t);  // area-weighted
    for (uint32_t v : m.triangles[t]) n[v] += c;
  }
  out.reserve(m.vertices.size());
  for (size_t v = 0; v < m.vertices.size(); ++v) {
    const float len = n[v].norm();
    if (len > 0) out.push_back(m.vertices[v], n[v] / len);
  }
}

// Point-cloud inputs have no faces: estimate normals with PCL (k neighbours).
void estimate_normals(PointCloud& pc, int k) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->resize(pc.size());
  for (size_t i = 0; i < pc.size(); ++i)
    (*cloud)[i] = pcl::PointXYZ(pc.positions[i].x(), pc.positions[i].y(), pc.positions[i].z());
  pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(cloud);
  ne.setKSearch(k);
  pcl::PointCloud<pcl::Normal> normals;
  ne.compute(normals);
  pc.normals.resize(pc.size());
  for (size_t i = 0; i < pc.size(); ++i) {
    const auto& n = normals[i];
    pc.normals[i] =
        std::isfinite(n.normal_x) ? Vec3(n.normal_x, n.normal_y, n.normal_z) : Vec3(0, 1, 0);
  }
}

void run_sample(const PipelineData& in, const SampleOptions& o, SampleOut& out,
                const StageContext& ctx) {
  const Scan& scan = in.get<ImportOut>().scan();
  if (scan.is_point_cloud()) {
    out.cloud = scan.points;
    if (!out.cloud.has_normals()) estimate_normals(out.cloud, o.normal_k);
  } else if (o.mode == SampleOptions::Mode::kVertices) {
    sample_vertices(in.get<CleanOut>().mesh, out.cloud);
  } else {
    const Mesh& m = in.get<CleanOut>().mesh;
    const double area = m.area();
    double density = o.density;
    if (area * density > o.max_points) {
      density = o.max_points / area;
      char b[200];
      std::snprintf(b, sizeof b,
                    "the scan's surface is %.0f m2: sampled at %.3g pts/m2 instead of %g to stay "
                    "within sample.max_points (is the scan in metres?)",
                    area, density, o.density);
      ctx.warn(b);
    }
    sample_area(m, area, density, o.seed, out.cloud);
  }
  if (out.cloud.size() < 100)
    ctx.fail("only " + std::to_string(out.cloud.size()) +
             " points sampled: the scan is too small or sample.density too low");
}

void report_sample(const Pipeline&, const SampleOut& out, nlohmann::json& j) {
  j["samples"] = out.cloud.size();
}

void write_sample(const Pipeline&, const SampleOut& out, OutputFiles& files) {
  files.intermediate("sample.ply", [&] { return ply_points(out.cloud, {}); });
}

void show_sample(const Pipeline&, const SampleOut& out, Display& d) {
  d.cloud({.key = "samples", .cloud = &out.cloud, .unlabelled = PointColour::kNormal});
}

const OptionTable<SampleOptions>& sample_options() {
  using O = SampleOptions;
  static const OptionTable<O> t(
      "sample",
      {
          opt::choice(&O::mode, "mode", "Mode", {"area", "vertices"},
                      "area: uniform over the surface; vertices: the mesh vertices"),
          opt::real(&O::density, "density", "Density", "pts/m2", 10, 40000,
                    "points per square metre of surface (area mode)"),
          opt::integer(&O::seed, "seed", "Seed", 0, 1000000, "random seed of area sampling"),
          opt::integer(&O::max_points, "max_points", "Max samples", 10000, 50000000,
                       "the most points sampled: a larger surface is sampled more sparsely"),
          opt::integer(&O::normal_k, "normal_k", "Normal neighbours", 3, 100,
                       "neighbours for normals of point-cloud inputs (they have no faces)"),
      });
  return t;
}

}  // namespace

StageDef sample_stage() {
  return Stage<SampleOptions, SampleOut>("sample", "Sample points", sample_options(), run_sample)
      .about(
          "Points spread over the surface by area, with face normals: an even density whatever the "
          "triangles' sizes.")
      .report(report_sample)
      .files(write_sample)
      .display(show_sample);
}

}  // namespace holo
