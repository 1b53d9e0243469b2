// What the panels show, read from the pipeline once per change: stage states,
// segments, objects and the room's numbers. Built outside ImGui so panels stay
// pure drawing code, and tested without a UI.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "editor/pipeline_worker.h"
#include "pipeline.h"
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

struct PanelModel {
  std::vector<StageStatus> stages;
  std::vector<SegmentRow> segments;
  std::vector<ObjectRow> objects;
  std::vector<HorizontalRow> horizontal;
  // Stats, in the terms the HoloLens SDK uses, then the result.
  double total_area = 0, horizontal_area = 0, wall_area = 0, floor_area_seen = 0;
  bool has_shell = false, watertight = false;
  double floor_area = 0, ceiling_height = 0, volume = 0;
  std::vector<std::pair<std::string, double>> wall_lengths;
  // Per outline edge: its label, length and middle (half the room's height
  // up, scan frame): where the dimensions overlay writes it.
  struct WallSpan {
    std::string id;
    double length = 0;
    Vec3d middle{0, 0, 0};
  };
  std::vector<WallSpan> wall_spans;
  double perimeter = 0;
  // The layout's outline on the floor (scan frame) and its openings' ends:
  // what the plan view draws and lets the technician drag.
  std::vector<Vec3d> outline;
  std::vector<std::pair<Vec3d, Vec3d>> openings;
  std::vector<std::string> warnings;
  std::vector<std::string> unmatched;  // decisions naming no object found now ("object-3 (keep)")
  // What the picture's height colours span (set by the viewer from its scene):
  // lo > hi when nothing is coloured by height; metres above the floor if known.
  float height_lo = 1e30f, height_hi = -1e30f;
  bool height_above_floor = false;
};

PanelModel build_panel_model(const Pipeline& p, const std::vector<StageStatus>& status);

}  // namespace holo::panels
