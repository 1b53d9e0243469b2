#include "panel_model.h"

#include <cmath>

#include "decisions.h"
#include "io/ply_writer.h"

namespace holo::panels {
namespace {
std::array<uint8_t, 3> colour_of(const std::string& id) {
  const Rgb c = id_colour(id);
  return {c[0], c[1], c[2]};
}
}  // namespace

PanelModel build_panel_model(const Pipeline& p, const std::vector<StageStatus>& status) {
  PanelModel m;
  m.stages = status;
  const PipelineData& d = p.data();
  if (p.done(Pipeline::stage_index("clean"))) {
    // Surface areas by orientation, as the HoloLens SDK's scan-quality numbers.
    const Eigen::Matrix3f rot = d.to_aligned.cast<float>();
    for (size_t t = 0; t < d.mesh.triangles.size(); ++t) {
      const Vec3 c = d.mesh.face_cross(t);
      const double a = 0.5 * c.norm();
      m.total_area += a;
      if (a <= 0) continue;
      const float ny = (rot * c).normalized().y();
      if (std::abs(ny) > 0.9f) m.horizontal_area += a;
      if (std::abs(ny) < 0.3f) m.wall_area += a;
      if (ny > 0.9f && d.floor) {
        const Tri& f = d.mesh.triangles[t];
        const Vec3 mid =
            rot * ((d.mesh.vertices[f[0]] + d.mesh.vertices[f[1]] + d.mesh.vertices[f[2]]) / 3);
        if (std::abs(d.floor->plane.signed_distance(mid.cast<double>())) < 0.1)
          m.floor_area_seen += a;
      }
    }
  }
  const bool shell = p.done(Pipeline::stage_index("shell"));
  auto coverage = [&](const std::string& id) {
    if (!shell) return -1.0;
    for (const auto& pa : d.patches)
      if (pa.id == id) return pa.coverage;
    return -1.0;
  };
  if (p.done(Pipeline::stage_index("floor"))) {
    if (d.floor)
      m.segments.push_back({"floor", "floor", colour_of("floor"), d.floor->inliers.size(),
                            d.floor->area, coverage("floor"), 0});
    if (d.ceiling)
      m.segments.push_back({"ceiling", "ceiling", colour_of("ceiling"), d.ceiling->inliers.size(),
                            d.ceiling->area, coverage("ceiling"), 0});
  }
  if (p.done(Pipeline::stage_index("walls")))
    for (size_t k = 0; k < d.walls.size(); ++k) {
      const Segment& w = d.walls[k];
      m.segments.push_back(
          {w.id, "wall", colour_of(w.id), w.inliers.size(), w.area, coverage(w.id), w.length});
    }
  if (p.done(Pipeline::stage_index("objects")))
    for (size_t k = 0; k < d.objects.size(); ++k) {
      const RoomObject& o = d.objects[k];
      const std::string dec = decision_of(p, o);
      m.objects.push_back(
          {o.id, o.kind, o.suggestion, dec, colour_of(o.id), o.points.size(), o.height});
    }
  if (p.done(Pipeline::stage_index("shell"))) {
    const Shell& s = d.shell;
    m.has_shell = true;
    m.watertight = s.watertight;
    m.floor_area = s.floor_area;
    m.ceiling_height = s.height;
    m.volume = s.volume;
    for (size_t i = 0; i < s.polygon.size(); ++i)
      m.wall_lengths.emplace_back(s.edge_labels[i],
                                  (s.polygon[(i + 1) % s.polygon.size()] - s.polygon[i]).norm());
  }
  for (const auto& [stage, list] : d.warnings)
    for (const auto& w : list) m.warnings.push_back(stage + ": " + w);
  return m;
}

}  // namespace holo::panels
