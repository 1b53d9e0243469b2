// Walls keep their ids across runs: a parameter change, another method or a
// reopened session gives the wall found where an earlier one was that one's
// id (and so its colour, its exclusion and its name in the plan), as the
// objects stage does for objects. Matched by geometry in the plan, since the
// walls stage numbers fresh walls by azimuth and one wall more renumbers all.
#pragma once

#include <vector>

#include "pipeline_inputs.h"
#include "segment.h"

namespace holo {

struct AlignOut;

struct WallIdOptions {
  double distance = 0.3;  // m: each wall's middle this close to the other's line
  double angle = 10;      // deg: facing the same way within this
  double overlap = 0.5;   // share of the shorter wall the two overlap along the line
};

// A wall as a hint: its seen ends in the scan frame, start -> end ordered so
// that cross(end - start, normal into the room) > 0 in the aligned (x, z)
// plane, so that the two faces of a thin partition are told apart.
WallHint wall_hint(const Segment& wall, const AlignOut& al);

// Gives each wall the id of the known wall it lies on (facing the same way,
// each one's middle near the other's line, overlapping), best pairs first, one
// wall an id; the others get numbers above every known one, in the order given.
// Returns what is known now: every known wall (those found moved to where they
// are now) and the new ones, so a wall that goes and comes back with a
// parameter gets its id back.
std::vector<WallHint> assign_wall_ids(std::vector<Segment>& walls,
                                      const std::vector<WallHint>& known, const AlignOut& al,
                                      const WallIdOptions& o);

}  // namespace holo
