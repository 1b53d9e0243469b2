// The concave outline (alpha shape) of points in a plane, through PCL's
// ConcaveHull (qhull): the rings of its boundary, outer ones and holes.
#pragma once

#include <vector>

#include "polygon2d.h"

namespace holo {

// Points are first snapped to cells of size `cell` (one per cell), which bounds
// the hull's cost whatever the density. Rings are sorted largest first.
std::vector<Ring> concave_outline(const std::vector<V2>& points, double cell, double alpha);

}  // namespace holo
