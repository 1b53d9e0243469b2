// clean: weld duplicated seam vertices, drop degenerate triangles, remove small
// disconnected pieces, isolated floating pieces and statistical outliers.
#pragma once

#include "geometry.h"

namespace holo {

struct StageDef;

struct CleanOptions {
  double weld = 0.0005;            // m: vertices closer than this are merged
  double min_piece_area = 0.01;    // m2: smaller connected pieces are removed
  double isolation = 0.2;          // m: hallucination test distance (0: off)
  double max_isolated_area = 1.0;  // m2: larger pieces are never removed as isolated
  int sor_k = 8;                   // outlier filter neighbours (0: off)
  double sor_std = 4.0;            // outlier filter std-dev factor
  double sor_voxel = 0.1;          // m: voxel the outlier filter works on
};

struct CleanStats {
  size_t triangles_in = 0, triangles_out = 0;
  size_t vertices_in = 0, vertices_out = 0;  // vertices_out after welding seams
  size_t degenerate_triangles = 0;           // collapsed by welding or of zero area
  size_t small_pieces = 0, small_piece_triangles = 0;
  size_t isolated_pieces = 0, isolated_piece_triangles = 0;
  size_t outlier_triangles = 0;  // removed by the statistical outlier filter
};

struct CleanOut {
  static constexpr const char* kStage = "clean";
  Mesh mesh;  // welded, without hallucinated pieces; empty for point-cloud scans
  CleanStats stats;
};

StageDef clean_stage();

}  // namespace holo
