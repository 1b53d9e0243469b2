// Least-squares plane through a set of points (PCA), and helpers on planes.
#pragma once

#include <vector>

#include "geometry.h"

namespace holo {

// Plane through points[idx] minimising squared distances. Needs 3+ points.
Plane fit_plane(const std::vector<Vec3>& points, const std::vector<uint32_t>& idx);

// Orients `p` so that its normal has a positive dot product with `towards`.
inline Plane oriented(Plane p, const Vec3d& towards) {
  if (p.normal.dot(towards) < 0) {
    p.normal = -p.normal;
    p.d = -p.d;
  }
  return p;
}

// Percentile (0..1) of values, by partial sort of a copy.
double percentile(std::vector<double> values, double q);

}  // namespace holo
