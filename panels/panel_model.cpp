#include "panel_model.h"

#include <algorithm>

#include <cmath>

#include "colours.h"
#include "report.h"
#include "report_helpers.h"
#include "stages/align_stage.h"
#include "stages/clean_stage.h"
#include "stages/floor_stage.h"
#include "stages/layout_stage.h"
#include "stages/shell_stage.h"
#include "stages/walls_stage.h"

namespace holo::panels {
namespace {

// Surface areas by orientation, as the HoloLens SDK's scan-quality numbers.
void surface_areas(const Pipeline& p, PanelModel& m) {
  const CleanOut* clean = p.find<CleanOut>();
  const AlignOut* align = p.find<AlignOut>();
  if (!clean || !align) return;
  const FloorOut* fl = p.find<FloorOut>();
  const Mesh& mesh = clean->mesh;
  const Eigen::Matrix3f rot = align->to_aligned.cast<float>();
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Vec3 c = mesh.face_cross(t);
    const double a = 0.5 * c.norm();
    m.total_area += a;
    if (a <= 0) continue;
    const float ny = (rot * c).normalized().y();
    if (std::abs(ny) > 0.9f) m.horizontal_area += a;
    if (std::abs(ny) < 0.3f) m.wall_area += a;
    if (ny > 0.9f && fl && fl->floor) {
      const Tri& f = mesh.triangles[t];
      const Vec3 mid =
          rot * ((mesh.vertices[f[0]] + mesh.vertices[f[1]] + mesh.vertices[f[2]]) / 3);
      if (std::abs(fl->floor->plane.signed_distance(mid.cast<double>())) < 0.1)
        m.floor_area_seen += a;
    }
  }
}

void segment_rows(const Pipeline& p, PanelModel& m) {
  const ShellOut* shell = p.find<ShellOut>();
  auto row = [&](const Segment& s) {
    SegmentRow r{s.id, s.kind, id_colour(s.id), s.inliers.size(), s.area, -1, s.length};
    if (shell && shell->cover.count(s.id)) r.coverage = shell->cover.at(s.id).coverage;
    m.segments.push_back(r);
  };
  if (const FloorOut* fl = p.find<FloorOut>()) {
    if (fl->floor) row(*fl->floor);
    if (fl->ceiling) row(*fl->ceiling);
    for (const auto& c : fl->candidates) m.horizontal.push_back({c.level, c.area, c.role, c.why});
  }
  if (const WallsOut* w = p.find<WallsOut>())
    for (const Segment& s : w->walls) row(s);
}

void room_numbers(const Pipeline& p, const ShellOut& s, PanelModel& m) {
  m.has_shell = true;
  m.watertight = s.watertight;
  m.floor_area = s.floor_area;
  m.ceiling_height = s.height;
  m.volume = s.volume;
  const AlignOut& al = p.get<AlignOut>();
  const size_t n = s.polygon.size();
  for (size_t i = 0; i < n; ++i) {
    m.wall_lengths.emplace_back(s.edge_labels[i], s.edge_length(i));
    const V2 mid = (s.polygon[i] + s.polygon[(i + 1) % n]) / 2;
    const Vec3d at = al.to_scan(Vec3d(mid.x(), (s.floor_y + s.ceiling_y) / 2, mid.y()));
    m.wall_spans.push_back({s.edge_labels[i], s.edge_length(i), at});
    m.perimeter += s.edge_length(i);
  }
}

}  // namespace

PanelModel build_panel_model(const Pipeline& p, const std::vector<StageStatus>& status) {
  PanelModel m;
  m.stages = status;
  surface_areas(p, m);
  segment_rows(p, m);
  if (const ObjectsOut* o = p.find<ObjectsOut>())
    for (const RoomObject& ob : o->objects)
      m.objects.push_back({ob.id, ob.kind, ob.suggestion, decision_of(p, ob), id_colour(ob.id),
                           ob.points.size(), ob.height});
  // By number (object-2 before object-10), as a person reads the list.
  std::sort(m.objects.begin(), m.objects.end(), [](const ObjectRow& a, const ObjectRow& b) {
    return a.id.size() != b.id.size() ? a.id.size() < b.id.size() : a.id < b.id;
  });
  if (const ShellOut* s = p.find<ShellOut>()) room_numbers(p, *s, m);
  if (const LayoutOut* lay = p.find<LayoutOut>(); lay && p.done("layout")) {
    for (const V2& q : lay->polygon) m.outline.push_back(floor_point_in_scan(p, q));
    const size_t n = lay->polygon.size();
    for (const Opening& o : lay->openings) {
      const V2 a = lay->polygon[o.edge], d = (lay->polygon[(o.edge + 1) % n] - a).normalized();
      m.openings.emplace_back(floor_point_in_scan(p, a + o.offset * d),
                              floor_point_in_scan(p, a + (o.offset + o.width) * d));
    }
  }
  m.warnings = warning_lines(p);
  return m;
}

}  // namespace holo::panels
