// layout: the room's outline from the walls, the vertical surfaces seen from
// above and the footprint: candidate lines regularized to the room's dominant
// directions and extended across gaps up to a door's width; the polygon
// chosen from their arrangement by an energy (seen floor inside, wall evidence
// along each edge, a penalty per corner); the rooms a door parts, and the
// openings (doors, windows) in its walls.
#pragma once

#include <string>
#include <vector>

#include "layout/apply_layout_edits.h"
#include "layout/layout_lines.h"
#include "layout/layout_result.h"
#include "layout/openings.h"
#include "layout/room_cells.h"
#include "polygon2d.h"

namespace holo {

class Display;
class Pipeline;
struct StageDef;

struct LayoutOptions {
  double snap_angle = 1.0;        // deg: detected walls this near a dominant direction snap to it
  double snap_offset = 0.08;      // m: ...or whose far end moves no more than this turned onto it
  double merge_distance = 0.08;   // m: parallel lines closer than this are one
  double near = 0.06;             // m: vertical points this close to a line are on it
  double max_gap = 1.2;           // m: a gap in a wall up to this wide (a door) continues it
  int evidence_points = 8;        // a wall seen only from above needs this many points...
  double evidence_support = 0.6;  // ...along at least this length, m
  double cell = 0.05;             // m: raster measuring the footprint's cover of a cell
  double margin = 0.15;           // m: the footprint is grown by this much first
  double boundary_cost = 0.3;     // m2 per m of outline where no wall was seen
  double corner_cost = 0.5;       // m2 per corner of the outline
  double min_room_area = 1.0;     // m2
  double shadow_depth = 3.0;      // m behind a wall seen from the wearer's side: outside
  double eye_height = 1.8;        // m: a wall seen higher is no furniture, cannot be looked over
  double widest_door = 1.6;       // m: a wall the wearer walked past parts rooms across this
  double well_past = 1.0;         // m behind that wall the scan must start
  double min_step = 0.08;         // m: a shorter jog between parallel walls is straightened
  double min_wall = 0.1;          // m: a shorter outline edge is merged into its neighbours
  // The finer rules of the stage itself (advanced parameters of the same names):
  double top_share = 0.995;   // no ceiling: the room's top has this share of points below
  double wall_angle = 30;     // deg: a point whose normal is this near horizontal is wall
  double wall_margin = 0.05;  // m: ...between the floor and the top, this far from each
  double high_band = 0.2;     // m under the top: a wall seen there is seen near the ceiling
  double low_band = 2.0;      // m over the floor: the surfaces the room's extent comes from
  double below_floor = 0.1;   // m: ...from this far under the floor
  // m over the floor: the surfaces the room's own evidence comes from (its
  // floor, the feet of its walls and furniture; CellOptions::overhead_cover).
  double foot_height = 0.3;
  double foot_alpha = 0.5;    // m: the alpha-shape radius of their outline
  double edge_seen = 0.3;     // an edge seen along this share of it is a wall, not a gap
  double edge_parallel = 5;   // deg: an edited edge this close to a wall's line is on it
  double corner_reach = 0.4;  // m: a corner is seen where both walls were seen within this...
  double corner_seen = 0.5;   // ...along this share of it
  OpeningOptions openings;    // what a door and a window are (layout.door_*, window_*)
  CellOptions cells;          // the room cells' finer rules (layout.enclosure_* ... kink_*)
  LineOptions lines;          // the candidate lines' finer rules (layout.measure_angle ...)
  EditTolerances edits;       // how near an edit must come to what it names (layout.edit_*)
};

struct LayoutOut {
  static constexpr const char* kStage = "layout";
  Ring polygon;                    // the room's outline, counter-clockwise, aligned (x, z)
  std::vector<OutlineEdge> edges;  // per edge i -> i+1: what it stands on
  std::vector<bool> corner_seen;   // per corner i: two seen walls meet there
  std::vector<LayoutRoom> rooms;   // the room first, then rooms seen through its doors
  std::vector<Opening> openings;
  // Per layout edit (PipelineInputs::layout_edits), "" when applied, else why it was skipped.
  std::vector<std::string> edit_results;
  std::vector<LayoutLine> lines;      // the candidate lines
  std::vector<uint32_t> wall_points;  // the vertical surfaces' points (into DownsampleOut)
  std::vector<V2> directions;         // the dominant directions
  size_t cells = 0, flips = 0;        // arrangement cells; cells the corner penalty turned
  double eye_height = 1.8;            // m: what "seen above the eyes" meant (layout.eye_height)
  EditTolerances edits;               // the edits' tolerances (the plan view's drag follows them)
  double edge_length(size_t i) const {
    return (polygon[(i + 1) % polygon.size()] - polygon[i]).norm();
  }
};

StageDef layout_stage();

// The outline as a line loop over the floor (aligned frame), for later stages' displays.
void show_outline(const Pipeline& p, Display& d);

}  // namespace holo
