// Doors and windows in the walls of a room outline, from where the scan saw
// each wall: a door is a gap from the floor to at least 1.8 m between seen
// wall (with nothing standing in front of it); a window a rectangular hole
// with the wall seen below, above and beside it.
#pragma once

#include <string>
#include <vector>

#include "layout_lines.h"
#include "layout_result.h"
#include "polygon2d.h"

namespace holo {

// Edges along which no wall was seen (EdgeKind::kGap) are skipped; openings
// are numbered door-1.., window-1...
std::vector<Opening> find_openings(const Ring& polygon, const std::vector<OutlineEdge>& edges,
                                   const std::vector<WallPoint>& pts, double room_height,
                                   double near);

}  // namespace holo
