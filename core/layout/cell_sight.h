// Sight marking for the room cells (room_cells.cpp): what the scan's walls
// say about the raster beyond the footprint. Pixels off the footprint that
// seen walls enclose count as partly covered (the unseen corner between two
// sides never seen is room); pixels behind a wall seen from the wearer's
// side, up to the shadow depth, are uncovered (the corridor seen through a
// door); a wall the wearer walked past parts rooms (mark_parting). Walls
// alone decide here, no arrangement: each rule is tested on a few lines.
#pragma once

#include <optional>
#include <vector>

#include "cell_raster.h"
#include "layout_lines.h"
#include "room_cells.h"

namespace holo {

class Sight {
 public:
  // `footprint`: the scan's floor outline (each line's extent along and across it).
  Sight(const std::vector<LayoutLine>& lines, const CellOptions& o,
        const std::optional<V2>& viewpoint, const std::vector<ExtentBand>& extent,
        const Ring& footprint);

  void mark_shadows(Raster& ras) const;
  // Marks Raster::over (true when any pixel is): the pixels behind a line seen from the wearer's
  // side, lower than the eyes (LayoutLine::tall) and seen across most of the room
  // (CellOptions::over_span of the footprint's extent along it: a parapet, a
  // railing, a low wall; not a table), up to the shadow depth: what lies
  // there was seen over it. Only where nothing near the floor was seen does
  // that lower the cover (Raster::feet).
  bool mark_seen_over(Raster& ras) const;
  void mark_enclosed(Raster& ras) const;
  // The share of [ta, tb] along line `k` where it parts rooms though not
  // seen up to the ceiling (a wall the wearer walked past).
  double parting_share(size_t k, double ta, double tb) const;

  // Whether seen lines on both sides of p, parallel to each other, enclose it.
  bool enclosed(const V2& p) const {
    std::vector<std::pair<V2, double>> sides;
    return enclosed(p, sides);
  }
  // Whether the way from the viewpoint to p crosses no wall seen above the eyes.
  bool in_sight(const V2& p) const;

 private:
  bool enclosed(const V2& p, std::vector<std::pair<V2, double>>& sides) const;
  bool blocked(const V2& p, const V2& foot, size_t wall) const;
  template <class F>
  void behind_line(const Raster& ras, const LayoutLine& l, F f) const;
  void mark_parting();

  const std::vector<LayoutLine>& lines_;
  CellOptions o_;
  std::optional<V2> viewpoint_;
  std::vector<ExtentBand> room_extent_;
  // Per line: where it parts rooms though not seen up to the ceiling (empty: nowhere).
  std::vector<std::vector<uint8_t>> parting_;
  mutable std::vector<V2> facing_;  // enclosed()'s scratch space
  // Per line, the footprint's extent along it and across it.
  struct Extent {
    std::pair<double, double> t{1e30, -1e30}, off{1e30, -1e30};
    bool holds(const LayoutLine& l, const V2& p) const {
      const double a = l.t_of(p), b = l.offset_of(p);
      return a >= t.first && a <= t.second && b >= off.first && b <= off.second;
    }
  };
  std::vector<Extent> extent_;
};

}  // namespace holo
