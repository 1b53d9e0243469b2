// Alpha shapes: the concave outline of points in a plane (the rings of its
// boundary, outer ones and holes; CGAL's Delaunay triangulation), and the
// concave hull of points in space as a triangle mesh (PCL's ConcaveHull, qhull).
#pragma once

#include <vector>

#include "geometry.h"
#include "polygon2d.h"

namespace holo {

// Points are first snapped to cells of size `cell` (one per cell), which bounds
// the hull's cost whatever the density. Rings are sorted largest first.
std::vector<Ring> concave_outline(const std::vector<V2>& points, double cell, double alpha);

// The same outline through PCL's ConcaveHull (qhull, joggled), 2-3x slower. The
// outline stage's footprint stays on it: the layout's footprint lines were
// tuned on its rings, and on real scans a one-cell difference (which diagonal
// of a square of cells a triangulation takes) still changes the room chosen.
std::vector<Ring> concave_outline_pcl(const std::vector<V2>& points, double cell, double alpha);

// Empty for fewer than five points.
Mesh alpha_shape_3d(const std::vector<Vec3>& points, double alpha);

}  // namespace holo
