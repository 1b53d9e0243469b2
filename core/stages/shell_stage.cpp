// shell: the watertight room. The walls become lines in the floor plane,
// extended until they meet (CGAL arrangement, mesh/room_polygon); the cells the
// footprint covers make up the floor polygon, which is closed between the
// floor and the ceiling. Every face is labelled floor, ceiling or its wall's id.
#include <algorithm>
#include <cmath>
#include <map>

#include "mesh/mesh_check.h"
#include "mesh/polyfit_shell.h"
#include "mesh/room_polygon.h"
#include "mesh/triangulate.h"
#include "stage.h"

namespace holo {
namespace {

double height_of(const Segment& s) {
  return -s.plane.d / s.plane.normal.y();
}

// The floor polygon extruded from floor_y to ceiling_y, faces outward.
Mesh extrude(const Ring& poly, const std::vector<std::string>& labels, double y0, double y1,
             const std::string& stage) {
  const Triangulation2 t = triangulate_rings({poly});
  if (t.points.size() != poly.size()) throw StageError(stage, "the floor polygon crosses itself");
  // Triangulation points back to polygon corners: the coordinates are exact.
  std::map<std::pair<double, double>, uint32_t> corner;
  for (size_t i = 0; i < poly.size(); ++i) corner[{poly[i].x(), poly[i].y()}] = uint32_t(i);
  std::vector<uint32_t> to_corner;
  for (const V2& p : t.points) {
    const auto it = corner.find({p.x(), p.y()});
    if (it == corner.end()) throw StageError(stage, "the floor polygon crosses itself");
    to_corner.push_back(it->second);
  }
  Mesh m;
  const uint32_t n = uint32_t(poly.size());
  for (const V2& p : poly) m.vertices.emplace_back(float(p.x()), float(y0), float(p.y()));
  for (const V2& p : poly) m.vertices.emplace_back(float(p.x()), float(y1), float(p.y()));
  auto group = [&](const std::string& name) {
    auto it = std::find(m.group_names.begin(), m.group_names.end(), name);
    if (it != m.group_names.end()) return uint32_t(it - m.group_names.begin());
    m.group_names.push_back(name);
    return uint32_t(m.group_names.size() - 1);
  };
  // Counter-clockwise in (x, z) faces down (-y): right for the floor seen from outside.
  const uint32_t gf = group("floor"), gc = group("ceiling");
  for (const auto& t3 : t.triangles) {
    const Tri tr = {to_corner[t3[0]], to_corner[t3[1]], to_corner[t3[2]]};
    m.triangles.push_back({tr[0], tr[1], tr[2]});
    m.triangle_group.push_back(gf);
    m.triangles.push_back({n + tr[0], n + tr[2], n + tr[1]});
    m.triangle_group.push_back(gc);
  }
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t j = (i + 1) % n, g = group(labels[i]);
    m.triangles.push_back({i, n + j, j});
    m.triangles.push_back({i, n + i, n + j});
    m.triangle_group.push_back(g);
    m.triangle_group.push_back(g);
  }
  return m;
}

void run_shell(PipelineData& d, const StageContext& ctx) {
  d.shell = {};
  const auto& ex = ctx.excluded;
  if (!d.floor) ctx.fail("no floor was found, so the room cannot be closed (see floor.min_area)");
  if (ex.count("floor")) ctx.fail("the floor is excluded, so the room cannot be closed");
  // No ceiling (the wearer never looked up, or it was excluded): close the room
  // at the top of the scan, or stop, as the user chose.
  const bool open_top = !d.ceiling || ex.count("ceiling");
  const std::string why =
      !d.ceiling ? "no ceiling was found (an open top?)" : "the ceiling is excluded";
  if (open_top && ctx.params.get_choice("shell.open_top") == "fail")
    ctx.fail(why +
             ": the room cannot be closed (shell.open_top=fail); lower floor.min_share or "
             "floor.min_area if the scan saw part of it");
  std::vector<WallLine> lines;
  for (const Segment& w : d.walls) {
    if (ex.count(w.id)) continue;
    const V2 dir(-w.plane.normal.z(), w.plane.normal.x());
    lines.push_back({w.id, 0.5 * (w.start + w.end), dir.normalized()});
  }
  if (lines.empty()) ctx.fail("no walls (none found, or all excluded): the room cannot be closed");
  if (d.outline.footprint.empty()) ctx.fail("no footprint (outline stage) to close the room");
  ctx.step(0.1);

  RoomPolygonOptions o;
  o.cell = ctx.p("cell");
  o.margin = ctx.p("margin");
  o.min_cover = ctx.p("min_cover");
  o.gap_distance = ctx.p("gap_distance");
  RoomPolygon rp;
  try {
    rp = room_polygon(lines, to_ring(d.outline.footprint[0]), o);
  } catch (const StageError&) {
    throw;
  } catch (const Error& e) {
    ctx.fail(e.what());
  }
  ctx.step(0.6);
  Shell& s = d.shell;
  s.polygon = rp.polygon;
  s.edge_labels = rp.labels;
  s.cells = rp.cells;
  s.cells_kept = rp.cells_kept;
  s.floor_y = height_of(*d.floor);
  if (!open_top) {
    s.ceiling_y = height_of(*d.ceiling);
  } else {
    std::vector<float> ys;
    for (const Vec3& p : d.down.positions) ys.push_back(p.y());
    const size_t k = std::min(ys.size() - 1, size_t(double(ys.size()) * 0.995));
    std::nth_element(ys.begin(), ys.begin() + long(k), ys.end());
    s.ceiling_y = ys[k];
    s.ceiling_from_scan_top = true;
    if (s.ceiling_y - s.floor_y < 1.0)
      ctx.fail(why + ", and the scan reaches only " + std::to_string(s.ceiling_y - s.floor_y) +
               " m above the floor: the room cannot be closed");
    d.warnings["shell"].push_back(why + ": closed the room at the top of the scan, " +
                                  std::to_string(s.ceiling_y - s.floor_y).substr(0, 5) +
                                  " m above the floor");
  }
  s.height = s.ceiling_y - s.floor_y;
  s.mesh = extrude(rp.polygon, rp.labels, s.floor_y, s.ceiling_y, ctx.stage);
  if (ctx.params.get_choice("shell.method") == "polyfit") {
    // PolyFit over the floor, the ceiling and the walls kept in the shell.
    std::vector<std::string> ids;
    std::vector<Plane> planes;
    std::vector<int> remap(2 + d.walls.size(), -1);
    auto use = [&](const Segment& seg, size_t label) {
      remap[label] = int(ids.size());
      ids.push_back(seg.id);
      planes.push_back(seg.plane);
    };
    use(*d.floor, 0);
    if (!open_top) use(*d.ceiling, 1);
    for (size_t k = 0; k < d.walls.size(); ++k)
      if (!ex.count(d.walls[k].id)) use(d.walls[k], 2 + k);
    std::vector<int> plane(d.down.size(), -1);
    for (size_t i = 0; i < d.down.size(); ++i)
      if (d.down.labels[i] >= 0 && size_t(d.down.labels[i]) < remap.size())
        plane[i] = remap[size_t(d.down.labels[i])];
    try {
      Mesh pf = polyfit_shell(
          d.down.positions, d.down.normals, plane, ids, planes,
          {ctx.p("polyfit_fitting"), ctx.p("polyfit_coverage"), ctx.p("polyfit_complexity")});
      orient_outward(pf);
      const MeshCheck pc = check_mesh(pf);
      if (pc.watertight())
        s.mesh = std::move(pf);
      else
        d.warnings["shell"].push_back("PolyFit's surface is not watertight (" + pc.describe() +
                                      "): kept the prism");
    } catch (const Error& e) {
      d.warnings["shell"].push_back(std::string(e.what()) + ": kept the prism");
    }
  }
  const MeshCheck c = check_mesh(s.mesh);
  s.watertight = c.watertight();
  s.check = c.describe();
  s.floor_area = signed_area(rp.polygon);
  s.volume = c.volume;
  for (size_t i = 0; i < rp.polygon.size(); ++i)
    s.wall_area += (rp.polygon[(i + 1) % rp.polygon.size()] - rp.polygon[i]).norm() * s.height;
  if (!s.watertight) d.warnings["shell"].push_back("the shell is not watertight: " + s.check);
  if (!rp.gaps.empty()) {
    double len = 0;
    for (const auto& g : rp.gaps) len += (g[1] - g[0]).norm();
    d.warnings["shell"].push_back("closed " + std::to_string(rp.gaps.size()) +
                                  " gap(s) along the footprint where no wall was found (" +
                                  std::to_string(len).substr(0, 5) + " m in all: gap-N)");
  }

  // Each patch's coverage: its area over its segment's area in the shell.
  for (Patch& p : d.patches) {
    double a = 0;
    if (p.id == "floor" || p.id == "ceiling") {
      a = s.floor_area;
    } else {
      for (size_t i = 0; i < rp.polygon.size(); ++i)
        if (rp.labels[i] == p.id)
          a += (rp.polygon[(i + 1) % rp.polygon.size()] - rp.polygon[i]).norm() * s.height;
    }
    p.shell_area = a;
    p.coverage = a > 0 ? std::min(1.0, p.area / a) : 0.0;
  }
  for (const Segment& w : d.walls)
    if (!ex.count(w.id) && std::find(rp.labels.begin(), rp.labels.end(), w.id) == rp.labels.end())
      d.warnings["shell"].push_back(w.id + " is not part of the room's outline");
}

}  // namespace

StageDef shell_stage() {
  return {"shell",
          "Room shell",
          {
              real_param("shell.cell", "Cover raster", "m", 0.01, 0.5, 0.05,
                         "raster size used to measure how much of a cell the footprint covers"),
              real_param("shell.margin", "Footprint margin", "m", 0, 1, 0.15,
                         "the footprint is grown by this much: walls a little outside it count"),
              real_param("shell.min_cover", "Min cell cover", "ratio", 0.05, 0.95, 0.5,
                         "cells of the wall arrangement covered more than this are the room"),
              choice_param("shell.method", "Method", {"prism", "polyfit"}, 0,
                           "prism: the floor polygon extruded; polyfit: CGAL PolyFit over the "
                           "planes (rooms that are not prisms)"),
              real_param("shell.polyfit_fitting", "PolyFit fitting", "", 0, 1, 0.43,
                         "weight of the data fitting term (method polyfit)"),
              real_param("shell.polyfit_coverage", "PolyFit coverage", "", 0, 1, 0.27,
                         "weight of the point coverage term (method polyfit)"),
              real_param("shell.polyfit_complexity", "PolyFit complexity", "", 0, 1, 0.3,
                         "weight of the model complexity term (method polyfit)"),
              choice_param("shell.open_top", "Without a ceiling", {"close", "fail"}, 0,
                           "close the room at the top of the scan, or stop with an error"),
              real_param("shell.gap_distance", "Gap distance", "m", 0.05, 2, 0.3,
                         "footprint edges farther than this from every wall close a gap"),
          },
          run_shell};
}

}  // namespace holo
