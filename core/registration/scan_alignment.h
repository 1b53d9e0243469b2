// Two scans of one room brought into one frame: the rigid move in the plan
// (a turn about +Y and a shift) that takes scan A's coordinates to scan B's.
// Both scans are levelled and turned to their walls by the align stage (room
// frame), so the walls of A and B agree up to a quarter turn: each of the four
// is refined by ICP (PCL, 2-D: x and z) on the vertical surfaces of the two
// downsampled clouds, and the one that fits best wins.
#pragma once

#include <string>

#include "geometry.h"

namespace holo {

class Pipeline;

// x' = x cos(yaw) + z sin(yaw) + tx, y' = y + ty, z' = z cos(yaw) - x sin(yaw) + tz:
// the yaw about +Y applied first (`holorecon align`'s T.json).
struct PlanMove {
  double yaw_deg = 0;
  Vec3d translation = Vec3d::Zero();
  Vec3d apply(const Vec3d& p) const;
};

struct ScanAlignment {
  PlanMove move;            // A's scan frame -> B's scan frame
  double rms = 0;           // m: the fitted surfaces' distance, root mean square (ICP inliers)
  double inlier_share = 0;  // of A's vertical points, those within icp_max_distance of B's
};

struct AlignmentOptions {
  double icp_max_distance = 0.3;  // m: farther point pairs are not matched
  double inlier_distance = 0.05;  // m: what counts as fitted, for the share
  int iterations = 60;
};

// `a` and `b` have run to the downsample stage at least (in the room frame).
// Throws holo::Error when a scan has too few vertical surfaces to fit.
ScanAlignment align_scans(const Pipeline& a, const Pipeline& b, const AlignmentOptions& o = {});

}  // namespace holo
