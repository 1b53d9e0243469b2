// Reading scans from disk. The format is chosen by the file extension.
#pragma once

#include <string>

#include "geometry.h"

namespace holo {

// What an input file held: a triangle mesh, or (PLY/PCD without faces) a point cloud.
struct Scan {
  std::string path;
  std::string format;                   // "obj", "room", "ply", "pcd"
  Mesh mesh;                            // empty for point-cloud inputs
  PointCloud points;                    // filled only for point-cloud inputs
  size_t dropped_nonfinite_points = 0;  // point clouds only: NaN entries of organised clouds

  bool is_point_cloud() const { return mesh.empty() && !points.empty(); }
};

// Reads OBJ, .room, PLY or PCD. Throws InputError naming the file and the
// line or byte offset of the first problem.
Scan load_scan(const std::string& path);

// Format-specific readers; `text`/`bytes` is the whole file, `path` is used in messages.
Mesh parse_obj(const std::string& text, const std::string& path);
Mesh parse_room(const std::string& bytes, const std::string& path);
Scan parse_ply(const std::string& bytes, const std::string& path);
Scan parse_pcd(const std::string& bytes, const std::string& path);

// Reads a whole file into memory; throws InputError if it cannot.
std::string read_file_bytes(const std::string& path);

}  // namespace holo
