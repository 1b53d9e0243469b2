// holorecon run SCAN --out DIR: the whole pipeline without any display.
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>

#include "commands.h"
#include "decisions.h"
#include "error.h"
#include "export/pipeline_exports.h"
#include "formats.h"
#include "id_check.h"
#include "io/atomic_file.h"
#include "io/output_folder.h"
#include "io/output_guard.h"
#include "layout/layout_edits.h"
#include "pipeline.h"
#include "report.h"
#include "stages/import_stage.h"
#include "stages/stage.h"

namespace holo::cli {
namespace {

struct RunOptions {
  std::string scan, out, params_file, until, decisions_file, export_file, outputs = "model";
  std::string layout_file;
  std::vector<std::string> sets, exclude;
  bool quiet = false, snapshots = false, force = false;
  std::vector<std::string> inputs() const {
    return {scan, params_file, decisions_file, layout_file};
  }
};

// Before any work: the export's format, and what the outputs may replace.
int check_outputs(const RunOptions& o) {
  if (const int rc = exit_on_error(kUsage,
                                   [&] {
                                     if (!o.export_file.empty()) check_export_format(o.export_file);
                                     return kOk;
                                   });
      rc != kOk)
    return rc;
  return exit_on_error(kCannotWrite, [&] {
    check_output_folder(o.out, o.inputs(), o.force);
    if (!o.export_file.empty()) check_export_path(o.export_file, o.inputs());
    return kOk;
  });
}

// The files there before the run (the folder's, as the run names them, and
// the export): those written again were replaced.
std::set<std::string> files_before(const RunOptions& o) {
  std::set<std::string> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(o.out, ec))
    if (e.is_regular_file(ec))
      out.insert((std::filesystem::path(o.out) / e.path().filename()).string());
  if (!o.export_file.empty() && std::filesystem::exists(o.export_file, ec))
    out.insert(o.export_file);
  return out;
}

void print_summary(const Pipeline& p, const RunOptions& o, const std::vector<std::string>& files,
                   const std::string& report, const std::set<std::string>& before) {
  std::printf("holorecon: %s\n", o.scan.c_str());
  for (const SummaryLine& l : summary_lines(p))
    std::printf("  %-10s %s\n", l.label.c_str(), l.text.c_str());
  for (const auto& w : warning_lines(p)) std::printf("  warning    %s\n", w.c_str());
  double total = 0;
  for (int i = 0; i < p.valid_count(); ++i) total += p.time_ms(i);
  std::string names;
  for (const auto& f : files)
    if (f != report) names += ", " + std::filesystem::path(f).filename().string();
  std::printf("  time       %.0f ms\n  wrote      %s/ (%zu files: report.json%s)\n", total,
              o.out.c_str(), files.size(), names.c_str());
  std::string replaced;
  for (const auto& f : files)
    if (before.count(f))
      replaced += (replaced.empty() ? "" : ", ") + std::filesystem::path(f).filename().string();
  if (!replaced.empty()) std::printf("  replaced   %s (an earlier run's)\n", replaced.c_str());
}

// Every output: the stages' files, snapshots, report.json, the export.
// `before`: the files (paths as written) that existed before the run.
int write_outputs(const Pipeline& p, const RunOptions& o, int status,
                  const std::set<std::string>& before) {
  return exit_on_error(kBadInput, [&] {
    auto files = write_stage_outputs(p, o.out, o.outputs == "all");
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
    if (!o.export_file.empty())
      for (const auto& f : export_pipeline(p, o.export_file)) files.push_back(f);
    if (!o.quiet) print_summary(p, o, files, report, before);
    return status;
  });
}

int run(const RunOptions& o) {
  Pipeline p;
  int last = Pipeline::stage_count() - 1;
  if (const int rc = exit_on_error(kUsage,
                                   [&] {
                                     if (!o.until.empty()) last = Pipeline::stage_index(o.until);
                                     return kOk;
                                   });
      rc != kOk)
    return rc;
  if (const int rc =
          configure(p, {o.params_file, o.decisions_file, o.sets, o.exclude, o.layout_file});
      rc != kOk)
    return rc;
  if (const int rc = check_outputs(o); rc != kOk) return rc;
  // The folder is made and locked before the work, so that a bad --out fails at once.
  std::unique_ptr<OutputFolder> folder;
  if (const int rc = exit_on_error(kCannotWrite,
                                   [&] {
                                     folder = std::make_unique<OutputFolder>(o.out);
                                     return kOk;
                                   });
      rc != kOk)
    return rc;
  const std::set<std::string> before = files_before(o);
  p.set_scan_path(o.scan);
  p.set_single_pass(true);  // each stage once: clean takes the import's mesh
  const int status = run_stages(p, last, o.quiet);
  // A scan that could not be read leaves nothing to write.
  if (status == kBadInput && !p.done(ImportOut::kStage)) return status;
  if (const int rc = check_ids(p); rc != kOk) return rc;
  return write_outputs(p, o, status, before);
}

}  // namespace

int run_stages(Pipeline& p, int last, bool quiet) {
  return exit_on_error(kStageFailed, [&] {
    int shown = -1;
    p.run_until(last, [&](int stage, double) {
      if (quiet || stage == shown) return;
      shown = stage;
      std::fprintf(stderr, "  %-11s ...\n", Pipeline::stage_id(stage).c_str());
    });
    return kOk;
  });
}

int check_ids(const Pipeline& p) {
  const auto unknown = unknown_ids(p);
  for (const auto& u : unknown) std::fprintf(stderr, "holorecon: %s\n", u.message().c_str());
  return unknown.empty() ? kOk : kUsage;
}

int configure(Pipeline& p, const Settings& s) {
  return exit_on_error(kUsage, [&] {
    if (!s.params_file.empty()) load_params_file(s.params_file, p);
    if (!s.decisions_file.empty()) load_decisions_file(s.decisions_file, p);
    if (!s.layout_file.empty()) p.set_layout_edits(load_layout_edits_file(s.layout_file));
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
    return kOk;
  });
}

void add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  auto* cmd = app.add_subcommand("run", "Run the pipeline on a scan without any display");
  cmd->add_option("scan", o->scan, "scan file: " + formats_list(true))->required();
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
  cmd->add_option(
      "--layout", o->layout_file,
      "outline edits JSON, applied over the automatic layout: {\"layout_edits\": "
      "[{\"op\": \"move_wall\", \"at\": [x, z], \"by\": 0.3}, ...]} (ops: "
      "move_corner, insert_corner, delete_corner, move_wall, delete_wall, "
      "add_opening, remove_opening, draw_wall, edit_opening; points in the scan frame, metres)");
  cmd->add_option("--export", o->export_file,
                  "also write the final model (" + formats_list(false) + "), the floor plan (" +
                      plan_formats_list() + ") or the building model (" + building_formats_list() +
                      ") here");
  cmd->add_option("--exclude", o->exclude, "segment ids to exclude (floor, ceiling, wall-N)")
      ->delimiter(',');
  cmd->add_option("--outputs", o->outputs,
                  "model: the report, shell, final model, decisions and the small per-stage files "
                  "(default); all: also the intermediate clouds and meshes, each as large as the "
                  "scan (clean, sample, downsample, floor, segments, 3D hull)")
      ->check(CLI::IsMember({"model", "all"}));
  cmd->add_flag("--snapshots", o->snapshots,
                "also render every finished stage offscreen to DIR/snapshots/NN-stage.png");
  cmd->add_flag("--quiet,-q", o->quiet, "print only errors");
  cmd->add_flag("--force", o->force,
                "write into an output folder that holds other files (never into /, the home "
                "folder or a folder holding an input)");
  cmd->footer(stages_help() +
              "\nExit status: 0 done, 1 bad command line or parameter value, 2 unreadable input, 3 "
              "a stage failed (partial outputs written), 5 an output could not be written or "
              "the folder is refused, 6 out of memory or an internal error.\n");
  cmd->callback([o] { throw CLI::RuntimeError(run(*o)); });
}

}  // namespace holo::cli
