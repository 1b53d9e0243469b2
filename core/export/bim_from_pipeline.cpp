// make_bim_model (pipeline_exports.h): a pipeline run as a building model. The
// outline, walls and openings come from the floor plan (one frame, one
// reading of the edges for both exports); heights from the shell; objects
// from the final stage's decisions and the meshes stage.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "bim_model.h"
#include "error.h"
#include "import/import.h"
#include "pipeline.h"
#include "pipeline_exports.h"
#include "stages/final_stage.h"
#include "stages/import_stage.h"
#include "stages/layout_stage.h"
#include "stages/meshes_stage.h"
#include "stages/objects_stage.h"
#include "stages/shell_stage.h"

namespace holo {
namespace {

// The wall an opening of the plan is in: the nearest of those with its label
// (one wall seen on both sides of an alcove is two edges), else the nearest.
size_t wall_of(const std::vector<BimWall>& walls, const PlanOpening& o) {
  const bool labelled =
      std::any_of(walls.begin(), walls.end(), [&](const BimWall& w) { return w.label == o.wall; });
  size_t best = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < walls.size(); ++i) {
    if (labelled && walls[i].label != o.wall) continue;
    const double d = distance_to_segment((o.a + o.b) / 2, walls[i].a, walls[i].b);
    if (d < nearest) nearest = d, best = i;
  }
  return best;
}

// A wall's thickness where the scan saw its far face: the nearest candidate
// line beyond the wall's inner face, parallel to it, seen from the other side
// (its surfaces face away from the room) along a share of the wall; the
// parameter's thickness elsewhere. In plan coordinates, the lines converted
// (plan y = -z).
double wall_thickness(const LayoutOut& lay, const V2& a, const V2& b, const FinalOptions& o,
                      bool& measured) {
  measured = false;
  if (o.measured_wall <= 0) return o.wall_thickness;
  const V2 d = (b - a).normalized(), out(d.y(), -d.x());
  const V2 a_al(a.x(), -a.y()), b_al(b.x(), -b.y());  // the ends in the aligned frame
  const double sin_max = std::sin(o.far_face_angle * M_PI / 180);
  const double cos_facing = std::cos(o.far_face_angle * M_PI / 180 + M_PI / 4);
  double best = o.measured_wall;
  for (const LayoutLine& line : lay.lines) {
    const V2 dir = to_plan(line.dir), front = to_plan(line.front), at = to_plan(line.point);
    if (!line.seen_from_one_side()) continue;
    if (std::abs(dir.x() * d.y() - dir.y() * d.x()) > sin_max) continue;
    if (front.dot(out) < cos_facing) continue;
    const double depth = (at - a).dot(out);
    if (depth <= 0 || depth >= best) continue;
    double ta = line.t_of(a_al), tb = line.t_of(b_al);
    if (ta > tb) std::swap(ta, tb);
    if (line.seen_share(ta, tb) < o.far_face_seen) continue;
    best = depth;
    measured = true;
  }
  return measured ? best : o.wall_thickness;
}

void add_walls_and_openings(const Pipeline& p, const FloorPlan& plan, double height, BimModel& m) {
  const PlanRoom& room = plan.rooms.front();
  const FinalOptions& o = p.get<FinalOut>().options;
  const LayoutOut& lay = p.get<LayoutOut>();
  const size_t n = room.outline.size();
  std::vector<double> thickness(n);
  std::vector<bool> measured(n);
  for (size_t i = 0; i < n; ++i) {
    bool seen = false;
    thickness[i] = wall_thickness(lay, room.outline[i], room.outline[(i + 1) % n], o, seen);
    measured[i] = seen;
  }
  m.walls = bim_walls(room.outline, height, thickness);
  for (size_t i = 0; i < n; ++i) m.walls[i].measured = measured[i];
  std::map<std::string, int> uses;
  for (size_t i = 0; i < m.walls.size() && i < room.walls.size(); ++i) {
    const PlanWall& w = room.walls[i];
    m.walls[i].label = w.label.empty() ? "edge-" + std::to_string(i + 1) : w.label;
    const int use = ++uses[m.walls[i].label];
    m.walls[i].id = m.walls[i].label + (use > 1 ? " (" + std::to_string(use) + ")" : "");
    m.walls[i].kind = w.kind;
    m.walls[i].seen = w.seen;
  }
  for (const PlanOpening& o : plan.openings) {
    BimOpening b;
    b.id = o.id;
    b.door = o.door;
    b.wall = wall_of(m.walls, o);
    const BimWall& w = m.walls[b.wall];
    const V2 d = (w.b - w.a).normalized();
    b.offset = std::min((o.a - w.a).dot(d), (o.b - w.a).dot(d));
    b.width = o.width;
    b.sill = o.sill;
    b.head = o.head;
    m.openings.push_back(b);
  }
}

// The kept objects' meshes, from the aligned frame to IFC's.
void add_objects(const Pipeline& p, const FinalOut& f, double floor_y, BimModel& m) {
  const auto& objects = p.get<ObjectsOut>().objects;
  const auto& meshes = p.get<MeshesOut>().meshes;
  for (size_t k = 0; k < objects.size() && k < meshes.size(); ++k) {
    const auto it = f.decisions.find(objects[k].id);
    if (it == f.decisions.end() || it->second != Decision::kKeep || meshes[k].empty()) continue;
    BimObject o;
    o.id = objects[k].id;
    o.pillar = objects[k].kind == ObjectKind::kPillar;
    for (const Vec3& v : meshes[k].vertices)
      o.vertices.emplace_back(v.x(), -v.z(), v.y() - floor_y);
    for (const Tri& t : meshes[k].triangles) o.triangles.push_back({t[0], t[1], t[2]});
    m.objects.push_back(std::move(o));
  }
}

}  // namespace

BimModel make_bim_model(const Pipeline& p, const std::string& file_name) {
  const FinalOut* f = p.find<FinalOut>();
  if (!f)
    throw Error(
        "building model: the final model is not built (run the pipeline to its final stage)");
  const FloorPlan plan = make_floor_plan(p);
  const ShellOut& shell = p.get<ShellOut>();
  const double h = shell.height, slab = f->options.slab_thickness;
  BimModel m;
  m.name = plan.title;
  m.file_name = file_name;
  m.timestamp = bim_timestamp(p.inputs().scan_path);
  m.seed = scan_seed(p.get<ImportOut>().content_seed());
  m.elevation = shell.floor_y;
  for (size_t r = 0; r < plan.rooms.size(); ++r) {
    const PlanRoom& room = plan.rooms[r];
    // The first room is the shell's: its volume is the closed mesh's.
    m.spaces.push_back({room.id, room.outline, h, room.area, room.perimeter,
                        r == 0 ? shell.volume : room.area * h});
  }
  add_walls_and_openings(p, plan, h, m);
  const Ring& outline = plan.rooms.front().outline;
  m.slabs.push_back({"floor", outline, -slab, slab});
  if (!shell.ceiling_from_scan_top) m.slabs.push_back({"ceiling", outline, h, slab});
  add_objects(p, *f, shell.floor_y, m);
  return m;
}

}  // namespace holo
