// shell: the watertight room: the layout's outline closed between the floor
// and the ceiling.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "geometry.h"
#include "layout/layout_result.h"
#include "polygon2d.h"

namespace holo {

class Display;
class Pipeline;
struct StageDef;

struct ShellOptions {
  enum class Method { kPrism, kPolyfit } method = Method::kPrism;
  double polyfit_fitting = 0.43, polyfit_coverage = 0.27, polyfit_complexity = 0.3;
  enum class OpenTop { kClose, kFail } open_top = OpenTop::kClose;
};

// How much of a segment's extent in the shell its patch covers.
struct SegmentCover {
  double shell_area = 0;  // m2 of the segment in the shell
  double coverage = 0;    // patch area over shell_area, at most 1
};

struct ShellOut {
  static constexpr const char* kStage = "shell";
  Mesh mesh;     // aligned frame; groups: floor, ceiling, wall ids (gap-N where no wall was seen)
  Ring polygon;  // floor polygon, counter-clockwise in (x, z)
  std::vector<OutlineEdge> edges;     // per polygon edge i -> i+1 (the layout's)
  double floor_y = 0, ceiling_y = 0;  // aligned frame
  double floor_area = 0, height = 0, volume = 0, wall_area = 0;
  bool watertight = false;
  bool ceiling_from_scan_top = false;         // no ceiling plane: closed at the scan's top
  std::string check;                          // the watertightness check's words
  size_t cells = 0, cells_kept = 0;           // arrangement cells and those chosen as the room
  std::map<std::string, SegmentCover> cover;  // by segment id

  double edge_length(size_t i) const {
    return (polygon[(i + 1) % polygon.size()] - polygon[i]).norm();
  }
};

StageDef shell_stage();

// The shell see-through in grey: what the later stages show their points and
// objects in.
void show_shell_ghost(const Pipeline& p, Display& d);

}  // namespace holo
