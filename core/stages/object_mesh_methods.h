// The ways of turning an object's points into a mesh (meshes stage), each
// through the library that does it well. Points and meshes in the aligned frame.
#pragma once

#include "geometry.h"

namespace holo {

Mesh convex_hull_mesh(const std::vector<Vec3>& pts);      // CGAL convex_hull_3
Mesh advancing_front_mesh(const std::vector<Vec3>& pts);  // CGAL advancing front
// PCL Poisson, trimmed to triangles within `trim` of the points.
Mesh poisson_mesh(const std::vector<Vec3>& pts, const std::vector<Vec3>& normals, int depth,
                  double trim);

}  // namespace holo
