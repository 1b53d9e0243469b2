// A room's outline as the room cells give it (room_cells.h), and the tidying
// of its corners that needs no arrangement: a shallow kink (a wall found
// twice a degree apart) and a jog shorter than a step a person would draw.
#pragma once

#include <vector>

#include "polygon2d.h"

namespace holo {

struct RoomShape {
  Ring polygon;           // counter-clockwise
  std::vector<int> line;  // per edge i -> i+1: index of its line, -1 for none
  double area = 0;
};

// Drops each corner where two nearly parallel edges meet (within 0.07 rad)
// and that lies within 3 cm of the straight edge past it; the longer part's
// line stays.
void straighten(RoomShape& s);

// Straightens every jog shorter than `min_step` between two parallel walls
// (the shorter wall moves onto the longer's line; the wall beyond it runs
// along the jog and stays straight). 0: none.
void remove_jogs(RoomShape& s, double min_step);

}  // namespace holo
