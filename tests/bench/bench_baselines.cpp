// Baselines: the same steps done the plain library way, in the same run.
#include <benchmark/benchmark.h>
#include <pcl/ModelCoefficients.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/io/obj_io.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPolyData.h>

#include <cmath>

#include "bench_rooms.h"
#include "pcl_plain_loop.h"
#include "stages/align_stage.h"
#include "stages/downsample_stage.h"

namespace holo::bench {
namespace {

void BM_Import_PCL(benchmark::State& st) {
  const std::string& f = room_file_lf(size_t(st.range(0)));
  for (auto _ : st) {
    pcl::PolygonMesh m;
    try {
      pcl::io::loadOBJFile(f, m);
    } catch (const std::exception& e) {
      // Seen here: PCL 1.13's OBJReader throws std::length_error on Device Portal exports.
      st.SkipWithError((std::string("PCL OBJReader threw: ") + e.what()).c_str());
      break;
    }
    benchmark::DoNotOptimize(m.polygons.size());
  }
}

void BM_Import_VTK(benchmark::State& st) {
  const std::string& f = room_file_lf(size_t(st.range(0)));
  for (auto _ : st) {
    vtkNew<vtkOBJReader> r;
    r->SetFileName(f.c_str());
    r->Update();
    benchmark::DoNotOptimize(r->GetOutput()->GetNumberOfCells());
  }
}

pcl::PointCloud<pcl::PointNormal>::Ptr aligned_cloud(size_t n) {
  const Pipeline& d = room_pipeline(n, "align");
  pcl::PointCloud<pcl::PointNormal>::Ptr c(new pcl::PointCloud<pcl::PointNormal>);
  c->resize(d.get<AlignOut>().cloud.size());
  for (size_t i = 0; i < d.get<AlignOut>().cloud.size(); ++i) {
    auto& p = (*c)[i];
    p.x = d.get<AlignOut>().cloud.positions[i].x();
    p.y = d.get<AlignOut>().cloud.positions[i].y();
    p.z = d.get<AlignOut>().cloud.positions[i].z();
    p.normal_x = d.get<AlignOut>().cloud.normals[i].x();
    p.normal_y = d.get<AlignOut>().cloud.normals[i].y();
    p.normal_z = d.get<AlignOut>().cloud.normals[i].z();
  }
  return c;
}

// PCL's VoxelGrid on the same cloud and leaf (including the copy into PCL's type).
void BM_Downsample_PCL(benchmark::State& st) {
  const size_t n = size_t(st.range(0));
  const float leaf = float(room_pipeline(n, "align").params().get("downsample.voxel"));
  const auto cloud = aligned_cloud(n);
  for (auto _ : st) {
    pcl::VoxelGrid<pcl::PointNormal> vg;
    vg.setInputCloud(cloud);
    vg.setLeafSize(leaf, leaf, leaf);
    pcl::PointCloud<pcl::PointNormal> out;
    vg.filter(out);
    benchmark::DoNotOptimize(out.size());
  }
}

pcl::PointCloud<pcl::PointXYZ>::Ptr down_cloud(size_t n) {
  const Pipeline& d = room_pipeline(n, "downsample");
  pcl::PointCloud<pcl::PointXYZ>::Ptr c(new pcl::PointCloud<pcl::PointXYZ>);
  for (const Vec3& p : d.get<DownsampleOut>().cloud.positions)
    c->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  return c;
}

void BM_Floor_PCLPlainLoop(benchmark::State& st) {
  const auto cloud = down_cloud(size_t(st.range(0)));
  for (auto _ : st)
    benchmark::DoNotOptimize(sac_loop(cloud, pcl::SACMODEL_PERPENDICULAR_PLANE, 600, 8));
}

void BM_Walls_PCLPlainLoop(benchmark::State& st) {
  const auto cloud = down_cloud(size_t(st.range(0)));
  size_t planes = 0;
  for (auto _ : st) planes = sac_loop(cloud, pcl::SACMODEL_PARALLEL_PLANE, 40, 40);
  st.counters["planes"] = double(planes);
}

#define SIZES Unit(benchmark::kMillisecond)->Arg(30000)->Arg(300000)->Arg(2000000)->UseRealTime()
BENCHMARK(BM_Import_PCL)->SIZES;
BENCHMARK(BM_Import_VTK)->SIZES;
BENCHMARK(BM_Downsample_PCL)->SIZES;
BENCHMARK(BM_Floor_PCLPlainLoop)->SIZES;
BENCHMARK(BM_Walls_PCLPlainLoop)->SIZES;

}  // namespace
}  // namespace holo::bench
