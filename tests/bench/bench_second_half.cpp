// The second half of the pipeline (patches .. final), each stage through the
// pipeline, with the plain library way as the baseline in the same run:
// interior points by CGAL's AABB tree and inside test on the shell mesh, object
// clustering on the full-resolution samples, convex hulls through PCL.
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <benchmark/benchmark.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/surface/convex_hull.h>

#include "bench_rooms.h"
#include "polygon2d.h"
#include "stages/align_stage.h"
#include "stages/downsample_stage.h"
#include "stages/final_stage.h"
#include "stages/interior_stage.h"
#include "stages/objects_stage.h"
#include "stages/shell_stage.h"
#include "stages/stage.h"

namespace holo::bench {
namespace {

void BM_Patches(benchmark::State& st) {
  stage_bench(st, "patches");
}
void BM_Shell(benchmark::State& st) {
  stage_bench(st, "shell");
}
void BM_Shell_PolyFit(benchmark::State& st) {
  stage_bench(st, "shell", {{"shell.method", "polyfit"}});
}
void BM_Interior_Ours(benchmark::State& st) {
  stage_bench(st, "interior");
}
void BM_Objects_Ours(benchmark::State& st) {
  stage_bench(st, "objects");
}
void BM_Meshes_Convex_CGAL(benchmark::State& st) {
  stage_bench(st, "meshes", {{"meshes.method", "convex"}});
}
void BM_Meshes_Scan(benchmark::State& st) {
  stage_bench(st, "meshes", {{"meshes.method", "scan"}});
}
void BM_Final(benchmark::State& st) {
  stage_bench(st, "final");
}

// Baseline: the general way to find points inside a mesh and away from it.
void BM_Interior_CGALAabb(benchmark::State& st) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using SM = CGAL::Surface_mesh<K::Point_3>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<SM>>>;
  Pipeline& p = room_pipeline(size_t(st.range(0)), "final");
  const Pipeline& d = p;
  const double dist = p.params().get("interior.distance");
  SM sm;
  std::vector<SM::Vertex_index> vs;
  for (const Vec3& v : d.get<ShellOut>().mesh.vertices)
    vs.push_back(sm.add_vertex(K::Point_3(v.x(), v.y(), v.z())));
  for (const Tri& t : d.get<ShellOut>().mesh.triangles) sm.add_face(vs[t[0]], vs[t[1]], vs[t[2]]);
  size_t kept = 0;
  for (auto _ : st) {
    Tree tree(faces(sm).first, faces(sm).second, sm);
    tree.accelerate_distance_queries();
    CGAL::Side_of_triangle_mesh<SM, K> inside(tree);
    kept = 0;
    for (const Vec3& q : d.get<DownsampleOut>().cloud.positions) {
      const K::Point_3 pt(q.x(), q.y(), q.z());
      if (inside(pt) == CGAL::ON_BOUNDED_SIDE && tree.squared_distance(pt) > dist * dist) ++kept;
    }
    benchmark::DoNotOptimize(kept);
  }
  st.counters["kept"] = double(kept);
  st.counters["ours_kept"] = double(d.get<InteriorOut>().points.size());
}

// Baseline: clustering the full-resolution samples instead of the voxel grid.
void BM_Objects_PCLOnSamples(benchmark::State& st) {
  Pipeline& p = room_pipeline(size_t(st.range(0)), "final");
  const Pipeline& d = p;
  const ShellOut& s = d.get<ShellOut>();
  const double dist = p.params().get("interior.distance");
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const Vec3& q : d.get<AlignOut>().cloud.positions)
    if (q.y() > s.floor_y + dist && q.y() < s.ceiling_y - dist &&
        point_in_ring(s.polygon, V2(q.x(), q.z())) &&
        distance_to_ring(s.polygon, V2(q.x(), q.z())) > dist)
      cloud->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  size_t clusters = 0;
  for (auto _ : st) {
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    tree->setInputCloud(cloud);
    std::vector<pcl::PointIndices> out;
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
    ec.setClusterTolerance(p.params().get("objects.tolerance"));
    ec.setMinClusterSize(p.params().get_int("objects.min_points"));
    ec.setSearchMethod(tree);
    ec.setInputCloud(cloud);
    ec.extract(out);
    clusters = out.size();
  }
  st.counters["points"] = double(cloud->size());
  st.counters["objects"] = double(clusters);
}

// Baseline: the object hulls through PCL's ConvexHull (qhull).
void BM_Meshes_Convex_PCL(benchmark::State& st) {
  Pipeline& p = room_pipeline(size_t(st.range(0)), "final");
  const Pipeline& d = p;
  for (auto _ : st) {
    size_t tris = 0;
    for (const auto& o : d.get<ObjectsOut>().objects) {
      pcl::PointCloud<pcl::PointXYZ>::Ptr c(new pcl::PointCloud<pcl::PointXYZ>);
      for (uint32_t i : o.points)
        c->push_back(pcl::PointXYZ(d.get<DownsampleOut>().cloud.positions[i].x(),
                                   d.get<DownsampleOut>().cloud.positions[i].y(),
                                   d.get<DownsampleOut>().cloud.positions[i].z()));
      pcl::ConvexHull<pcl::PointXYZ> hull;
      hull.setInputCloud(c);
      hull.setDimension(3);
      pcl::PointCloud<pcl::PointXYZ> pts;
      std::vector<pcl::Vertices> polys;
      hull.reconstruct(pts, polys);
      tris += polys.size();
    }
    benchmark::DoNotOptimize(tris);
  }
}

// The target: the whole pipeline, import to final model, on a fresh pipeline.
void BM_RunAll(benchmark::State& st) {
  const std::string& f = room_file(size_t(st.range(0)));
  for (auto _ : st) {
    Pipeline p;
    p.set_scan_path(f);
    p.run_all();
    benchmark::DoNotOptimize(p.get<FinalOut>().model.triangle_count());
  }
}

#define SIZES Unit(benchmark::kMillisecond)->Arg(30000)->Arg(300000)->Arg(2000000)->UseRealTime()
BENCHMARK(BM_Patches)->SIZES;
BENCHMARK(BM_Shell)->SIZES;
BENCHMARK(BM_Shell_PolyFit)->SIZES;
BENCHMARK(BM_Interior_Ours)->SIZES;
BENCHMARK(BM_Interior_CGALAabb)->SIZES;
BENCHMARK(BM_Objects_Ours)->SIZES;
BENCHMARK(BM_Objects_PCLOnSamples)->SIZES;
BENCHMARK(BM_Meshes_Convex_CGAL)->SIZES;
BENCHMARK(BM_Meshes_Convex_PCL)->SIZES;
BENCHMARK(BM_Meshes_Scan)->SIZES;
BENCHMARK(BM_Final)->SIZES;
BENCHMARK(BM_RunAll)->SIZES;

}  // namespace
}  // namespace holo::bench
