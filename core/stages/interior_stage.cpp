// interior: the scan points inside the shell and farther than a set distance
// from it: what is left once the room's surfaces are taken away.
#include "polygon2d.h"
#include "stage.h"

namespace holo {
namespace {

void run_interior(PipelineData& d, const StageContext& ctx) {
  d.interior.clear();
  const Shell& s = d.shell;
  if (s.polygon.size() < 3) ctx.fail("no shell to take the interior from");
  const double dist = ctx.p("distance");
  // The shell is a prism: the distance to it is the smaller of the vertical
  // distance to floor or ceiling and the distance to the polygon's boundary.
  V2 lo = s.polygon[0], hi = s.polygon[0];
  for (const V2& p : s.polygon) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  for (size_t i = 0; i < d.down.size(); ++i) {
    if ((i & 0xffff) == 0) ctx.step(double(i) / double(d.down.size()));
    const Vec3& p = d.down.positions[i];
    if (p.y() < s.floor_y + dist || p.y() > s.ceiling_y - dist) continue;
    const V2 q(p.x(), p.z());
    if (q.x() < lo.x() || q.y() < lo.y() || q.x() > hi.x() || q.y() > hi.y()) continue;
    if (!point_in_ring(s.polygon, q) || distance_to_ring(s.polygon, q) < dist) continue;
    d.interior.push_back(uint32_t(i));
  }
  if (d.interior.empty()) d.warnings["interior"].push_back("the room is empty: no interior points");
}

}  // namespace

StageDef interior_stage() {
  return {"interior",
          "Interior points",
          {real_param("interior.distance", "Distance from the shell", "m", 0.01, 1, 0.1,
                      "points closer than this to the shell belong to it")},
          run_interior};
}

}  // namespace holo
