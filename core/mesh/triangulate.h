// Triangulation of planar regions bounded by rings (outer boundaries and holes,
// in any order and orientation): CGAL's constrained Delaunay triangulation,
// with the faces inside the region chosen by nesting depth.
#pragma once

#include <array>
#include <vector>

#include "polygon2d.h"

namespace holo {

struct Triangulation2 {
  // The rings' vertices (each point once, in no particular order; their
  // coordinates are kept exactly) and the points where crossing rings meet.
  std::vector<V2> points;
  std::vector<std::array<uint32_t, 3>> triangles;  // counter-clockwise
  double area() const;
};

// Faces at odd nesting depth (inside an outer ring, outside its holes) are kept.
// Rings that cross one another are handled (the crossing points are added).
Triangulation2 triangulate_rings(const std::vector<Ring>& rings);

}  // namespace holo
