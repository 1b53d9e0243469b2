// sample: a point cloud with normals from the cleaned mesh. HoloLens vertex
// density is very uneven, so area-weighted sampling is the default; normals
// come from the faces because the exported vertex normals are unreliable.
#include <pcl/features/normal_3d_omp.h>
#include <pcl/point_types.h>

#include <random>

#include "stage.h"

namespace holo {
namespace {

void sample_area(const Mesh& m, double density, uint32_t seed, PointCloud& out) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> U(0.0f, 1.0f);
  out.reserve(size_t(m.area() * density * 1.05) + 16);
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const Vec3 c = m.face_cross(t);
    const float len = c.norm();
    if (len <= 0) continue;
    const double expected = 0.5 * len * density;
    size_t n = size_t(expected);
    if (U(rng) < expected - double(n)) ++n;
    const Vec3 normal = c / len;
    const Tri& f = m.triangles[t];
    const Vec3 &a = m.vertices[f[0]], &b = m.vertices[f[1]], &cc = m.vertices[f[2]];
    for (size_t k = 0; k < n; ++k) {
      // Uniform point in a triangle (Osada et al. 2002).
      const float r1 = std::sqrt(U(rng)), r2 = U(rng);
      out.push_back((1 - r1) * a + r1 * (1 - r2) * b + r1 * r2 * cc, normal);
    }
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

void run_sample(PipelineData& d, const StageContext& ctx) {
  d.samples = {};
  if (d.scan.is_point_cloud()) {
    d.samples = d.scan.points;
    if (!d.samples.has_normals())
      estimate_normals(d.samples, ctx.params.get_int("sample.normal_k"));
  } else if (ctx.params.get_choice("sample.mode") == "vertices") {
    sample_vertices(d.mesh, d.samples);
  } else {
    sample_area(d.mesh, ctx.p("density"), uint32_t(ctx.p("seed")), d.samples);
  }
  if (d.samples.size() < 100)
    ctx.fail("only " + std::to_string(d.samples.size()) +
             " points sampled: the scan is too small or sample.density too low");
}

}  // namespace

StageDef sample_stage() {
  return {"sample",
          "Sample points",
          {
              choice_param("sample.mode", "Mode", {"area", "vertices"}, 0,
                           "area: uniform over the surface; vertices: the mesh vertices"),
              real_param("sample.density", "Density", "pts/m2", 10, 40000, 1000,
                         "points per square metre of surface (area mode)"),
              int_param("sample.seed", "Seed", 0, 1000000, 1, "random seed of area sampling"),
              int_param("sample.normal_k", "Normal neighbours", 3, 100, 16,
                        "neighbours for normals of point-cloud inputs (they have no faces)"),
          },
          run_sample};
}

}  // namespace holo
