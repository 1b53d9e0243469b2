#include "import_stage.h"

#include <nlohmann/json.hpp>

#include <cstdio>

#include "display.h"
#include "stage.h"

namespace holo {
namespace {

void run_import(const PipelineData&, const NoOptions&, ImportOut& out, const StageContext& ctx) {
  if (ctx.inputs.scan) {
    out.held = ctx.inputs.scan;
    return;
  }
  if (ctx.inputs.scan_path.empty()) ctx.fail("no scan given");
  out.held = std::make_shared<const Scan>(load_scan(ctx.inputs.scan_path));
  if (out.scan().dropped_nonfinite_points > 0)
    ctx.warn(std::to_string(out.scan().dropped_nonfinite_points) +
             " NaN points of an organised cloud were skipped");
  if (const Vec3d& o = out.scan().offset; !o.isZero()) {
    char b[200];
    std::snprintf(b, sizeof b,
                  "the scan lies far from the origin: recentred by (%.0f, %.0f, %.0f) m; the "
                  "final export adds it back, the other outputs are relative to it",
                  o.x(), o.y(), o.z());
    ctx.warn(b);
  }
}

size_t vertex_count(const Scan& s) {
  return s.is_point_cloud() ? s.points.size() : s.mesh.vertex_count();
}

void report_import(const Pipeline&, const ImportOut& out, nlohmann::json& j) {
  const Scan& s = out.scan();
  j["input"]["format"] = s.format;
  j["input"]["vertices"] = vertex_count(s);
  j["input"]["triangles"] = s.mesh.triangle_count();
  j["input"]["groups"] = s.mesh.group_names.size();
  // Every other position in the report is relative to this (zero for HoloLens scans).
  j["input"]["offset"] = {s.offset.x(), s.offset.y(), s.offset.z()};
}

void summarise_import(const Pipeline&, const ImportOut& out, std::vector<SummaryLine>& lines) {
  const Scan& s = out.scan();
  lines.push_back({"input", std::to_string(vertex_count(s)) + " vertices, " +
                                std::to_string(s.mesh.triangle_count()) + " triangles, " +
                                std::to_string(s.mesh.group_names.size()) + " groups"});
}

void show_import(const Pipeline&, const ImportOut& out, Display& d) {
  const Scan& s = out.scan();
  if (s.is_point_cloud())
    d.cloud({.key = "scan", .cloud = &s.points});
  else
    d.mesh({.key = "scan", .mesh = &s.mesh, .scan_surface = true});
}

}  // namespace

StageDef import_stage() {
  return Stage<NoOptions, ImportOut>("import", "Import", no_options(), run_import)
      .about("Reads the scan (OBJ, .room, PLY, PCD): its triangles or points, each chunk a group.")
      .reads(kReadsScan)
      .report(report_import)
      .summary(summarise_import)
      .display(show_import);
}

}  // namespace holo
