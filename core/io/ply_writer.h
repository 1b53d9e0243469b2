// Binary PLY output of point clouds (coloured by segment) and meshes.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "geometry.h"

namespace holo {

using Rgb = std::array<uint8_t, 3>;

// A fixed colour per segment label (floor, ceiling, wall-1, ...); grey for none.
Rgb segment_colour(int32_t label);
// The same colours by segment id: floor, ceiling, wall-N, gap-N, object-N (grey for others).
Rgb id_colour(const std::string& id);

// Written by hand rather than with PCL's PLYWriter: it is a few lines, needs no
// copy into PCL's types, and goes through write_file_atomic.
std::string ply_points(const PointCloud& pc, const std::vector<Rgb>& colours);
std::string ply_mesh(const Mesh& m);

}  // namespace holo
