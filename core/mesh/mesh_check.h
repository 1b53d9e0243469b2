// Checks on triangle meshes: is it closed and consistently oriented, and its
// enclosed volume.
#pragma once

#include <string>

#include "geometry.h"

namespace holo {

struct MeshCheck {
  bool closed = false;    // every edge shared by exactly two faces
  bool oriented = false;  // the two faces of every edge run it in opposite directions
  bool outward = false;   // the enclosed signed volume is positive
  size_t boundary_edges = 0, nonmanifold_edges = 0, misoriented_edges = 0;
  double volume = 0;  // signed, by the divergence theorem
  bool watertight() const { return closed && oriented && outward; }
  std::string describe() const;
};

// Written by hand: one pass over a sorted edge list, cheaper than building a
// CGAL Surface_mesh just to ask is_closed().
MeshCheck check_mesh(const Mesh& m);

// Flips triangles so that neighbours agree (breadth-first over shared edges),
// then the whole mesh so that it encloses a positive volume. For closed,
// manifold meshes whose faces came out with mixed orientation (PolyFit).
void orient_outward(Mesh& m);

}  // namespace holo
