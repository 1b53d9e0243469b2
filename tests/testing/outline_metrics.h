// How close an outline is to the truth: area IoU of the two polygons and
// precision / recall of their corners (a corner is where the outline turns by
// more than 12 degrees; two corners match within 15 cm).
#pragma once

#include <string>

#include "polygon2d.h"

namespace holo::testing {

struct OutlineScore {
  double iou = 0;
  size_t corners = 0, true_corners = 0, matched = 0;
  double precision() const { return corners ? double(matched) / double(corners) : 0; }
  double recall() const { return true_corners ? double(matched) / double(true_corners) : 0; }
  double f1() const {
    const double p = precision(), r = recall();
    return p + r > 0 ? 2 * p * r / (p + r) : 0;
  }
  std::string describe() const;
};

// Intersection over union of two simple polygons, on a 1 cm raster.
double polygon_iou(const Ring& a, const Ring& b);
// The vertices where the ring turns by more than `min_turn_deg`.
Ring corners_of(const Ring& r, double min_turn_deg = 12);
OutlineScore score_outline(const Ring& found, const Ring& truth, double corner_radius = 0.15);

}  // namespace holo::testing
