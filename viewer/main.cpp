// holorecon-view: `holorecon [SCAN]` opens the editor, and every subcommand
// works here too (snapshot and `run --snapshots` need this program, which
// links GL, OSMesa, GLFW and ImGui; `holorecon` hands them over).
#include <CLI/CLI.hpp>

#include "app/gui.h"
#include "cli/commands.h"
#include "cli/program.h"
#include "formats.h"

namespace {

int gui(int argc, char** argv) {
  CLI::App app{
      "holorecon - the room-scan editor (a window; `holorecon --help` lists the headless "
      "commands)"};
  holo::view::GuiOptions o;
  app.add_option("scan", o.scan, "scan to open: " + holo::formats_list(true));
  app.add_option("--script", o.script,
                 "run editor commands from this file (stage, set, hide, keep, discard, undo, redo, "
                 "save-session, export, screenshot, quit ...)");
  app.add_flag("--offscreen", o.offscreen,
               "draw the editor through OSMesa with no display (scripts, goldens)");
  app.add_option("--size", o.size, "window size WxH (default 1280x800)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return holo::view::run_gui(o);
}

int view_main(int argc, char** argv) {
  if (argc < 2 || !holo::cli::is_subcommand(argv[1])) return gui(argc, argv);
  return holo::cli::commands(argc, argv, holo::cli::add_snapshot_command);
}

}  // namespace

int main(int argc, char** argv) {
  return holo::cli::guarded(view_main, argc, argv);
}
