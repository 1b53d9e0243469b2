// The layout's outline extruded from the floor to the ceiling (mesh/room_prism),
// or CGAL's PolyFit over the same planes (shell.method=polyfit). Every face is
// labelled floor, ceiling, its wall's id, gap-N, door-N or window-N.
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
#include "layout_stage.h"
#include "mesh/mesh_check.h"
#include "mesh/polyfit_shell.h"
#include "mesh/room_prism.h"
#include "patches_stage.h"
#include "scan_frame_json.h"
#include "stage.h"
#include "walls_stage.h"

namespace holo {
namespace {

// Without a ceiling (never seen, or excluded) the room is closed at the top of
// the scan: its 99.5th height percentile.
double scan_top(const PointCloud& down) {
  std::vector<float> ys;
  for (const Vec3& p : down.positions) ys.push_back(p.y());
  const size_t k = std::min(ys.size() - 1, size_t(double(ys.size()) * 0.995));
  std::nth_element(ys.begin(), ys.begin() + long(k), ys.end());
  return ys[k];
}

// PolyFit over the floor, the ceiling (unless open) and the outline's walls,
// each point given to the plane it lies on; the prism stays when PolyFit
// fails or is not watertight.
void try_polyfit(const PipelineData& in, const ShellOptions& o, bool open_top, ShellOut& s,
                 const StageContext& ctx) {
  const FloorOut& fl = in.get<FloorOut>();
  const LayoutOut& lay = in.get<LayoutOut>();
  const PointCloud& down = in.get<DownsampleOut>().cloud;
  SegmentLabels labels(down.size());
  std::vector<Plane> planes;
  auto use = [&](const Segment& seg) {
    labels.add(seg);
    planes.push_back(seg.plane);
  };
  use(*fl.floor);
  if (!open_top) use(*fl.ceiling);
  for (size_t i = 0; i < lay.polygon.size(); ++i) {
    const V2 a = lay.polygon[i], b = lay.polygon[(i + 1) % lay.polygon.size()];
    const V2 in2 = V2(-(b - a).y(), (b - a).x()).normalized();  // left of a CCW edge: inside
    Segment w;
    w.id = lay.edges[i].label;
    w.plane.normal = Vec3d(in2.x(), 0, in2.y());
    w.plane.d = -w.plane.normal.dot(Vec3d(a.x(), 0, a.y()));
    for (uint32_t k = 0; k < down.size(); ++k)
      if (!labels.labelled(k) &&
          std::abs(w.plane.signed_distance(down.positions[k].cast<double>())) < 0.05 &&
          std::abs(down.normals[k].cast<double>().dot(w.plane.normal)) > 0.8)
        w.inliers.push_back(k);
    use(w);
  }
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
        if (s.edges[i].label == p.id) a += s.edge_length(i) * s.height;
    }
    s.cover[p.id] = {a, a > 0 ? std::min(1.0, p.area / a) : 0.0};
  }
}

void measure(ShellOut& s, const StageContext& ctx) {
  const MeshCheck c = check_mesh(s.mesh);
  s.watertight = c.watertight();
  s.check = c.describe();
  s.floor_area = signed_area(s.polygon);
  s.volume = c.volume;
  for (size_t i = 0; i < s.polygon.size(); ++i) s.wall_area += s.edge_length(i) * s.height;
  if (!s.watertight) ctx.warn("the shell is not watertight: " + s.check);
}

std::vector<PrismOpening> prism_openings(const LayoutOut& lay) {
  std::vector<PrismOpening> ops;
  for (const Opening& o : lay.openings)
    ops.push_back({o.id, o.edge, o.offset, o.width, o.sill, o.head});
  return ops;
}

void run_shell(const PipelineData& in, const ShellOptions& o, ShellOut& s,
               const StageContext& ctx) {
  const auto& ex = ctx.inputs.excluded;
  const FloorOut& fl = in.get<FloorOut>();
  if (!fl.floor) ctx.fail("no floor was found, so the room cannot be closed (see floor.min_area)");
  if (ex.count("floor")) ctx.fail("the floor is excluded, so the room cannot be closed");
  const bool open_top = !fl.ceiling || ex.count("ceiling");
  const LayoutOut& lay = in.get<LayoutOut>();
  if (lay.polygon.size() < 3) ctx.fail("the layout has no outline: the room cannot be closed");
  set_heights(in, o, open_top, s, ctx);
  s.polygon = lay.polygon;
  s.edges = lay.edges;
  try {
    s.mesh =
        room_prism(s.polygon, edge_labels(s.edges), s.floor_y, s.ceiling_y, prism_openings(lay));
  } catch (const Error& e) {
    ctx.fail(e.what());
  }
  ctx.step(0.6);
  if (o.method == ShellOptions::Method::kPolyfit) try_polyfit(in, o, open_top, s, ctx);
  measure(s, ctx);
  measure_cover(in.get<PatchesOut>(), s);
  for (const Segment& w : in.get<WallsOut>().walls)
    if (!ex.count(w.id) && std::none_of(s.edges.begin(), s.edges.end(),
                                        [&](const OutlineEdge& e) { return e.label == w.id; }))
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
                {"ceiling_from", s.ceiling_from_scan_top ? "scan top" : "ceiling plane"}};
  nlohmann::json edges = nlohmann::json::array();
  for (size_t i = 0; i < s.polygon.size(); ++i)
    edges.push_back(
        {{"label", s.edges[i].label},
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
      .about(
          "The watertight room: the outline raised from floor to ceiling (or PolyFit); sides never "
          "seen become gap walls.")
      .shows_inside()
      .reads(kReadsExclusions)
      .report(report_shell)
      .summary(summarise_shell)
      .files(write_shell)
      .display(show_shell);
}

}  // namespace holo
