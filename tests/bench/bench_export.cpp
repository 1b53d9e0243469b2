// The exports of a finished run: the building model (IFC, through the IFC++
// module) and the headset model (glb), each written to a file as a user's
// --export does, on the synthetic rooms of 30 k, 300 k and 2 M triangles;
// once with the objects as suggested and once with every object kept (the
// most mesh an export carries).
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <filesystem>

#include "bench_rooms.h"
#include "export/pipeline_exports.h"
#include "stages/final_stage.h"
#include "stages/objects_stage.h"

namespace holo::bench {
namespace {

std::string out_path(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("holorecon-bench-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

void export_bench(benchmark::State& st, const std::string& file, bool keep_all,
                  const char* mesh_method = "convex") {
  Pipeline& p = room_pipeline(size_t(st.range(0)), "final");
  p.set_param("meshes.method", mesh_method);
  std::map<std::string, Decision> decisions;
  if (keep_all)
    for (const RoomObject& o : p.get<ObjectsOut>().objects) decisions[o.id] = Decision::kKeep;
  p.set_decisions(decisions);
  p.run_until(Pipeline::stage_index("final"));
  const std::string path = out_path(file);
  export_pipeline(p, path);  // the module loads once, as in a process's first export
  for (auto _ : st) export_pipeline(p, path);
  st.counters["bytes"] = double(std::filesystem::file_size(path));
  st.counters["model_triangles"] = double(p.get<FinalOut>().model.triangle_count());
  std::filesystem::remove(path);
}

void BM_Export_Ifc(benchmark::State& st) {
  export_bench(st, "model.ifc", false);
}
void BM_Export_Ifc_AllKept(benchmark::State& st) {
  export_bench(st, "model.ifc", true);
}
// The objects meshed from their own scan triangles: the largest meshes kept.
void BM_Export_Ifc_ScanMeshesKept(benchmark::State& st) {
  export_bench(st, "model.ifc", true, "scan");
}
void BM_Export_Glb_AllKept(benchmark::State& st) {
  export_bench(st, "model.glb", true);
}

#define SIZES Unit(benchmark::kMillisecond)->Arg(30000)->Arg(300000)->Arg(2000000)->UseRealTime()
BENCHMARK(BM_Export_Ifc)->SIZES;
BENCHMARK(BM_Export_Ifc_AllKept)->SIZES;
BENCHMARK(BM_Export_Ifc_ScanMeshesKept)->SIZES;
BENCHMARK(BM_Export_Glb_AllKept)->SIZES;

}  // namespace
}  // namespace holo::bench
