// Small 2D polygon helpers in the floor plane (x, z of the aligned frame).
// Written by hand: each is a few lines and used in loops where converting to
// CGAL's exact types would cost more than the work itself.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace holo {

using V2 = Eigen::Vector2d;
using Ring = std::vector<V2>;

// Signed area: positive when the ring runs counter-clockwise in (x, z).
double signed_area(const Ring& ring);
V2 vertex_mean(const Ring& ring);  // inside a convex ring
bool point_in_ring(const Ring& ring, const V2& q);
double distance_to_segment(const V2& q, const V2& a, const V2& b);
double distance_to_ring(const Ring& ring, const V2& q);  // to its boundary
// Douglas-Peucker on a closed ring; keeps at least three vertices.
Ring simplify_ring(const Ring& ring, double tolerance);
// Drops vertices where the ring goes straight on (within `tolerance` metres).
Ring remove_collinear(const Ring& ring, double tolerance);

Ring to_ring(const std::vector<Eigen::Vector2f>& pts);

// The ring (counter-clockwise) grown outwards by d metres: each corner where
// its two edges' offset lines meet (a wall's outer face from its inner one).
Ring offset_ring(const Ring& ring, double d);
// The same with edge i (ring[i] -> ring[i + 1]) moved out by d[i]; where two
// edges go straight on, the corner moves out by the second one's d.
Ring offset_ring(const Ring& ring, const std::vector<double>& d);

}  // namespace holo
