#include "scan_frame_json.h"

#include "align_stage.h"
#include "floor_stage.h"
#include "pipeline.h"

namespace holo {

Vec3d floor_point_in_scan(const Pipeline& p, const Eigen::Vector2d& xz) {
  const FloorOut* fl = p.find<FloorOut>();
  const double fy = fl && fl->floor ? fl->floor->level() : 0.0;
  return p.get<AlignOut>().to_scan(Vec3d(xz.x(), fy, xz.y()));
}

nlohmann::json segment_json(const Pipeline& p, const Segment& s, bool excluded) {
  const Plane pl = p.get<AlignOut>().to_scan(s.plane);
  nlohmann::json j = {{"id", s.id},
                      {"plane", {pl.normal.x(), pl.normal.y(), pl.normal.z(), pl.d}},
                      {"inliers", s.inliers.size()},
                      {"area_seen_m2", s.area}};
  if (s.kind == SegmentKind::kWall) {
    j["length_m"] = s.length;
    j["height_m"] = s.height;
    j["start"] = vec_json(floor_point_in_scan(p, s.start));
    j["end"] = vec_json(floor_point_in_scan(p, s.end));
  }
  if (excluded) j["excluded"] = true;
  return j;
}

}  // namespace holo
