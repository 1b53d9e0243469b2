// Every face is labelled floor, ceiling or its wall's id (mesh/room_polygon
// chooses the polygon; shell.method=polyfit asks CGAL's PolyFit instead).
#include "shell_stage.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "align_stage.h"
#include "display.h"
#include "downsample_stage.h"
#include "floor_stage.h"
#include "io/output_files.h"
#include "mesh/mesh_check.h"
#include "mesh/polyfit_shell.h"
#include "mesh/room_polygon.h"
#include "mesh/triangulate.h"
#include "outline_stage.h"
#include "patches_stage.h"
#include "report_helpers.h"
#include "stage.h"
#include "walls_stage.h"

namespace holo {
namespace {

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

// The walls kept in the shell as lines in the floor plane.
std::vector<WallLine> wall_lines(const std::vector<Segment>& walls,
                                 const std::set<std::string>& ex) {
  std::vector<WallLine> lines;
  for (const Segment& w : walls) {
    if (ex.count(w.id)) continue;
    const V2 dir(-w.plane.normal.z(), w.plane.normal.x());
    lines.push_back({w.id, 0.5 * (w.start + w.end), dir.normalized()});
  }
  return lines;
}

// Without a ceiling (never seen, or excluded) the room is closed at the top of
// the scan: its 99.5th height percentile.
double scan_top(const PointCloud& down) {
  std::vector<float> ys;
  for (const Vec3& p : down.positions) ys.push_back(p.y());
  const size_t k = std::min(ys.size() - 1, size_t(double(ys.size()) * 0.995));
  std::nth_element(ys.begin(), ys.begin() + long(k), ys.end());
  return ys[k];
}

// PolyFit over the floor, the ceiling (unless open) and the walls kept in the
// shell; the prism stays when PolyFit fails or is not watertight.
void try_polyfit(const PipelineData& in, const ShellOptions& o, bool open_top, ShellOut& s,
                 const StageContext& ctx) {
  const FloorOut& fl = in.get<FloorOut>();
  const PointCloud& down = in.get<DownsampleOut>().cloud;
  SegmentLabels labels(down.size());
  std::vector<Plane> planes;
  auto use = [&](const Segment& seg) {
    labels.add(seg);
    planes.push_back(seg.plane);
  };
  use(*fl.floor);
  if (!open_top) use(*fl.ceiling);
  for (const Segment& w : in.get<WallsOut>().walls)
    if (!ctx.inputs.excluded.count(w.id)) use(w);
  try {
    Mesh pf = polyfit_shell(down.positions, down.normals, labels.of_point, labels.ids, planes,
                            {o.polyfit_fitting, o.polyfit_coverage, o.polyfit_complexity});
    orient_outward(pf);
    const MeshCheck pc = check_mesh(pf);
    if (pc.watertight())
      s.mesh = std::move(pf);
    else
      ctx.warn("PolyFit's surface is not watertight (" + pc.describe() + "): kept the prism");
  } catch (const Error& e) {
    ctx.warn(std::string(e.what()) + ": kept the prism");
  }
}

// Floor to ceiling, or to the scan's top when the ceiling is missing or excluded.
void set_heights(const PipelineData& in, const ShellOptions& o, bool open_top, ShellOut& s,
                 const StageContext& ctx) {
  const FloorOut& fl = in.get<FloorOut>();
  const std::string why =
      !fl.ceiling ? "no ceiling was found (an open top?)" : "the ceiling is excluded";
  if (open_top && o.open_top == ShellOptions::OpenTop::kFail)
    ctx.fail(why +
             ": the room cannot be closed (shell.open_top=fail); lower floor.min_area or set "
             "floor.ceiling_at if the scan saw part of it");
  s.floor_y = fl.floor->level();
  if (!open_top) {
    s.ceiling_y = fl.ceiling->level();
  } else {
    s.ceiling_y = scan_top(in.get<DownsampleOut>().cloud);
    s.ceiling_from_scan_top = true;
    if (s.ceiling_y - s.floor_y < 1.0)
      ctx.fail(why + ", and the scan reaches only " + std::to_string(s.ceiling_y - s.floor_y) +
               " m above the floor: the room cannot be closed");
    ctx.warn(why + ": closed the room at the top of the scan, " +
             std::to_string(s.ceiling_y - s.floor_y).substr(0, 5) + " m above the floor");
  }
  s.height = s.ceiling_y - s.floor_y;
}

// Each segment's share of its extent in the shell that its patch covers.
void measure_cover(const PatchesOut& patches, ShellOut& s) {
  for (const Patch& p : patches.patches) {
    double a = 0;
    if (p.id == "floor" || p.id == "ceiling") {
      a = s.floor_area;
    } else {
      for (size_t i = 0; i < s.polygon.size(); ++i)
        if (s.edge_labels[i] == p.id) a += s.edge_length(i) * s.height;
    }
    s.cover[p.id] = {a, a > 0 ? std::min(1.0, p.area / a) : 0.0};
  }
}

void measure(const RoomPolygon& rp, ShellOut& s, const StageContext& ctx) {
  const MeshCheck c = check_mesh(s.mesh);
  s.watertight = c.watertight();
  s.check = c.describe();
  s.floor_area = signed_area(s.polygon);
  s.volume = c.volume;
  for (size_t i = 0; i < s.polygon.size(); ++i) s.wall_area += s.edge_length(i) * s.height;
  if (!s.watertight) ctx.warn("the shell is not watertight: " + s.check);
  if (!rp.gaps.empty()) {
    double len = 0;
    for (const auto& g : rp.gaps) len += (g[1] - g[0]).norm();
    ctx.warn("closed " + std::to_string(rp.gaps.size()) +
             " gap(s) along the footprint where no wall was found (" +
             std::to_string(len).substr(0, 5) + " m in all: gap-N)");
  }
}

RoomPolygon choose_polygon(const std::vector<WallLine>& lines, const OutlineOut& ol,
                           const ShellOptions& o, const StageContext& ctx) {
  try {
    return room_polygon(lines, to_ring(ol.footprint[0]),
                        {o.cell, o.margin, o.min_cover, o.gap_distance});
  } catch (const StageError&) {
    throw;
  } catch (const Error& e) {
    ctx.fail(e.what());
  }
}

void run_shell(const PipelineData& in, const ShellOptions& o, ShellOut& s,
               const StageContext& ctx) {
  const auto& ex = ctx.inputs.excluded;
  const FloorOut& fl = in.get<FloorOut>();
  if (!fl.floor) ctx.fail("no floor was found, so the room cannot be closed (see floor.min_area)");
  if (ex.count("floor")) ctx.fail("the floor is excluded, so the room cannot be closed");
  const bool open_top = !fl.ceiling || ex.count("ceiling");
  const std::vector<Segment>& walls = in.get<WallsOut>().walls;
  const std::vector<WallLine> lines = wall_lines(walls, ex);
  if (lines.empty()) ctx.fail("no walls (none found, or all excluded): the room cannot be closed");
  const OutlineOut& ol = in.get<OutlineOut>();
  if (ol.footprint.empty()) ctx.fail("no footprint (outline stage) to close the room");
  set_heights(in, o, open_top, s, ctx);
  ctx.step(0.1);
  const RoomPolygon rp = choose_polygon(lines, ol, o, ctx);
  ctx.step(0.6);
  s.polygon = rp.polygon;
  s.edge_labels = rp.labels;
  s.cells = rp.cells;
  s.cells_kept = rp.cells_kept;
  s.mesh = extrude(rp.polygon, rp.labels, s.floor_y, s.ceiling_y, ctx.stage);
  if (o.method == ShellOptions::Method::kPolyfit) try_polyfit(in, o, open_top, s, ctx);
  measure(rp, s, ctx);
  measure_cover(in.get<PatchesOut>(), s);
  for (const Segment& w : walls)
    if (!ex.count(w.id) && std::find(rp.labels.begin(), rp.labels.end(), w.id) == rp.labels.end())
      ctx.warn(w.id + " is not part of the room's outline");
}

void report_shell(const Pipeline& p, const ShellOut& s, nlohmann::json& j) {
  j["shell"] = {{"watertight", s.watertight},
                {"check", s.check},
                {"floor_area_m2", s.floor_area},
                {"ceiling_height_m", s.height},
                {"volume_m3", s.volume},
                {"wall_area_m2", s.wall_area},
                {"triangles", s.mesh.triangle_count()},
                {"corners", s.polygon.size()},
                {"cells", s.cells},
                {"cells_kept", s.cells_kept},
                {"ceiling_from", s.ceiling_from_scan_top ? "scan top" : "ceiling plane"}};
  nlohmann::json edges = nlohmann::json::array();
  for (size_t i = 0; i < s.polygon.size(); ++i)
    edges.push_back(
        {{"label", s.edge_labels[i]},
         {"length_m", s.edge_length(i)},
         {"start", vec_json(floor_point_in_scan(p, s.polygon[i]))},
         {"end", vec_json(floor_point_in_scan(p, s.polygon[(i + 1) % s.polygon.size()]))}});
  j["shell"]["outline"] = edges;
  // Each patch's coverage of its segment, beside the patch.
  for (auto& e : j["patches"]) {
    const auto it = s.cover.find(e["id"].get<std::string>());
    if (it == s.cover.end()) continue;
    e["coverage"] = it->second.coverage;
    e["shell_area_m2"] = it->second.shell_area;
  }
}

void summarise_shell(const Pipeline&, const ShellOut& s, std::vector<SummaryLine>& lines) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s, %zu corners, floor %.2f m2, height %.3f m, volume %.2f m3",
                s.watertight ? "watertight" : s.check.c_str(), s.polygon.size(), s.floor_area,
                s.height, s.volume);
  lines.push_back({"shell", buf});
}

void write_shell(const Pipeline& p, const ShellOut& s, OutputFiles& files) {
  if (!s.mesh.empty()) files.export_mesh("shell.obj", p.get<AlignOut>().mesh_to_scan(s.mesh));
}

void show_shell(const Pipeline&, const ShellOut& s, Display& d) {
  d.mesh({.key = "shell", .mesh = &s.mesh, .frame = Frame::kAligned, .edges = true});
}

const OptionTable<ShellOptions>& shell_options() {
  using O = ShellOptions;
  static const OptionTable<O> t(
      "shell",
      {
          opt::real(&O::cell, "cell", "Cover raster", "m", 0.01, 0.5,
                    "raster size used to measure how much of a cell the footprint covers"),
          opt::real(&O::margin, "margin", "Footprint margin", "m", 0, 1,
                    "the footprint is grown by this much: walls a little outside it count"),
          opt::real(&O::min_cover, "min_cover", "Min cell cover", "ratio", 0.05, 0.95,
                    "cells of the wall arrangement covered more than this are the room"),
          opt::choice(&O::method, "method", "Method", {"prism", "polyfit"},
                      "prism: the floor polygon extruded; polyfit: CGAL PolyFit over the planes "
                      "(rooms that are not prisms)"),
          opt::real(&O::polyfit_fitting, "polyfit_fitting", "PolyFit fitting", "", 0, 1,
                    "weight of the data fitting term (method polyfit)"),
          opt::real(&O::polyfit_coverage, "polyfit_coverage", "PolyFit coverage", "", 0, 1,
                    "weight of the point coverage term (method polyfit)"),
          opt::real(&O::polyfit_complexity, "polyfit_complexity", "PolyFit complexity", "", 0, 1,
                    "weight of the model complexity term (method polyfit)"),
          opt::choice(&O::open_top, "open_top", "Without a ceiling", {"close", "fail"},
                      "close the room at the top of the scan, or stop with an error"),
          opt::real(&O::gap_distance, "gap_distance", "Gap distance", "m", 0.05, 2,
                    "footprint edges farther than this from every wall close a gap"),
      });
  return t;
}

}  // namespace

void show_shell_ghost(const Pipeline& p, Display& d) {
  d.mesh({.key = "shell",
          .mesh = &p.get<ShellOut>().mesh,
          .frame = Frame::kAligned,
          .ghost = true,
          .colour = Rgb{205, 205, 205}});
}

StageDef shell_stage() {
  return Stage<ShellOptions, ShellOut>("shell", "Room shell", shell_options(), run_shell)
      .shows_inside()
      .reads(kReadsExclusions)
      .report(report_shell)
      .summary(summarise_shell)
      .files(write_shell)
      .display(show_shell);
}

}  // namespace holo
