// The floor plan a technician hands over: the rooms' outlines with their
// walls, openings and dimensions, from the layout and shell stages, in metres
// on the floor plane as seen from above (plan x = the aligned frame's x, plan
// y = -z: y up the page, the handedness of a top view). Written as SVG and
// PDF (cairo: plan_cairo.cpp) or DXF (dxflib: plan_dxf.cpp).
#pragma once

#include <string>
#include <vector>

#include "layout/layout_result.h"
#include "polygon2d.h"

namespace holo {

struct PlanWall {
  V2 a, b;            // plan metres, along the room's outline
  std::string label;  // wall-N, gap-N (no wall seen there), "" for a room without labels
  EdgeKind kind = EdgeKind::kWall;
  double length = 0;
  double seen = 0;  // share of its length where a wall was seen
};

struct PlanOpening {
  std::string id;  // door-N | window-N
  std::string wall;
  bool door = false;
  V2 a, b;  // its ends on the wall's line
  double width = 0, sill = 0, head = 0;
};

struct PlanRoom {
  std::string id;
  Ring outline;                 // plan metres, counter-clockwise in plan (x, y)
  std::vector<PlanWall> walls;  // edge i: outline[i] -> outline[i + 1]
  double area = 0, perimeter = 0;
};

struct FloorPlan {
  std::string title;  // the scan's file name
  std::string date;   // YYYY-MM-DD
  double ceiling_height = 0;
  double wall_thickness = 0.12;  // m, drawn outside the outline (the scan sees the inner face)
  std::vector<PlanRoom> rooms;   // the room the shell closes first
  std::vector<PlanOpening> openings;
};

// A room of the plan from an outline in the aligned frame's (x, z), with its
// edges (none for a room without labels).
PlanRoom plan_room(const std::string& id, const Ring& aligned,
                   const std::vector<OutlineEdge>& edges);
// A point of the aligned floor's (x, z) on the plan.
inline V2 to_plan(const V2& aligned_xz) {
  return {aligned_xz.x(), -aligned_xz.y()};
}
// Today's date (UTC) as YYYY-MM-DD, or SOURCE_DATE_EPOCH's when that is set
// (reproducible exports, the tests' goldens).
std::string plan_date();

// By the file's extension: .svg, .pdf or .dxf. Written atomically; throws
// holo::Error naming the file. The writers are a module loaded on first use
// (libholorecon_plan.so, export/plan_module.h): cairo and its font and X
// libraries would otherwise load at every start of every command.
void write_floor_plan(const FloorPlan& plan, const std::string& path);
void write_plan_svg(const FloorPlan& plan, const std::string& path);
void write_plan_pdf(const FloorPlan& plan, const std::string& path);
void write_plan_dxf(const FloorPlan& plan, const std::string& path);

}  // namespace holo
