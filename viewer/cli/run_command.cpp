// holorecon run SCAN --out DIR: the whole pipeline without any display.
#include <csignal>
#include <cstdio>
#include <filesystem>

#include "commands.h"
#include "decisions.h"
#include "error.h"
#include "export/export.h"
#include "io/atomic_file.h"
#include "pipeline.h"
#include "report.h"
#include "stages/stage.h"

namespace holo::cli {
namespace {

struct RunOptions {
  std::string scan, out, params_file, until, decisions_file, export_file;
  std::vector<std::string> sets, exclude;
  bool quiet = false, snapshots = false;
};

int run(const RunOptions& o) {
  Pipeline p;
  int last = int(Pipeline::stages().size()) - 1;
  try {
    if (!o.until.empty()) last = Pipeline::stage_index(o.until);
  } catch (const Error& e) {
    std::fprintf(stderr, "holorecon: %s\n", e.what());
    return kUsage;
  }
  if (const int rc = configure(p, {o.params_file, o.decisions_file, o.sets, o.exclude}); rc != kOk)
    return rc;
  p.set_scan_path(o.scan);

  int status = kOk;
  try {
    int shown = -1;
    p.run_until(last, [&](int stage, double) {
      if (o.quiet || stage == shown) return;
      shown = stage;
      std::fprintf(stderr, "  %-11s ...\n", Pipeline::stages()[size_t(stage)].id.c_str());
    });
  } catch (const InputError& e) {
    std::fprintf(stderr, "holorecon: %s\n", e.what());
    status = kBadInput;
  } catch (const Error& e) {
    std::fprintf(stderr, "holorecon: %s\n", e.what());
    status = kStageFailed;
  }
  if (status == kBadInput && !p.done(0)) return status;

  try {
    std::filesystem::create_directories(o.out);
    auto files = write_stage_outputs(p, o.out);
    if (o.snapshots) {
      try {
        for (const auto& f : write_stage_snapshots(p, o.out)) files.push_back(f);
      } catch (const Error& e) {
        std::fprintf(stderr, "holorecon: snapshots: %s\n", e.what());
        status = status == kOk ? kStageFailed : status;
      }
    }
    const std::string report = (std::filesystem::path(o.out) / "report.json").string();
    write_file_atomic(report, report_json(p));
    files.push_back(report);
    const auto& d = p.data();
    auto done = [&](const char* id) { return p.done(Pipeline::stage_index(id)); };
    if (!o.export_file.empty()) {
      if (!done("final"))
        throw Error("--export " + o.export_file + ": the final model was not built");
      for (const auto& f : export_mesh(d.mesh_to_scan(d.final_model), o.export_file))
        files.push_back(f);
    }
    if (!o.quiet) {
      std::printf("holorecon: %s\n", o.scan.c_str());
      if (p.done(0))
        std::printf("  input      %zu vertices, %zu triangles, %zu groups\n",
                    d.scan.is_point_cloud() ? d.scan.points.size() : d.scan.mesh.vertex_count(),
                    d.scan.mesh.triangle_count(), d.scan.mesh.group_names.size());
      if (p.done(1))
        std::printf("  clean      %zu -> %zu triangles (%zu isolated pieces removed)\n",
                    d.clean.triangles_in, d.clean.triangles_out, d.clean.isolated_pieces);
      if (p.done(3)) std::printf("  align      tilt %.2f deg\n", d.tilt_deg);
      if (p.done(5)) std::printf("  outline    footprint %.2f m2\n", d.outline.footprint_area);
      if (p.done(6)) {
        auto h = [](const Segment& s) { return -s.plane.d / s.plane.normal.y(); };
        if (d.floor)
          std::printf("  floor      found (%zu inliers)\n", d.floor->inliers.size());
        else
          std::printf("  floor      NOT FOUND\n");
        if (d.ceiling && d.floor)
          std::printf("  ceiling    %.3f m above the floor\n", h(*d.ceiling) - h(*d.floor));
        else
          std::printf("  ceiling    not found\n");
      }
      if (p.done(7)) {
        std::printf("  walls      %zu found (%zu candidate pieces, %zu rejected)\n", d.walls.size(),
                    d.wall_candidates, d.wall_rejected);
        for (const auto& w : d.walls)
          std::printf("    %-8s length %.2f m, height %.2f m%s\n", w.id.c_str(), w.length, w.height,
                      p.excluded().count(w.id) ? " (excluded)" : "");
      }
      if (done("shell"))
        std::printf("  shell      %s, %zu corners, floor %.2f m2, height %.3f m, volume %.2f m3\n",
                    d.shell.watertight ? "watertight" : d.shell.check.c_str(),
                    d.shell.polygon.size(), d.shell.floor_area, d.shell.height, d.shell.volume);
      if (done("objects")) {
        size_t kinds[3] = {0, 0, 0};
        for (const auto& ob : d.objects)
          ++kinds[ob.kind == "pillar" ? 0 : ob.kind == "furniture" ? 1 : 2];
        std::printf("  objects    %zu (%zu pillars, %zu furniture, %zu clutter)\n",
                    d.objects.size(), kinds[0], kinds[1], kinds[2]);
      }
      if (done("final")) {
        size_t kept = 0;
        for (const auto& [id, dec] : d.decisions) kept += dec == "keep";
        std::printf("  final      %zu triangles (shell + %zu kept objects)\n",
                    d.final_model.triangle_count(), kept);
      }
      for (const auto& [stage, list] : d.warnings)
        for (const auto& w : list) std::printf("  warning    %s: %s\n", stage.c_str(), w.c_str());
      double total = 0;
      for (int i = 0; i < p.valid_count(); ++i) total += p.time_ms(i);
      std::string names;
      for (const auto& f : files)
        if (f != report) names += ", " + std::filesystem::path(f).filename().string();
      std::printf("  time       %.0f ms\n  wrote      %s/ (%zu files: report.json%s)\n", total,
                  o.out.c_str(), files.size(), names.c_str());
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "holorecon: %s\n", e.what());
    return kBadInput;
  }
  return status;
}

}  // namespace

int configure(Pipeline& p, const Settings& s) {
  try {
    if (!s.params_file.empty()) load_params_file(s.params_file, p);
    if (!s.decisions_file.empty()) load_decisions_file(s.decisions_file, p);
    for (const auto& kv : s.sets) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos) throw Error("--set expects id=value, got '" + kv + "'");
      p.set_param(kv.substr(0, eq), kv.substr(eq + 1));
    }
    if (!s.exclude.empty()) {
      std::set<std::string> ex = p.excluded();
      ex.insert(s.exclude.begin(), s.exclude.end());
      p.set_excluded(ex);
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "holorecon: %s\n", e.what());
    return kBadInput;
  } catch (const Error& e) {
    std::fprintf(stderr, "holorecon: %s\n", e.what());
    return kUsage;
  }
  return kOk;
}

void add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  auto* cmd = app.add_subcommand("run", "Run the pipeline on a scan without any display");
  cmd->add_option("scan", o->scan, "scan file: .obj, .room, .ply or .pcd")->required();
  cmd->add_option("--out", o->out, "output folder (report.json and one file per stage)")
      ->required();
  cmd->add_option(
      "--params", o->params_file,
      "params JSON: {\"params\": {\"walls.distance\": 0.03}, \"exclude\": [\"wall-2\"]}");
  cmd->add_option("--set", o->sets, "override a parameter: --set walls.distance=0.04 (repeatable)");
  cmd->add_option("--until", o->until, "stop after this stage");
  cmd->add_option("--decisions", o->decisions_file,
                  "decisions JSON: per-object keep/discard and excluded segments (as written to "
                  "DIR/decisions.json)");
  cmd->add_option("--export", o->export_file,
                  "also write the final model here: .obj (+ .mtl), .ply, .stl or .glb");
  cmd->add_option("--exclude", o->exclude, "segment ids to exclude (floor, ceiling, wall-N)")
      ->delimiter(',');
  cmd->add_flag("--snapshots", o->snapshots,
                "also render every finished stage offscreen to DIR/snapshots/NN-stage.png");
  cmd->add_flag("--quiet,-q", o->quiet, "print only errors");
  cmd->footer(stages_help() +
              "\nExit status: 0 done, 1 bad command line, 2 unreadable input, 3 a stage failed "
              "(partial outputs written).\n");
  cmd->callback([o] { throw CLI::RuntimeError(run(*o)); });
}

}  // namespace holo::cli
