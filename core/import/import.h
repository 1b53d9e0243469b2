// Reading scans from disk. The format is chosen by the file extension.
#pragma once

#include <string>
#include <string_view>

#include "geometry.h"

namespace holo {

// What an input file held: a triangle mesh, or (PLY/PCD without faces) a point cloud.
struct Scan {
  std::string path;
  std::string format;                   // "obj", "room", "ply", "pcd"
  Mesh mesh;                            // empty for point-cloud inputs
  PointCloud points;                    // filled only for point-cloud inputs
  size_t dropped_nonfinite_points = 0;  // point clouds only: NaN entries of organised clouds
  // Subtracted from every coordinate when the file's lie far from the origin
  // (Recentre); the final export adds it back. Zero for HoloLens scans.
  Vec3d offset = Vec3d::Zero();

  bool is_point_cloud() const { return mesh.empty() && !points.empty(); }
};

// Coordinates far from the origin (a georeferenced scan, 1000 km out) keep
// only decimetres in float and make every grid of the stages huge. The first
// vertex decides: beyond kFar metres, its whole metres become an offset that
// is subtracted, in double, from every vertex as it is read.
struct Recentre {
  static constexpr double kFar = 1000;
  Vec3d offset = Vec3d::Zero();
  bool decided = false;
  Vec3d operator()(const Vec3d& p) {
    if (!decided) {
      decided = true;
      if (p.allFinite() && p.cwiseAbs().maxCoeff() > kFar) offset = p.array().round().matrix();
    }
    return p - offset;
  }
};

// Finite and within float range: a coordinate the readers can store.
inline bool fits_float(const Vec3d& p) {
  return p.allFinite() && p.cwiseAbs().maxCoeff() < 3e38;
}

// The scan's fingerprint from its mesh's or points' content: the same scan
// gives the same number on every run and machine (the IFC ids' seed).
uint64_t content_seed(const Mesh& mesh, const PointCloud& points);

// Reads OBJ, .room, PLY or PCD. Throws InputError naming the file and the
// line or byte offset of the first problem.
Scan load_scan(const std::string& path);

// Format-specific readers; `text`/`bytes` is the whole file, `path` is used in messages.
// `offset`, when given, receives the Recentre offset applied.
// How a large OBJ is parsed on several cores: `threads` 0 for worker_threads(), 1
// for one pass; a piece per `piece_bytes` at most (below that a thread costs
// more than it saves).
struct ObjThreads {
  unsigned threads = 0;
  size_t piece_bytes = size_t(4) << 20;
  // read_obj reads the file this much at a time (twice: it is not held
  // whole), a piece per thread in each block...
  size_t block_bytes = size_t(16) << 20;
  // ...when it is larger than this; a smaller one is held whole and read once.
  size_t whole_bytes = size_t(64) << 20;
};
Mesh parse_obj(std::string_view text, const std::string& path, Vec3d* offset = nullptr,
               const ObjThreads& how = {});
// The same from the file at `path`, a large one read in blocks (ObjThreads).
Mesh read_obj(const std::string& path, Vec3d* offset = nullptr, const ObjThreads& how = {});
Mesh parse_room(std::string_view bytes, const std::string& path, Vec3d* offset = nullptr);
Scan parse_ply(std::string_view bytes, const std::string& path);
Scan parse_pcd(std::string_view bytes, const std::string& path);

}  // namespace holo
