// Synthetic rooms for the benchmarks, generated once per size and cached on disk.
#pragma once

#include <memory>
#include <string>

#include "pipeline.h"

namespace holo::bench {

// Path of an OBJ with about `triangles` triangles (l-shape room, seed 1).
const std::string& room_file(size_t triangles);

// The same file with LF line endings: PCL 1.13's OBJReader crashes on CRLF
// files (segmentation fault seen here) and throws on Device Portal exports.
const std::string& room_file_lf(size_t triangles);

// A pipeline on that room, run up to and including `stage` (stage ids as in Pipeline::stages()).
Pipeline& room_pipeline(size_t triangles, const std::string& through_stage);

}  // namespace holo::bench
