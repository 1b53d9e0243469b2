// The closed room: a floor polygon extruded from the floor to the ceiling.
// Each wall face is labelled by its edge; a door or window in a wall becomes
// its own face there (door-N, window-N), so the shell stays closed and an
// exporter can leave it open.
#pragma once

#include <string>
#include <vector>

#include "geometry.h"
#include "polygon2d.h"

namespace holo {

struct PrismOpening {
  std::string id;
  size_t edge = 0;               // polygon edge i -> i+1
  double offset = 0, width = 0;  // m along the edge
  double sill = 0, head = 0;     // m above the floor
};

// Faces outward. Throws holo::Error when the polygon crosses itself.
Mesh room_prism(const Ring& polygon, const std::vector<std::string>& edge_labels, double y0,
                double y1, const std::vector<PrismOpening>& openings = {});

}  // namespace holo
