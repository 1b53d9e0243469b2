// Binary PLY output of point clouds (with a colour per point) and meshes.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "geometry.h"

namespace holo {

using Rgb = std::array<uint8_t, 3>;

// Written by hand rather than with PCL's PLYWriter: it is a few lines, needs no
// copy into PCL's types, and goes through write_file_atomic.
std::string ply_points(const PointCloud& pc, const std::vector<Rgb>& colours);
std::string ply_mesh(const Mesh& m);

}  // namespace holo
