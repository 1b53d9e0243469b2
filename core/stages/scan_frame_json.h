// Points and segments back in the scan frame, as report.json holds them:
// the pieces several stages write the same way.
#pragma once

#include <nlohmann/json.hpp>

#include "geometry.h"
#include "segment.h"

namespace holo {

class Pipeline;

inline nlohmann::json vec_json(const Vec3d& v) {
  return {v.x(), v.y(), v.z()};
}

// A segment in the scan frame: id, plane, inliers, seen area; walls also
// their length, height and seen extent (as points at floor level).
nlohmann::json segment_json(const Pipeline& p, const Segment& s, bool excluded);

// A point on the floor of the aligned frame, (x, z), back in the scan frame.
Vec3d floor_point_in_scan(const Pipeline& p, const Eigen::Vector2d& xz);

}  // namespace holo
