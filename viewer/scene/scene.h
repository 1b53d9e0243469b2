// What the renderer draws: plain CPU-side items built from the pipeline's
// outputs (scene_builder), so what a stage shows is tested without GL.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry.h"

namespace holo::view {

using Rgba = std::array<uint8_t, 4>;

struct DrawItem {
  enum class Kind { kTriangles, kPoints, kLines };
  Kind kind = Kind::kTriangles;
  std::string key;      // unique in the scene: "shell/wall-1", "cloud/floor"
  std::string segment;  // segment or object id (hide, pick); "" for grid, axes, outlines
  std::vector<Vec3> positions, normals;  // scan frame; normals for triangles
  std::vector<Rgba> colors;              // one per position
  std::vector<uint32_t> indices;         // triangles (3 per face) or lines (2 per segment)
  bool ghost = false;           // drawn see-through (discarded objects, the shell over points)
  bool wireframe = false;       // edges drawn over the faces: `edges`, else every triangle's
  std::vector<uint32_t> edges;  // line pairs (a face's outline, not its triangulation)
  bool flat = true;             // flat shading (face normals), else smooth
  float point_size = 2;
  uint64_t version = 0;  // content hash: the renderer uploads an item again only when it changes
};

struct Scene {
  std::vector<DrawItem> items;
  Box3 bounds;  // of everything drawn
  Plane floor;  // scan frame, normal up (for the cutaway and the grid)
  bool has_floor = false;
  std::vector<std::string> ids;  // pick table: id i is drawn as colour i + 1
  // What the height colours span, m above the floor (lo > hi: none coloured by height).
  float height_lo = 1e30f, height_hi = -1e30f;
  int pick_index(const std::string& id) const;  // -1 if absent
};

// Fills `version` from the item's contents.
void stamp(DrawItem& item);

}  // namespace holo::view
