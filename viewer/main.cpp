// The holorecon program: `holorecon [SCAN]` opens the editor; the subcommands
// (run, snapshot, synth, params) work with no display at all.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <new>

#include "app/gui.h"
#include "cli/commands.h"
#include "formats.h"

namespace {

bool is_subcommand(const char* a) {
  for (const char* s : {"run", "snapshot", "synth", "params", "--help", "-h"})
    if (std::strcmp(a, s) == 0) return true;
  return false;
}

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

int commands(int argc, char** argv) {
  CLI::App app{
      "holorecon - turns a HoloLens spatial-mapping scan into a clean, watertight room model.\n"
      "Reads " +
      holo::formats_list(true) + "; writes models as " + holo::formats_list(false) +
      ".\n"
      "`holorecon [SCAN]` opens the editor; these subcommands need no display."};
  app.require_subcommand(1);
  holo::cli::add_run_command(app);
  holo::cli::add_snapshot_command(app);
  holo::cli::add_synth_command(app);
  holo::cli::add_params_command(app);
  app.footer(holo::cli::stages_help() +
             "\nExamples:\n  holorecon synth --layout l-shape --seed 3 --out room.obj\n"
             "  holorecon run room.obj --out out/ --set walls.method=cgal\n"
             "  holorecon snapshot room.obj --stage walls --view top --out walls.png\n"
             "  holorecon room.obj                      (the editor)\n"
             "  holorecon room.obj --offscreen --script demo.txt\n");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return 0;
}

}  // namespace

// The last boundary: the commands report their own errors, and whatever
// still escapes (a bug, the machine running out of memory outside a stage)
// becomes one line and a documented exit status instead of an abort.
int main(int argc, char** argv) {
  try {
    if (argc < 2 || !is_subcommand(argv[1])) return gui(argc, argv);
    return commands(argc, argv);
  } catch (const std::filesystem::filesystem_error& e) {
    std::fprintf(stderr, "holorecon: %s\n", e.what());
    return holo::cli::kCannotWrite;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "holorecon: out of memory\n");
    return holo::cli::kInternal;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "holorecon: internal error: %s\n", e.what());
    return holo::cli::kInternal;
  }
}
