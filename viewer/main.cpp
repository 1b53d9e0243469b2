// The holorecon program: headless subcommands for now (run, synth, params);
// the interactive editor opens here once the window code exists.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{
      "holorecon - turns a HoloLens spatial-mapping scan into a clean, watertight room model.\n"
      "Reads .obj (Device Portal), .room (HoloToolkit/MRTK), .ply and .pcd."};
  app.require_subcommand(1);
  holo::cli::add_run_command(app);
  holo::cli::add_snapshot_command(app);
  holo::cli::add_synth_command(app);
  holo::cli::add_params_command(app);
  app.footer(holo::cli::stages_help() +
             "\nExamples:\n  holorecon synth --layout l-shape --seed 3 --out room.obj\n"
             "  holorecon run room.obj --out out/ --set walls.method=cgal\n"
             "  holorecon snapshot room.obj --stage walls --view top --out walls.png\n");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return 0;
}
