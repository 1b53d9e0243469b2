// The geometry of the technician's outline edits (layout_edits.h), on the
// outline in the aligned frame's (x, z). Written by hand: each edit is a few
// lines of line intersection on a polygon of a handful of corners.
#pragma once

#include <string>
#include <vector>

#include "layout_edits.h"
#include "layout_result.h"
#include "polygon2d.h"

namespace holo {

// How near an edit must come to what it names, and what an edited outline
// must keep: each a layout parameter (layout.edit_*), declared with the
// layout stage's others.
struct EditTolerances {
  double reach = 0.5;          // m: an edit's point to the corner or wall it names
  double opening_reach = 0.3;  // m: an opening's centre to the wall it stays on
  double min_area = 0.05;      // m2: an outline smaller than this vanished
  double on_corner = 0.02;     // m: a new corner this close to one is on it
  double min_wall = 0.05;      // m: a drawn wall line shorter than this is a slip
  // deg: a wall moved past a neighbour this close to its own line gets a step
  // (moved_wall) rather than sliding its end far along it.
  double step_angle = 20;
};

struct EditableOutline {
  Ring polygon;                    // counter-clockwise
  std::vector<OutlineEdge> edges;  // per edge i -> i+1
  std::vector<bool> corner_seen;   // per corner: two seen walls meet there
  struct Opening {
    std::string id;
    OpeningKind kind = OpeningKind::kDoor;
    V2 centre;  // on its wall
    double width = 0, sill = 0, head = 0;
  };
  std::vector<Opening> openings;
  EditTolerances tol;
};

// An edit with its points in the aligned frame (x, z).
struct PlacedEdit {
  LayoutEdit edit;
  V2 at, to;
};

// Applies the edits in order; an edit that does not fit (nothing within
// o.tol.reach of its point, or an outline that would cross itself or vanish) is
// skipped. Returns per edit "" when applied, else why not.
std::vector<std::string> apply_layout_edits(EditableOutline& o, const std::vector<PlacedEdit>& e);

// Every point and length the edits give within reach of what the scan saw,
// whose box (aligned frame) is [lo, hi]: the box grown by ten times its
// diagonal, at least 100 m. An edit that far off is no slip of the hand (a
// file of elsewhere: 1e239, 1e308 would make a room of infinite area and NaN
// corners no exporter can write); one nearer that fits nothing is skipped as
// before. Throws InputError naming the edit (exit status 2).
void check_edit_reach(const std::vector<PlacedEdit>& placed, const V2& lo, const V2& hi);

// Where wall i (polygon[i] -> polygon[i + 1]) goes when moved `by` metres
// outwards, parallel to itself: each end slides along its neighbour's line
// (square corners stay square), unless that neighbour is within 20 degrees
// (`step_angle`, EditTolerances) of the wall's own line (a jog, or a wall split in two): the end
// would slide far along it, so the old corner stays and a short wall square to the moved one joins
// them (a step). What the edit does and the plan view draws while the wall is dragged.
struct MovedWall {
  V2 start, end;               // the moved wall's ends
  bool step_at_start = false;  // the old start corner stays, `start` after it
  bool step_at_end = false;    // the old end corner stays, `end` before it
};
MovedWall moved_wall(const Ring& polygon, size_t i, double by,
                     double step_angle = EditTolerances{}.step_angle);
// The polygon with the move made (corners inserted for its steps).
Ring with_moved_wall(const Ring& polygon, size_t i, const MovedWall& m);

// The edge an opening centred at c lies on (within `reach`) and its offset
// from the edge's first corner; false when none is near or it does not fit.
bool place_opening(const Ring& polygon, const V2& c, double width, size_t& edge, double& offset,
                   double reach = EditTolerances{}.opening_reach);

}  // namespace holo
