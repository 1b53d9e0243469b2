// Planar segments (floor, ceiling, walls) and which segment each point of the
// downsampled cloud belongs to. The floor stage makes the floor and ceiling,
// the walls stage the walls; everything else reads them.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry.h"

namespace holo {

enum class SegmentKind { kFloor, kCeiling, kWall };

// A planar segment. Walls that failed validation are kept apart with the
// reason (WallsOut::rejected), never as a kind of their own.
struct Segment {
  std::string id;  // "floor", "ceiling", "wall-N": stable across identical runs
  SegmentKind kind = SegmentKind::kWall;
  Plane plane;                             // aligned frame, unit normal into the room
  std::vector<uint32_t> inliers;           // indices into DownsampleOut::cloud
  double length = 0, height = 0;           // walls: extent along the wall and vertically, m
  double area = 0;                         // m2 seen (inliers times voxel area)
  Eigen::Vector2d start{0, 0}, end{0, 0};  // walls: ends of the seen extent, aligned (x, z)

  // Height of a horizontal segment's plane in the aligned frame.
  double level() const { return -plane.d / plane.normal.y(); }
};

// Per point of a cloud, the segment it is an inlier of: an index into `ids`,
// or kNone. The one definition of segment labels: built from the segments
// wherever labels are needed (display, PolyFit, files), never stored by a stage.
struct SegmentLabels {
  static constexpr int32_t kNone = -1;
  std::vector<std::string> ids;
  std::vector<int32_t> of_point;

  explicit SegmentLabels(size_t points) : of_point(points, kNone) {}
  // Appends the segment's id and labels its inliers with it.
  void add(const Segment& s);
  bool labelled(size_t point) const { return of_point[point] != kNone; }
  // The id of the point's segment, or "" for none.
  const std::string& id_of(size_t point) const;
};

}  // namespace holo
