// floor: horizontal planes found by RANSAC; the floor is the lowest large one,
// the ceiling the highest one far enough above it.
#pragma once

#include <optional>
#include <vector>

#include "segment.h"

namespace holo {

struct StageDef;

struct FloorOptions {
  double normal_angle = 25;         // deg: candidate points' normals within this of up
  double inlier_normal_angle = 35;  // deg: an inlier's normal within this of the plane's
  double distance = 0.03;           // m: inlier distance
  double angle = 3;                 // deg: how far from horizontal a plane may be
  int iterations = 500;             // RANSAC iterations per plane
  int max_planes = 8;               // horizontal planes tried
  double min_area = 1.0;            // m2: smaller planes are furniture tops
  double min_share = 0.3;           // of the largest plane's area
  double min_height = 1.8;          // m: the ceiling at least this above the floor
};

struct FloorOut {
  static constexpr const char* kStage = "floor";
  std::optional<Segment> floor, ceiling;
  std::vector<Segment> horizontal;  // every horizontal plane found, lowest first (no inliers)
  // The floor and ceiling as segment labels of the downsampled cloud.
  SegmentLabels labels(size_t points) const;
};

StageDef floor_stage();

}  // namespace holo
