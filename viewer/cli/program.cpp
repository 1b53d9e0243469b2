#include "program.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <new>

#include "commands.h"
#include "formats.h"

namespace holo::cli {

bool is_subcommand(const char* a) {
  for (const char* s :
       {"run", "snapshot", "synth", "align", "batch", "project", "params", "--help", "-h"})
    if (std::strcmp(a, s) == 0) return true;
  return false;
}

int commands(int argc, char** argv, void (*add_drawing)(CLI::App&)) {
  CLI::App app{
      "holorecon - turns a HoloLens spatial-mapping scan into a clean, watertight room model.\n"
      "Reads " +
      formats_list(true) + "; writes models as " + formats_list(false) + ", floor plans as " +
      plan_formats_list() + " and building models as " + building_formats_list() +
      ".\n"
      "`holorecon [SCAN]` opens the editor; these subcommands need no display."};
  app.require_subcommand(1);
  add_run_command(app);
  add_drawing(app);
  add_synth_command(app);
  add_align_command(app);
  add_batch_command(app);
  add_project_command(app);
  add_params_command(app);
  app.footer(stages_help() +
             "\nExamples:\n  holorecon synth --layout l-shape --seed 3 --out room.obj\n"
             "  holorecon run room.obj --out out/ --set walls.method=cgal\n"
             "  holorecon snapshot room.obj --stage walls --view top --out walls.png\n"
             "  holorecon align session1.obj session2.obj --out T.json\n"
             "  holorecon batch scans/ --out results/ --jobs 2\n"
             "  holorecon room.obj                      (the editor)\n"
             "  holorecon room.obj --offscreen --script demo.txt\n");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return 0;
}

int guarded(int (*body)(int, char**), int argc, char** argv) {
  try {
    return body(argc, argv);
  } catch (const std::filesystem::filesystem_error& e) {
    std::fprintf(stderr, "holorecon: %s\n", e.what());
    return kCannotWrite;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "holorecon: out of memory\n");
    return kInternal;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "holorecon: internal error: %s\n", e.what());
    return kInternal;
  }
}

}  // namespace holo::cli
