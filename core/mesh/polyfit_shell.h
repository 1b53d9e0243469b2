// A second way to close the room, for rooms that are not prisms (a sloped
// ceiling): CGAL's Polygonal_surface_reconstruction (PolyFit) over the
// detected planes, its face selection solved as a mixed-integer program by GLPK.
#pragma once

#include <string>
#include <vector>

#include "geometry.h"

namespace holo {

struct PolyfitWeights {
  double fitting = 0.43, coverage = 0.27, complexity = 0.3;
};

// points/normals with plane[i] in [0, ids.size()) or -1; returns a closed mesh
// whose groups are the plane ids. Throws holo::Error when PolyFit finds no surface.
Mesh polyfit_shell(const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
                   const std::vector<int>& plane, const std::vector<std::string>& ids,
                   const std::vector<Plane>& planes, const PolyfitWeights& w);

}  // namespace holo
