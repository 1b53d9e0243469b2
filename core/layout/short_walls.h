// Walls too short to draw: an outline edge shorter than a parameter (about
// 10 cm: layout.min_wall) is no wall a person would draw or could build, but
// the cells' arrangement leaves such slivers where two lines cross near a
// corner. Each goes, its two corners made one. Written by hand: a few line
// intersections on a ring, nothing a library offers.
#pragma once

#include "room_cells.h"

namespace holo {

// Removes, shortest first, every edge shorter than `min_wall` (0: none) while
// the room keeps three: its two corners become one, where its neighbours'
// lines meet when that lies within `min_wall` of the edge's middle, else at
// its middle (a step between two walls almost in line). The edge's line goes
// with it; an edge whose removal would make the outline cross itself stays.
void merge_short_walls(RoomShape& s, double min_wall);

}  // namespace holo
