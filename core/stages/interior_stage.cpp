#include "interior_stage.h"

#include <nlohmann/json.hpp>

#include "display.h"
#include "downsample_stage.h"
#include "polygon2d.h"
#include "shell_stage.h"
#include "stage.h"

namespace holo {
namespace {

void run_interior(const PipelineData& in, const InteriorOptions& o, InteriorOut& out,
                  const StageContext& ctx) {
  const ShellOut& s = in.get<ShellOut>();
  const PointCloud& down = in.get<DownsampleOut>().cloud;
  if (s.polygon.size() < 3) ctx.fail("no shell to take the interior from");
  // The shell is a prism: the distance to it is the smaller of the vertical
  // distance to floor or ceiling and the distance to the polygon's boundary.
  V2 lo = s.polygon[0], hi = s.polygon[0];
  for (const V2& p : s.polygon) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  for (size_t i = 0; i < down.size(); ++i) {
    if ((i & 0xffff) == 0) ctx.step(double(i) / double(down.size()));
    const Vec3& p = down.positions[i];
    if (p.y() < s.floor_y + o.distance || p.y() > s.ceiling_y - o.distance) continue;
    const V2 q(p.x(), p.z());
    if (q.x() < lo.x() || q.y() < lo.y() || q.x() > hi.x() || q.y() > hi.y()) continue;
    if (!point_in_ring(s.polygon, q) || distance_to_ring(s.polygon, q) < o.distance) continue;
    out.points.push_back(uint32_t(i));
  }
  if (out.points.empty()) ctx.warn("the room is empty: no interior points");
}

void report_interior(const Pipeline&, const InteriorOut& out, nlohmann::json& j) {
  j["interior_points"] = out.points.size();
}

void show_interior(const Pipeline& p, const InteriorOut& out, Display& d) {
  show_shell_ghost(p, d);
  d.cloud({.key = "interior",
           .cloud = &p.get<DownsampleOut>().cloud,
           .frame = Frame::kAligned,
           .subset = &out.points});
}

const OptionTable<InteriorOptions>& interior_options() {
  static const OptionTable<InteriorOptions> t(
      "interior", {opt::real(&InteriorOptions::distance, "distance", "Distance from the shell", "m",
                             0.01, 1, "points closer than this to the shell belong to it")});
  return t;
}

}  // namespace

StageDef interior_stage() {
  return Stage<InteriorOptions, InteriorOut>("interior", "Interior points", interior_options(),
                                             run_interior)
      .about("The points inside the shell and away from its faces: what stands in the room.")
      .shows_inside()
      .report(report_interior)
      .display(show_interior);
}

}  // namespace holo
