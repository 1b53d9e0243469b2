// holorecon project new DIR [--place]: a project of the scans of a folder
// (DIR/.holorecon-project.json, batch/project_file.h), each in its own frame
// or, with --place, placed in one where their walls overlap
// (batch/project_placement.h). An existing project is kept unless --force:
// it holds a person's placements and sessions.
#include <cstdio>
#include <filesystem>

#include "batch/project_file.h"
#include "batch/project_placement.h"
#include "commands.h"
#include "error.h"
#include "io/atomic_file.h"
#include "pipeline.h"

namespace holo::cli {
namespace {

struct ProjectArgs {
  std::string dir;
  bool place = false, force = false, quiet = false;
  PlacementOptions placement;
  Settings settings;
};

int new_project(const ProjectArgs& a) {
  const std::string file = project_file(a.dir);
  std::error_code ec;
  if (std::filesystem::exists(std::filesystem::symlink_status(file, ec)) && !a.force) {
    std::fprintf(stderr,
                 "holorecon: %s exists: a project's placements and sessions are kept (--force "
                 "makes it anew)\n",
                 file.c_str());
    return kUsage;
  }
  Project p;
  if (const int st = exit_on_error(kBadInput,
                                   [&] {
                                     p = gather_project(a.dir);
                                     return kOk;
                                   });
      st != kOk)
    return st;
  if (a.place) {
    Pipeline probe;  // the settings checked once, before any scan is read
    if (const int st = configure(probe, a.settings); st != kOk) return st;
    const int last = Pipeline::stage_index("floor");
    const int st = exit_on_error(kStageFailed, [&] {
      place_scans(
          p, a.placement,
          [&](Pipeline& pl, const std::string& path) {
            configure(pl, a.settings);
            pl.set_single_pass(true);
            pl.set_scan_path(path);
            pl.run_until(last);
          },
          [&](const std::string& line) {
            if (!a.quiet) std::printf("  %s\n", line.c_str());
          });
      return kOk;
    });
    if (st != kOk) return st;
  }
  return exit_on_error(kCannotWrite, [&] {
    write_file_atomic(file, project_json(p).dump(1) + "\n");
    if (!a.quiet)
      std::printf("holorecon project: %zu scans\n  wrote %s\n", p.scans.size(), file.c_str());
    return kOk;
  });
}

}  // namespace

void add_project_command(CLI::App& app) {
  auto a = std::make_shared<ProjectArgs>();
  auto* cmd =
      app.add_subcommand("project", "A project of many scans (a survey: rooms of a storey)");
  cmd->require_subcommand(1);
  auto* create = cmd->add_subcommand(
      "new", "Make DIR/.holorecon-project.json from the scans of a folder (walked)");
  create->add_option("dir", a->dir, "the folder of scans")->required();
  create->add_flag("--place", a->place,
                   "place the scans in one frame where their walls overlap (each run to the floor "
                   "stage); without it each keeps its own");
  create
      ->add_option("--min-overlap", a->placement.min_overlap,
                   "share of a scan's walls on a placed scan's for it to be placed by it")
      ->default_val(a->placement.min_overlap)
      ->check(CLI::Range(0.0, 1.0));
  create->add_option("--set", a->settings.sets, "override a parameter of the placing runs");
  create->add_flag("--force", a->force, "make the project anew when one exists");
  create->add_flag("-q,--quiet", a->quiet, "print only errors");
  create->callback([a] { throw CLI::RuntimeError(new_project(*a)); });
}

}  // namespace holo::cli
