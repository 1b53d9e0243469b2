#include "plan_evidence.h"

#include <algorithm>
#include <cmath>

#include "pipeline.h"
#include "stages/downsample_stage.h"
#include "stages/floor_stage.h"
#include "stages/layout_stage.h"

namespace holo::panels {

bool PlanEvidence::cell_of(const V2& p, int& i, int& j) const {
  i = int(std::floor((p.x() - origin.x()) / cell));
  j = int(std::floor((p.y() - origin.y()) / cell));
  return i >= 0 && j >= 0 && i < width && j < height;
}

PlanEvidence make_plan_evidence(const Pipeline& p, double cell) {
  PlanEvidence ev;
  const LayoutOut* lay = p.find<LayoutOut>();
  const DownsampleOut* down = p.find<DownsampleOut>();
  const FloorOut* fl = p.find<FloorOut>();
  if (!lay || !down || !p.done("layout") || lay->polygon.empty()) return ev;
  const PointCloud& cloud = down->cloud;
  auto xz = [&](uint32_t k) { return V2(cloud.positions[k].x(), cloud.positions[k].z()); };
  V2 lo = lay->polygon[0], hi = lo;
  auto grow = [&](const V2& q) { lo = lo.cwiseMin(q), hi = hi.cwiseMax(q); };
  for (const V2& q : lay->polygon) grow(q);
  for (uint32_t k : lay->wall_points)
    if (k < cloud.size()) grow(xz(k));
  // A margin round it, and no more than 60 m a side (a stray point far away
  // would make an image of millions of empty cells).
  const V2 margin(0.5, 0.5), centre = (lo + hi) / 2, half(30, 30);
  lo = (lo - margin).cwiseMax(centre - half);
  hi = (hi + margin).cwiseMin(centre + half);
  ev.cell = cell;
  ev.eye_height = lay->eye_height;
  ev.origin = lo;
  ev.width = std::max(1, int(std::ceil((hi.x() - lo.x()) / cell)));
  ev.height = std::max(1, int(std::ceil((hi.y() - lo.y()) / cell)));
  ev.vertical.assign(size_t(ev.width) * size_t(ev.height), 0);
  ev.floor.assign(ev.vertical.size(), 0);
  ev.high.assign(ev.vertical.size(), 0);
  auto count = [&](std::vector<uint16_t>& into, uint32_t k) {
    int i = 0, j = 0;
    if (k < cloud.size() && ev.cell_of(xz(k), i, j)) {
      uint16_t& c = into[ev.index(i, j)];
      if (c < UINT16_MAX) ++c;
    }
  };
  const double floor_level = fl && fl->floor ? fl->floor->level() : -1e9;
  for (uint32_t k : lay->wall_points) {
    count(ev.vertical, k);
    if (k < cloud.size() && cloud.positions[k].y() - floor_level >= ev.eye_height)
      count(ev.high, k);
  }
  if (fl && fl->floor)
    for (uint32_t k : fl->floor->inliers) count(ev.floor, k);
  return ev;
}

}  // namespace holo::panels
