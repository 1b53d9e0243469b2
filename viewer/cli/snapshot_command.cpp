// holorecon snapshot SCAN --stage S --out FILE.png: one stage drawn offscreen
// (OSMesa), no display needed; and the per-stage snapshots of `run --snapshots`.
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "commands.h"
#include "error.h"
#include "formats.h"
#include "pipeline.h"
#include "render/png_io.h"
#include "render/snapshot.h"
#include "stages/stage.h"

namespace holo::cli {
namespace {

struct SnapshotCli {
  std::string scan, stage = "final", view = "iso", size = "960x540", out;
  double cutaway = -1, point_size = 2;
  std::string shading = "flat", colour = "segment";
  bool wireframe = false;
  std::vector<std::string> hide;
  Settings settings;
};

int snapshot(const SnapshotCli& o) {
  Pipeline p;
  view::SnapshotOptions so;
  int last = 0;
  if (const int rc = exit_on_error(kUsage,
                                   [&] {
                                     last = Pipeline::stage_index(o.stage);
                                     so.view = parse_view(o.view);
                                     int w = 0, h = 0;
                                     char x = 0;
                                     std::istringstream in(o.size);
                                     if (!(in >> w >> x >> h) || x != 'x')
                                       throw Error("--size expects WxH, got '" + o.size + "'");
                                     so.width = w;
                                     so.height = h;
                                     return kOk;
                                   });
      rc != kOk)
    return rc;
  so.scene.stage = o.stage;
  so.scene.flat = o.shading != "smooth";
  so.scene.wireframe = o.wireframe;
  so.scene.point_size = float(o.point_size);
  so.scene.colour = parse_colour(o.colour);
  so.scene.hidden = std::set<std::string>(o.hide.begin(), o.hide.end());
  so.cutaway = o.cutaway >= 0;
  so.cutaway_height = float(o.cutaway);
  if (const int rc = configure(p, o.settings); rc != kOk) return rc;
  p.set_scan_path(o.scan);
  if (const int rc = run_stages(p, last, true); rc != kOk) return rc;
  if (const int rc = check_ids(p); rc != kOk) return rc;
  return exit_on_error(
      kStageFailed,
      [&] {
        view::Snapshotter shot(so.width, so.height);
        view::write_png(o.out, shot.render(p, so));
        std::printf("holorecon: %s stage '%s', %s view, %dx%d -> %s\n", o.scan.c_str(),
                    o.stage.c_str(), o.view.c_str(), so.width, so.height, o.out.c_str());
        return kOk;
      },
      "snapshot");
}

}  // namespace

std::vector<std::string> write_stage_snapshots(const Pipeline& p, const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "snapshots", ec);
  if (ec) throw OutputError(dir, "cannot create the snapshots folder (" + ec.message() + ")");
  std::vector<std::string> files;
  view::Snapshotter shot(960, 540);
  const auto& stages = Pipeline::stages();
  for (size_t i = 0; i < stages.size(); ++i) {
    if (!p.done(int(i))) break;
    view::SnapshotOptions so;
    so.scene.stage = stages[i].id;
    // The room's inside is hidden by its ceiling from above: cut it away.
    so.cutaway = stages[i].shows_inside;
    so.cutaway_height = 2.0f;
    char name[64];
    std::snprintf(name, sizeof name, "%02zu-%s.png", i + 1, stages[i].id.c_str());
    const std::string path = (fs::path(dir) / "snapshots" / name).string();
    view::write_png(path, shot.render(p, so));
    files.push_back(path);
  }
  return files;
}

void add_snapshot_command(CLI::App& app) {
  auto o = std::make_shared<SnapshotCli>();
  auto* cmd = app.add_subcommand("snapshot", kSnapshotSummary);
  cmd->add_option("scan", o->scan, "scan file: " + formats_list(true))->required();
  cmd->add_option("--stage", o->stage, "stage to show (default final)");
  cmd->add_option("--view", o->view, "iso | top | front | side (default iso)");
  cmd->add_option("--size", o->size, "image size WxH (default 960x540)");
  cmd->add_option("--cutaway", o->cutaway, "clip everything higher than this above the floor, m");
  cmd->add_option("--hide", o->hide, "segment or object ids not to draw (wall-2,object-3)")
      ->delimiter(',');
  cmd->add_option("--shading", o->shading, "flat | smooth (meshes)")
      ->check(CLI::IsMember({"flat", "smooth"}));
  cmd->add_flag("--wireframe", o->wireframe, "edges over the scan mesh");
  cmd->add_option("--colour", o->colour, "points by segment | normal | height")
      ->check(CLI::IsMember({"segment", "normal", "height"}));
  cmd->add_option("--point-size", o->point_size, "point size in pixels")
      ->check(CLI::Range(1.0, 20.0));
  cmd->add_option("--params", o->settings.params_file, "params JSON (as for run)");
  cmd->add_option("--decisions", o->settings.decisions_file, "decisions JSON (as for run)");
  cmd->add_option("--set", o->settings.sets, "override a parameter: --set walls.distance=0.04");
  cmd->add_option("--out", o->out, "PNG file to write")->required();
  cmd->footer(stages_help());
  cmd->callback([o] { throw CLI::RuntimeError(snapshot(*o)); });
}

}  // namespace holo::cli
