// holorecon: the command users type. The headless subcommands (run, synth,
// params) run here, in a program that links no GL, window or UI library and
// so starts in milliseconds; the editor and the drawing commands are handed
// to holorecon-view (view_program.h).
#include <CLI/CLI.hpp>

#include "commands.h"
#include "program.h"
#include "view_program.h"

namespace {

// snapshot as --help lists it; the command itself runs in holorecon-view.
void list_snapshot(CLI::App& app) {
  app.add_subcommand("snapshot", holo::cli::kSnapshotSummary);
}

int headless_main(int argc, char** argv) {
  if (holo::cli::needs_view_program(argc, argv)) return holo::cli::exec_view_program(argv);
  return holo::cli::commands(argc, argv, list_snapshot);
}

}  // namespace

int main(int argc, char** argv) {
  return holo::cli::guarded(headless_main, argc, argv);
}
