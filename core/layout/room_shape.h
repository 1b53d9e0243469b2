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

// Drops each corner where two edges meet turning less than `angle_deg` and
// that lies within `offset` m of the straight edge past it (a wall found
// twice, a degree apart); the longer part's line stays.
void straighten(RoomShape& s, double angle_deg, double offset);

// Straightens every jog shorter than `min_step` between two parallel walls
// (the shorter wall moves onto the longer's line; the wall beyond it runs
// along the jog and stays straight; walls within `parallel_deg` of each
// other count as parallel). 0: none.
void remove_jogs(RoomShape& s, double min_step, double parallel_deg = 3);

}  // namespace holo
