// Doors and windows in the walls of a room outline, from where the scan saw
// each wall: a door is a gap from the floor to at least 1.8 m between seen
// wall (with nothing standing in front of it); a window a rectangular hole
// with the wall seen below, above and beside it (on one side only in part
// where the hole is larger than any round unseen patch, which may run into it).
#pragma once

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "layout_lines.h"
#include "layout_result.h"
#include "polygon2d.h"

namespace holo {

// What a door and a window are (the layout stage's parameters layout.door_*,
// layout.window_*, layout.opening_cell).
struct OpeningOptions {
  double cell = 0.05;                                 // m: the wall grid's cells
  double door_min_width = 0.6, door_max_width = 1.5;  // m
  double door_clear_height = 1.8;                     // m: empty from the floor to this
  double window_min_width = 0.3;                      // m
  double window_min_sill = 0.3;                       // m above the floor
  double window_min_height = 0.4;                     // m, sill to head
  double window_glass = 0.95;                         // share of its rectangle unseen, at least
  double window_frame = 0.6;  // share of the wall seen beside, under and over it, at least
  // A hole wider or taller than the largest round unseen patch (window_patch)
  // may have a patch run into one side: that side needs window_open_side only.
  double window_patch = 0.8;      // m
  double window_open_side = 0.3;  // share of that side seen, at least
  double window_corners = 0.3;    // share of its corners seen, at most
  // The finer rules (advanced layout parameters of the same names):
  double opening_normal_angle = 31.79;       // deg: a point facing the wall within this sees it
  double door_floor = 0.1;                   // m: a door's gap is empty from this over the floor
  double door_jamb = 0.1;                    // m: the wall is seen within this beside a door
  double front_near = 0.2, front_far = 1.0;  // m: furniture stands this far before a wall...
  double front_low = 0.1, front_high = 1.9;  // m: ...seen between these heights...
  double front_tall = 1.0;                   // m: ...over this much of them: no door there
  double front_band = 0.1;                   // m: the heights are counted in bands this tall
  double window_frame_band = 0.1;  // m: the wall beside, under and over a window, this wide
  double window_column = 0.2;      // a window goes on while a column is seen this share, at most
  // The least |normal . inward| of a point that sees the wall (opening_normal_angle).
  double facing() const { return std::cos(opening_normal_angle * std::numbers::pi / 180); }
};

// Edges along which no wall was seen (EdgeKind::kGap) are skipped; openings
// are numbered door-1.., window-1...
std::vector<Opening> find_openings(const Ring& polygon, const std::vector<OutlineEdge>& edges,
                                   const std::vector<WallPoint>& pts, double room_height,
                                   double near, const OpeningOptions& o = {});

}  // namespace holo
