// What the panels show, read from the pipeline once per change: stage states,
// segments, objects and the room's numbers. Built outside ImGui so panels stay
// pure drawing code, and tested without a UI.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "editor/pipeline_worker.h"
#include "layout/apply_layout_edits.h"
#include "layout/layout_result.h"
#include "layout/plan_snap.h"
#include "pipeline.h"
#include "plan_evidence.h"
#include "segment.h"
#include "stages/objects_stage.h"

namespace holo::panels {

struct SegmentRow {
  std::string id;
  SegmentKind kind = SegmentKind::kWall;
  std::array<uint8_t, 3> colour{150, 150, 150};
  size_t points = 0;
  double area = 0, coverage = -1, length = 0;
};

struct ObjectRow {
  std::string id;
  ObjectKind kind = ObjectKind::kFurniture;
  Decision suggestion = Decision::kDiscard, decision = Decision::kDiscard;
  std::array<uint8_t, 3> colour{150, 150, 150};
  size_t points = 0;
  double height = 0;
};

// A horizontal plane the floor stage found, and what it made of it.
struct HorizontalRow {
  double level = 0, area = 0;  // m (aligned frame), m2
  std::string role, why;       // floor | ceiling | "", and why
};

// What the plan view draws and edits, in the layout's own frame: the
// aligned floor plane's (x, z), where its edits are computed and snapped.
struct PlanModel {
  bool valid = false;
  // aligned frame -> scan frame: to_scan * aligned + scan_anchor (AlignOut)
  Eigen::Matrix3d to_scan = Eigen::Matrix3d::Identity();
  Vec3d scan_anchor = Vec3d::Zero();
  double floor_y = 0;               // the floor's height, aligned frame
  Ring outline;                     // counter-clockwise
  std::vector<std::string> labels;  // per edge i -> i+1
  struct Opening {
    std::string id;
    OpeningKind kind = OpeningKind::kDoor;
    V2 a{0, 0}, b{0, 0};  // its ends on its wall
    double width = 0, sill = 0, head = 0;
    bool door() const { return kind == OpeningKind::kDoor; }
  };
  std::vector<Opening> openings;
  // The rooms seen through its doors (room-2 ...): drawn, not edited or closed.
  struct OtherRoom {
    std::string id;
    Ring polygon;
    double area = 0;
  };
  std::vector<OtherRoom> other_rooms;
  std::vector<V2> directions;   // the room's dominant directions
  std::vector<SnapLine> walls;  // the detected walls' lines (a dragged corner snaps to them)
  double step_angle = EditTolerances{}.step_angle;  // deg: layout.edit_step_angle (a drag's steps)
  PlanEvidence evidence;
  double scan_floor_y = 0;  // the floor's height at the scan's origin, scan frame
  // A point of the plan on the floor, in the scan frame (where it is drawn).
  Vec3d scan(const V2& q) const { return to_scan * Vec3d(q.x(), floor_y, q.y()) + scan_anchor; }
  // Edits name points by the scan frame's (x, z), which the layout stage
  // takes at the floor's height at the origin: the two ways between them.
  V2 plan_of(const Eigen::Vector2d& xz) const;
  Eigen::Vector2d edit_point(const V2& q) const;
};

struct PanelModel {
  std::vector<StageStatus> stages;
  std::string stages_scan;  // the scan `stages` are of (an open's first frames show the last one's)
  std::vector<SegmentRow> segments;
  std::vector<ObjectRow> objects;
  std::vector<HorizontalRow> horizontal;
  // Stats, in the terms the HoloLens SDK uses, then the result.
  double total_area = 0, horizontal_area = 0, wall_area = 0, floor_area_seen = 0;
  bool has_shell = false, watertight = false;
  double floor_area = 0, ceiling_height = 0, volume = 0;
  // Per outline edge: its label, what it stands on and its length.
  struct WallLength {
    std::string id;
    EdgeKind kind = EdgeKind::kWall;
    double length = 0;
  };
  std::vector<WallLength> wall_lengths;
  // Per outline edge: its label, length and middle (half the room's height
  // up, scan frame): where the dimensions overlay writes it.
  struct WallSpan {
    std::string id;
    double length = 0;
    Vec3d middle{0, 0, 0};
    Vec3d a{0, 0, 0}, b{0, 0, 0};  // its ends at the middle's height (scan frame)
  };
  std::vector<WallSpan> wall_spans;
  double perimeter = 0;
  PlanModel plan;  // what the plan view draws and lets the technician edit
  std::vector<std::string> warnings;
  std::vector<std::string> unmatched;  // decisions naming no object found now ("object-3 (keep)")
  // What the picture's height colours span (set by the viewer from its scene):
  // lo > hi when nothing is coloured by height; metres above the floor if known.
  float height_lo = 1e30f, height_hi = -1e30f;
  bool height_above_floor = false;
};

PanelModel build_panel_model(const Pipeline& p, const std::vector<StageStatus>& status);

}  // namespace holo::panels
