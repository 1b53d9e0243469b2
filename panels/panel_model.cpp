#include "panel_model.h"

#include <algorithm>

#include <cmath>

#include "colours.h"
#include "polygon2d.h"
#include "report.h"
#include "stages/align_stage.h"
#include "stages/clean_stage.h"
#include "stages/floor_stage.h"
#include "stages/layout_stage.h"
#include "stages/scan_frame_json.h"
#include "stages/shell_stage.h"
#include "stages/walls_stage.h"

namespace holo::panels {
namespace {

// m above the floor: where a wall's label sits before the shell gives the ceiling.
constexpr double kLabelHeight = 1.2;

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
      const Vec3 mid = align->to_aligned_frame(
          Vec3((mesh.vertices[f[0]] + mesh.vertices[f[1]] + mesh.vertices[f[2]]) / 3));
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

// Each wall's label and length, and where its label sits (height `y` above
// the aligned frame's origin, scan frame): the shell's walls, or before the
// shell the outline's (both have polygon, edges and edge_length).
template <class Outline>
void wall_numbers(const AlignOut& al, const Outline& o, double y, PanelModel& m) {
  const size_t n = o.polygon.size();
  for (size_t i = 0; i < n; ++i) {
    const V2 mid = (o.polygon[i] + o.polygon[(i + 1) % n]) / 2;
    m.wall_lengths.push_back({o.edges[i].label, o.edges[i].kind, o.edge_length(i)});
    const V2 a = o.polygon[i], b = o.polygon[(i + 1) % n];
    m.wall_spans.push_back(
        {o.edges[i].label, o.edge_length(i), al.to_scan(Vec3d(mid.x(), y, mid.y())),
         al.to_scan(Vec3d(a.x(), y, a.y())), al.to_scan(Vec3d(b.x(), y, b.y()))});
    m.perimeter += o.edge_length(i);
  }
}

void room_numbers(const Pipeline& p, const ShellOut& s, PanelModel& m) {
  m.has_shell = true;
  m.watertight = s.watertight;
  m.floor_area = s.floor_area;
  m.ceiling_height = s.height;
  m.volume = s.volume;
  wall_numbers(p.get<AlignOut>(), s, (s.floor_y + s.ceiling_y) / 2, m);
}

// Before the shell stage has run (the layout stage shown, or an edit made
// there): the walls' labels and lengths and the floor's area from the
// outline itself, so they do not vanish with each edit until a later stage.
void outline_numbers(const Pipeline& p, const LayoutOut& lay, PanelModel& m) {
  const FloorOut* fl = p.find<FloorOut>();
  wall_numbers(p.get<AlignOut>(), lay, (fl && fl->floor ? fl->floor->level() : 0.0) + kLabelHeight,
               m);
  m.floor_area = std::abs(signed_area(lay.polygon));
}

void plan_model(const Pipeline& p, const LayoutOut& lay, PlanModel& m) {
  m.valid = true;
  m.step_angle = lay.edits.step_angle;
  const AlignOut& al = p.get<AlignOut>();
  m.to_scan = al.to_aligned.transpose();
  m.scan_anchor = al.anchor;
  const FloorOut* fl = p.find<FloorOut>();
  m.floor_y = fl && fl->floor ? fl->floor->level() : 0.0;
  if (fl && fl->floor) {  // as the layout stage reads an edit's point (apply_edits)
    const Plane f = al.to_scan(fl->floor->plane);
    if (std::abs(f.normal.y()) > 1e-6) m.scan_floor_y = -f.d / f.normal.y();
  }
  m.outline = lay.polygon;
  m.labels = edge_labels(lay.edges);
  const size_t n = lay.polygon.size();
  for (const Opening& o : lay.openings) {
    const V2 a = lay.polygon[o.edge], d = (lay.polygon[(o.edge + 1) % n] - a).normalized();
    m.openings.push_back(
        {o.id, o.kind, a + o.offset * d, a + (o.offset + o.width) * d, o.width, o.sill, o.head});
  }
  for (size_t i = 1; i < lay.rooms.size(); ++i)
    m.other_rooms.push_back({lay.rooms[i].id, lay.rooms[i].polygon, lay.rooms[i].area});
  m.directions = lay.directions;
  for (const LayoutLine& l : lay.lines)
    if (!l.excluded &&
        (l.source == LayoutLine::Source::kWall || l.source == LayoutLine::Source::kEvidence))
      m.walls.push_back({l.point, l.dir, l.wall.empty() ? "a seen wall's line" : l.wall});
  m.evidence = make_plan_evidence(p);
}

}  // namespace

V2 PlanModel::plan_of(const Eigen::Vector2d& xz) const {
  const Vec3d a = to_scan.transpose() * (Vec3d(xz.x(), scan_floor_y, xz.y()) - scan_anchor);
  return {a.x(), a.z()};
}

Eigen::Vector2d PlanModel::edit_point(const V2& q) const {
  // plan_of is affine in (x, z): solve it for q.
  const Eigen::Matrix3d r = to_scan.transpose();
  Eigen::Matrix2d m;
  m << r(0, 0), r(0, 2), r(2, 0), r(2, 2);
  const Vec3d off = r * (Vec3d(0, scan_floor_y, 0) - scan_anchor);
  const Eigen::Vector2d rhs(q.x() - off.x(), q.y() - off.z());
  return m.inverse() * rhs;
}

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
  const ShellOut* shell = p.find<ShellOut>();
  if (shell) room_numbers(p, *shell, m);
  if (const LayoutOut* lay = p.find<LayoutOut>(); lay && p.done("layout")) {
    plan_model(p, *lay, m.plan);
    if (!shell) outline_numbers(p, *lay, m);
  }
  m.warnings = warning_lines(p);
  return m;
}

}  // namespace holo::panels
