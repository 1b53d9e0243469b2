// Synthetic rooms for the benchmarks, generated once per size and cached on disk.
#pragma once

#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "pipeline.h"

namespace holo::bench {

// Path of an OBJ with about `triangles` triangles (l-shape room, seed 1).
const std::string& room_file(size_t triangles);

// The same file with LF line endings: PCL 1.13's OBJReader crashes on CRLF
// files (segmentation fault seen here) and throws on Device Portal exports.
const std::string& room_file_lf(size_t triangles);

// A pipeline on that room, run up to and including `stage` (stage ids as in Pipeline::stages()).
Pipeline& room_pipeline(size_t triangles, const std::string& through_stage);

// Times one stage through the pipeline on the room of st.range(0) triangles:
// the stages before it run once, then each iteration invalidates and reruns it.
// `sets` are parameter values for this benchmark only.
void stage_bench(benchmark::State& st, const std::string& stage,
                 const std::vector<std::pair<std::string, std::string>>& sets = {});

}  // namespace holo::bench
