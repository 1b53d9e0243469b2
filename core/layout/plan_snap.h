// Where a corner dragged in the plan view lands. Rooms are mostly square and
// their walls were seen: near a line through a neighbouring corner along one
// of the room's dominant directions (or square to it), or near a detected
// wall's line, the corner goes onto that line; near two, onto where they
// meet. Written by hand: a few line projections, nothing a library offers.
#pragma once

#include <string>
#include <vector>

#include "polygon2d.h"

namespace holo {

struct SnapLine {
  V2 point{0, 0}, dir{1, 0};  // unit direction
  std::string what;           // "wall-3", "square to the next corner", ...
};

struct Snapped {
  V2 at{0, 0};
  std::vector<std::string> onto;  // the lines it went onto (none: where the mouse is)
};

// The lines a corner of `outline` (aligned x, z) may snap to: through each
// of its two neighbours along each direction and square to it, and `walls`.
std::vector<SnapLine> corner_snap_lines(const Ring& outline, size_t corner,
                                        const std::vector<V2>& directions,
                                        const std::vector<SnapLine>& walls);

// `p` onto the nearest line within `reach` m, or onto where the nearest two
// (not within 20 deg of parallel) meet when that is within `reach` too.
Snapped snap_point(const V2& p, const std::vector<SnapLine>& lines, double reach);

// The second end of a drawn line turned onto the nearest dominant direction
// (or square to it) within `max_deg`, its length kept.
V2 snap_direction(const V2& from, const V2& to, const std::vector<V2>& directions, double max_deg);

}  // namespace holo
