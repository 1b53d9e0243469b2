// A second way to close the room, for rooms that are not prisms (a sloped
// ceiling): CGAL's Polygonal_surface_reconstruction (PolyFit) over the
// detected planes, its face selection solved as a mixed-integer program by GLPK.
#pragma once

#include <string>
#include <vector>

#include "geometry.h"

namespace holo {

// From ShellOptions; no defaults of their own.
struct PolyfitWeights {
  double fitting, coverage, complexity;
};

// points/normals with plane[i] in [0, ids.size()) or -1; returns a closed mesh
// whose groups are the plane ids. Throws holo::Error when PolyFit finds no surface.
Mesh polyfit_shell(const std::vector<Vec3>& points, const std::vector<Vec3>& normals,
                   const std::vector<int>& plane, const std::vector<std::string>& ids,
                   const std::vector<Plane>& planes, const PolyfitWeights& w);

}  // namespace holo
