// What the plan view shows under the outline: where the scan saw vertical
// surfaces (the layout stage's wall points: walls and furniture fronts) and
// where it saw the floor, counted per cell of the floor plane. The
// technician drags the outline onto the dark lines of seen walls.
#pragma once

#include <cstdint>
#include <vector>

#include "polygon2d.h"

namespace holo {
class Pipeline;
}

namespace holo::panels {

struct PlanEvidence {
  V2 origin{0, 0};            // the corner of cell (0, 0): least x, least z (aligned frame)
  double cell = 0.05;         // m
  int width = 0, height = 0;  // cells along x and along z
  std::vector<uint16_t> vertical, floor;  // points per cell, row by row along z
  // Of the vertical points, those above a standing wearer's eyes (the
  // layout's layout.eye_height over the floor): no furniture front reaches
  // there, a wall does.
  std::vector<uint16_t> high;
  double eye_height = 1.8;  // m
  bool empty() const { return width == 0 || height == 0; }
  size_t index(int i, int j) const { return size_t(j) * size_t(width) + size_t(i); }
  // The cell a point falls in, false when outside.
  bool cell_of(const V2& p, int& i, int& j) const;
};

// Over the outline and the wall points with a margin, from the layout
// stage's points; empty before the layout stage has run.
PlanEvidence make_plan_evidence(const Pipeline& p, double cell = 0.05);

}  // namespace holo::panels
