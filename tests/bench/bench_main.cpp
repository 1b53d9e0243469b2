// Our stages, each timed through the pipeline (invalidate, then recompute only it).
#include <benchmark/benchmark.h>

#include "bench_rooms.h"
#include "import/import.h"
#include "io/read_file.h"
#include "stages/stage.h"
#include "stages/walls_stage.h"

namespace holo::bench {
namespace {

void BM_Import_Ours(benchmark::State& st) {
  const std::string& f = room_file(size_t(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(load_scan(f));
}
// The OBJ parse alone (the file in memory), on one thread and on every core:
// the ratio is what the pieces buy.
void obj_parse(benchmark::State& st, unsigned threads) {
  const std::string bytes = read_file_bytes(room_file(size_t(st.range(0))));
  for (auto _ : st)
    benchmark::DoNotOptimize(parse_obj(bytes, "room.obj", nullptr, {.threads = threads}));
  st.SetBytesProcessed(int64_t(st.iterations()) * int64_t(bytes.size()));
}
void BM_ObjParse_OneThread(benchmark::State& st) {
  obj_parse(st, 1);
}
void BM_ObjParse_AllCores(benchmark::State& st) {
  obj_parse(st, 0);
}
void BM_Clean(benchmark::State& st) {
  stage_bench(st, "clean");
}
void BM_Sample(benchmark::State& st) {
  stage_bench(st, "sample");
}
void BM_Align(benchmark::State& st) {
  stage_bench(st, "align");
}
void BM_Downsample_Ours(benchmark::State& st) {
  stage_bench(st, "downsample");
}
void BM_Outline(benchmark::State& st) {
  stage_bench(st, "outline");
}
void BM_Floor_Ours(benchmark::State& st) {
  stage_bench(st, "floor");
}
void BM_Walls_Ours_PCL(benchmark::State& st) {
  stage_bench(st, "walls", {{"walls.method", "pcl"}});
}
void BM_Walls_Ours_CGAL(benchmark::State& st) {
  stage_bench(st, "walls", {{"walls.method", "cgal"}});
}

// The target: import through walls on a fresh pipeline.
void BM_RunThroughWalls(benchmark::State& st) {
  const std::string& f = room_file(size_t(st.range(0)));
  for (auto _ : st) {
    Pipeline p;
    p.set_scan_path(f);
    p.run_until(Pipeline::stage_index("walls"));
    benchmark::DoNotOptimize(p.get<WallsOut>().walls.size());
  }
}

#define SIZES Unit(benchmark::kMillisecond)->Arg(30000)->Arg(300000)->Arg(2000000)->UseRealTime()
BENCHMARK(BM_Import_Ours)->SIZES;
BENCHMARK(BM_ObjParse_OneThread)->SIZES;
BENCHMARK(BM_ObjParse_AllCores)->SIZES;
BENCHMARK(BM_Clean)->SIZES;
BENCHMARK(BM_Sample)->SIZES;
BENCHMARK(BM_Align)->SIZES;
BENCHMARK(BM_Downsample_Ours)->SIZES;
BENCHMARK(BM_Outline)->SIZES;
BENCHMARK(BM_Floor_Ours)->SIZES;
BENCHMARK(BM_Walls_Ours_PCL)->SIZES;
BENCHMARK(BM_Walls_Ours_CGAL)->SIZES;
BENCHMARK(BM_RunThroughWalls)->SIZES;

}  // namespace
}  // namespace holo::bench

BENCHMARK_MAIN();
