// Checks on triangle meshes: is it closed and consistently oriented, and its
// enclosed volume.
#pragma once

#include <string>

#include "geometry.h"

namespace holo {

struct MeshCheck {
  // Every edge shared by exactly two faces, every vertex's faces one fan
  // round it (no two parts touching at a vertex), no face with a repeated
  // corner or an index out of range.
  bool closed = false;
  bool oriented = false;  // the two faces of every edge run it in opposite directions
  bool outward = false;   // the enclosed signed volume is positive
  // No two faces cross or touch except along the edges and corners they
  // share (checked on closed, oriented meshes only: CGAL's test needs one).
  bool self_intersecting = false;
  size_t boundary_edges = 0, nonmanifold_edges = 0, misoriented_edges = 0;
  size_t pinched_vertices = 0, bad_faces = 0;
  double volume = 0;  // signed, by the divergence theorem
  bool watertight() const { return closed && oriented && outward && !self_intersecting; }
  std::string describe() const;
};

// The edge and vertex checks by hand: one pass over a sorted edge list and
// one over each vertex's faces, cheaper than building a CGAL Surface_mesh to
// ask is_closed(). Self-intersection by CGAL's Polygon Mesh Processing
// (does_self_intersect: box intersection over the faces).
MeshCheck check_mesh(const Mesh& m);

// Flips triangles so that neighbours agree (breadth-first over shared edges),
// then the whole mesh so that it encloses a positive volume. For closed,
// manifold meshes whose faces came out with mixed orientation (PolyFit).
void orient_outward(Mesh& m);

}  // namespace holo
