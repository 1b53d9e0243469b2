// The room's own frame: where its coordinates start and which way its walls
// run, found from the scan alone, so that moving or turning a scan moves its
// room with it and changes nothing else (every later grid, raster and bin
// lives in this frame, not at the file's zero).
#pragma once

#include <vector>

#include "geometry.h"

namespace holo {

// The turn about +Y (degrees, the convention: x' = x cos + z sin,
// z' = z cos - x sin) that lays the walls of `levelled` (samples already
// turned so up is +Y, centred on their mean) along the axes. The walls'
// direction is the weighted circular mean of four times the angle of every
// vertical surface's normal (a rectangle's four sides agree), refined in a
// narrowing window; of the four quarter turns that fit it, the one that puts
// the most third moment of the points along +x, so a turned scan picks the
// same quarter. 0 when nothing vertical was seen.
double wall_yaw_deg(const PointCloud& levelled);

// A mesh's own frame across (about +Y as the file has it): its vertices' mean
// at the origin, turned by wall_yaw_deg of its faces. The clean stage's grids
// live in it, so they too move and turn with the scan.
struct PlanFrame {
  Vec3d anchor = Vec3d::Zero();
  double yaw_deg = 0;
  // One point into the frame: the anchor taken off in double, turned in float.
  struct Turn {
    Vec3d anchor;
    float c, s;
    Vec3 operator()(const Vec3& p) const {
      const Vec3 q = (p.cast<double>() - anchor).cast<float>();
      return Vec3(q.x() * c + q.z() * s, q.y(), q.z() * c - q.x() * s);
    }
  };
  Turn turn() const;
};
PlanFrame mesh_plan_frame(const Mesh& m);

// The mean of the points, in double (a shift-covariant anchor: it moves with
// the scan, where the first vertex would move with one stray point).
Vec3d mean_position(const std::vector<Vec3>& points);

}  // namespace holo
