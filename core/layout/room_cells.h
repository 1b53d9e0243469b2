// The rooms from the candidate lines: the lines cut the floor plane into
// cells (a CGAL arrangement); each cell is inside or outside by an energy
// that weighs how much of it the scan's footprint covers, the length of
// boundary along which no wall was seen, and a penalty per corner (so an
// unseen wall becomes the straight continuation of its neighbours). The inside
// cells fall into rooms where walls seen up to the ceiling part them.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "layout_lines.h"
#include "polygon2d.h"
#include "room_shape.h"

namespace holo {

struct CellOptions {
  double cell = 0.05;          // m: raster measuring how much of a cell the footprint covers
  double margin = 0.15;        // m: the footprint is grown by this much first
  double boundary_cost = 0.3;  // m2 per m of boundary without wall evidence
  double length_cost = 0.02;   // m2 per m of any boundary
  double corner_cost = 0.5;    // m2 per corner
  double min_room_area = 1.0;  // m2: smaller rooms are dropped
  // An unseen cell between two parallel lines seen beside it (one on each
  // side, within enclosure_span) counts as covered this much: the space
  // between two walls the wearer saw is room, even where its floor was not
  // meshed (dark carpet, furniture, never looked down at).
  double enclosed_cover = 0.6;
  double enclosure_span = 8.0;  // m
  // A jog of the outline shorter than this between parallel walls is
  // straightened out (layout.min_step; 0: kept).
  double min_step = 0;
  // Behind a wall seen from one side only, on the side it was not seen from,
  // lies what the scan saw through a door or over the wall (a corridor, the
  // next room): it counts as uncovered up to this far behind the wall, unless
  // another seen wall facing it stands between. 0: off.
  double shadow_depth = 3.0;  // m
  // Above a standing wearer's eyes a wall could not be looked over, and is no
  // furniture (layout.eye_height).
  double eye_height = 1.8;  // m above the floor
  // The widest door a wearer walks through (a double door, or a door whose
  // open leaf hides part of the wall beside it): a wall the wearer walked past
  // parts the rooms across gaps this wide (layout.widest_door).
  double widest_door = 1.6;  // m
  // How far behind such a wall the scan must start for the wearer to have
  // gone past it: closer, the head may be over furniture whose front it is
  // (layout.well_past).
  double well_past = 1.0;  // m
  // The finer rules, each a layout parameter of the same name (layout.*):
  // a wall counts as seen at a point's foot where it was seen over
  // enclosure_seen of enclosure_reach either side; across from a wall seen
  // at a point, one facing back needs facing_support m seen.
  double enclosure_reach = 0.25;  // m
  double enclosure_seen = 0.5;    // share
  double facing_support = 1.0;    // m
  double parallel_angle = 3.0;    // deg: lines this close in direction are parallel
  // Shadows start this far behind a wall's line (its own surface's spread)...
  double shadow_start = 0.05;  // m
  // ...and a line seen through the wall (facing within this of it) is no wall.
  double seen_through_angle = 60;  // deg
  double merge_distance = 0.08;    // m: a line this close to a wall is the wall again
  // One wall found twice: two lines this close, facing alike within twice_angle.
  double twice_apart = 0.2;    // m
  double twice_angle = 2.56;   // deg
  double parting_share = 0.5;  // of an edge seen up to the ceiling (or walked past): it parts rooms
  double trim_cover = 0.4;     // a frayed side is trimmed where at most this share was covered
  // A corner where the outline turns less than kink_angle, within kink_offset
  // of the straight edge past it, goes (a wall found twice, a degree apart).
  double kink_angle = 4.0;    // deg
  double kink_offset = 0.03;  // m
  // A room is what its walls enclose. Where the inside runs on through a gap
  // in a seen wall line (seen over mouth_flank_seen of mouth_flank on both
  // flanks of the gap) from a part walled along mouth_walled of its outline
  // into one walled along at most beyond_walled (a hall in front of a booth,
  // a corridor seen through a door), the poorly walled part is another
  // space: its floor stops counting as this room's. 1 / 0: off.
  double mouth_walled = 0.6;      // share of the kept part's outline seen as wall
  double beyond_walled = 0.4;     // share of the cut part's outline seen as wall
  double mouth_flank = 0.5;       // m of the wall line either side of the gap
  double mouth_flank_seen = 0.5;  // share of each flank seen
  // The room's own evidence is what was seen near its floor (the floor, the
  // feet of walls and furniture: choose_rooms' `feet`, their outline).
  // Footprint outside it, behind a line lower than the eyes seen across
  // over_span of the footprint's extent along it (a parapet, a railing, a
  // low wall the wearer never went past; Sight::mark_seen_over), was seen
  // only over that line, and counts as covered overhead_cover. 1: off.
  double overhead_cover = 0.3;  // share
  double over_span = 0.8;       // share
};

struct CellRooms {
  std::vector<RoomShape> rooms;  // largest first
  size_t cells = 0, inside = 0;  // arrangement cells, and those inside some room
  size_t flips = 0;              // cells the corner penalty turned over
};

// `viewpoint`: where the wearer stood (a HoloLens scan's origin). Walls seen
// from its side cast shadows (CellOptions::shadow_depth); without one, none do.
// `extent`: where the scan saw the room (room_extent): a pixel off the
// footprint inside every band, and in sight of the viewpoint past no wall
// seen above the eyes, counts as enclosed (CellOptions::enclosed_cover): the
// unseen corner between two sides never seen is room, as a person draws it.
// Throws holo::Error when no cell is inside.
// The outline of the surfaces seen near the floor (CellOptions::overhead_cover),
// asked for only where a line was seen over: an alpha shape the many rooms
// without one never pay for. Empty: the rule is off.
using FeetOutline = std::function<std::vector<Ring>()>;

CellRooms choose_rooms(const std::vector<LayoutLine>& lines, const Ring& footprint,
                       const CellOptions& o, const std::optional<V2>& viewpoint = std::nullopt,
                       const std::vector<ExtentBand>& extent = {}, const FeetOutline& feet = {});

}  // namespace holo
