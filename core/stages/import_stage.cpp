#include "import_stage.h"

#include <nlohmann/json.hpp>

#include <cstdio>

#include "display.h"
#include "stage.h"

namespace holo {
namespace {

// The file's frame turned right (scan_frame_guess.h): in place for a scan
// read here, on a copy for one handed over (only when something changes).
std::shared_ptr<const Scan> fix_frame(Scan&& read, std::shared_ptr<const Scan> given,
                                      const ImportOptions& o, ImportOut& out,
                                      const StageContext& ctx) {
  const FrameGuessOptions fo{o.winding, o.up, o.scale.value_or(0), o.up_ratio, o.up_ratio_alone};
  out.frame = guess_scan_frame(given ? *given : read, fo);
  for (const auto& w : out.frame.warnings) ctx.warn(w);
  if (given && !out.frame.changes()) return given;
  // Not made const: a single pass hands its mesh on (Pipeline::hand_on_scan).
  auto s = given ? std::make_shared<Scan>(*given) : std::make_shared<Scan>(std::move(read));
  apply_scan_frame(*s, out.frame);
  return s;
}

size_t vertex_count(const Scan& s) {
  return s.is_point_cloud() ? s.points.size() : s.mesh.vertex_count();
}

void run_import(const PipelineData&, const ImportOptions& o, ImportOut& out,
                const StageContext& ctx) {
  if (ctx.inputs.scan) {
    out.held = fix_frame(Scan{}, ctx.inputs.scan, o, out, ctx);
    out.vertices = vertex_count(out.scan()), out.triangles = out.scan().mesh.triangle_count();
    return;
  }
  if (ctx.inputs.scan_path.empty()) ctx.fail("no scan given");
  out.held = fix_frame(load_scan(ctx.inputs.scan_path), nullptr, o, out, ctx);
  out.vertices = vertex_count(out.scan()), out.triangles = out.scan().mesh.triangle_count();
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

void report_import(const Pipeline&, const ImportOut& out, nlohmann::json& j) {
  const Scan& s = out.scan();
  j["input"]["format"] = s.format;
  j["input"]["vertices"] = out.vertices;
  j["input"]["triangles"] = out.triangles;
  j["input"]["groups"] = s.mesh.group_names.size();
  // Every other position in the report is relative to this (zero for HoloLens scans).
  j["input"]["offset"] = {s.offset.x(), s.offset.y(), s.offset.z()};
  // How the file's frame was read: the axis that is up, the scale to
  // metres, the winding (every position in the report is after these).
  j["input"]["up_axis"] = out.frame.up_axis;
  j["input"]["scale"] = out.frame.scale;
  j["input"]["winding_reversed"] = out.frame.reversed;
}

void summarise_import(const Pipeline&, const ImportOut& out, std::vector<SummaryLine>& lines) {
  const Scan& s = out.scan();
  lines.push_back({"input", std::to_string(out.vertices) + " vertices, " +
                                std::to_string(out.triangles) + " triangles, " +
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

const OptionTable<ImportOptions>& import_options() {
  using O = ImportOptions;
  static const OptionTable<O> t(
      "import",
      {
          opt::choice(&O::winding, "winding", "Winding", {"auto", "keep", "reverse"},
                      "auto: triangles whose surfaces face away from the space they enclose "
                      "(wound the other way by some exporters) are turned"),
          opt::choice(&O::up, "up", "Up axis", {"auto", "y", "z", "-z", "x", "-x"},
                      "the file's axis that points up (HoloLens: y); auto: y unless another "
                      "axis's largest flat surface far outweighs y's (import.up_ratio)"),
          opt::real_or_auto(&O::scale, "scale", "Scale to metres", "", 1e-6, 1e6,
                            "file units to metres; auto: 1, or 0.01 / 0.001 where the room is "
                            "100-1000 / over 1000 units tall (centimetres, millimetres)"),
          opt::real(&O::up_ratio, "up_ratio", "Up axis ratio", "", 1, 10,
                    "auto up: another axis is up when its largest flat surface is this many "
                    "times y's and more furniture tops face up along it"),
          opt::real(&O::up_ratio_alone, "up_ratio_alone", "Up axis ratio alone", "", 1, 100,
                    "auto up: ...or when its largest flat surface is this many times y's, "
                    "whatever the tops say"),
      });
  return t;
}

StageDef import_stage() {
  return Stage<ImportOptions, ImportOut>("import", "Import", import_options(), run_import)
      .about("Reads the scan (OBJ, .room, PLY, PCD): its triangles or points, each chunk a group.")
      .reads(kReadsScan)
      .report(report_import)
      .summary(summarise_import)
      .display(show_import);
}

}  // namespace holo
