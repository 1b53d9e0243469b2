// Voxel keys and the voxel-grid downsampling used by several stages.
#pragma once

#include <cmath>
#include <cstdint>

#include "geometry.h"

namespace holo {

// Packs the voxel of p (21 bits per axis, +-2^20 voxels around the origin)
// into one integer, so voxels can be sorted and hashed.
inline uint64_t voxel_key(const Vec3& p, float inv_leaf) {
  constexpr int64_t kOffset = 1 << 20;
  auto c = [&](float v) {
    int64_t i = int64_t(std::floor(v * inv_leaf)) + kOffset;
    return uint64_t(i < 0 ? 0 : (i >= 2 * kOffset ? 2 * kOffset - 1 : i));
  };
  return (c(p.x()) << 42) | (c(p.y()) << 21) | c(p.z());
}

// Neighbour key offset by (dx, dy, dz) voxels (no bounds check: keys near the
// 2^20 limit are kilometres from the origin).
inline uint64_t voxel_neighbour(uint64_t key, int dx, int dy, int dz) {
  return uint64_t(int64_t(key) + (int64_t(dx) << 42) + (int64_t(dy) << 21) + int64_t(dz));
}

// One point per occupied voxel: the mean of its points (and of their normals,
// renormalised). Labels are dropped. Points keep the order of their voxel keys.
//
// Written by hand: PCL's VoxelGrid gives the same centroids, but needs a copy
// into PCL's point type and is several times slower (bench_downsample).
PointCloud voxel_downsample(const PointCloud& in, float leaf);

// For each input point, the index of its voxel's point in the output of
// voxel_downsample (same ordering).
std::vector<uint32_t> voxel_assignment(const std::vector<Vec3>& points, float leaf,
                                       size_t* voxel_count = nullptr);
// The same from the points' voxel_keys (made where the points are not kept:
// turned on the fly).
std::vector<uint32_t> voxel_numbers(std::vector<uint64_t> keys, size_t* voxel_count = nullptr);

// For each input point, the lowest index of a point in its voxel: merging
// points by voxel with ids that follow the input's order (a mesh's vertices
// stay near the triangles that use them, which keeps a weld cache-friendly).
std::vector<uint32_t> voxel_first_point(const std::vector<Vec3>& points, float leaf);

}  // namespace holo
