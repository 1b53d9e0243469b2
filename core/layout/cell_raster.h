// The covering raster of the room cells (room_cells.cpp): the scan's
// footprint on a grid of pixels, grown by a margin, with what the sight
// marking (cell_sight.h) adds: pixels off the footprint that seen walls
// enclose, and pixels behind a seen wall that count as uncovered whatever
// the footprint says. A cell's cover is the mean of its pixels' values.
#pragma once

#include <cstdint>
#include <vector>

#include "polygon2d.h"

namespace holo {

struct Raster {
  V2 origin{0, 0};
  double cell = 0.05;
  int nx = 0, ny = 0;
  std::vector<uint8_t> in;
  // Pixels off the footprint but between two seen walls, and what they count for.
  std::vector<uint8_t> enclosed;
  double enclosed_cover = 0;
  // Pixels behind a seen wall: uncovered whatever the footprint says.
  std::vector<uint8_t> shadow;
  // Pixels inside the outline of the surfaces low over the floor (the floor,
  // the feet of walls and furniture): footprint outside it and behind a line
  // seen over (`over`) was seen only higher up, and counts `overhead_cover`.
  std::vector<uint8_t> feet;
  double overhead_cover = 1;
  // Pixels behind a low line seen from the wearer's side (Sight::mark_seen_over):
  // only there does missing near-floor evidence lower the cover.
  std::vector<uint8_t> over;

  bool inside(int i, int j) const { return i >= 0 && j >= 0 && i < nx && j < ny; }
  bool at(int i, int j) const { return inside(i, j) && in[size_t(j * nx + i)]; }
  double value(int i, int j) const;
  V2 centre(int i, int j) const { return origin + cell * V2(i + 0.5, j + 0.5); }
};

// The raster's work budget: a room at 5 cm is well under a million pixels; a
// huge (or mis-scaled) scan gets coarser pixels instead of gigabytes.
constexpr double kMaxRasterPixels = 4e6;

// The footprint `fp` on pixels of `cell` m over the box [lo, hi] (coarser
// when the box would need more than kMaxRasterPixels), grown by `margin` m.
Raster rasterize(const Ring& fp, const V2& lo, const V2& hi, double cell, double margin);

// Marks the pixels inside `feet` (rings, holes among them: a pixel inside an
// odd number of rings is in), grown by `margin` m (Raster::feet).
void mark_feet(Raster& ras, const std::vector<Ring>& feet, double margin, double overhead_cover);

// The share of `ring` (a convex cell) the raster covers: its pixels' mean
// value; a ring thinner than a pixel takes the value at its centre.
double cover_of(const Ring& ring, const Raster& ras);

}  // namespace holo
