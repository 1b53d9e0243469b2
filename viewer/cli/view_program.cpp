#include "view_program.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "commands.h"
#include "program.h"

namespace holo::cli {

bool needs_view_program(int argc, char** argv) {
  if (argc < 2 || !is_subcommand(argv[1])) return true;
  if (std::strcmp(argv[1], "snapshot") == 0) return true;
  if (std::strcmp(argv[1], "run") == 0)
    for (int i = 2; i < argc; ++i)
      if (std::strcmp(argv[i], "--snapshots") == 0) return true;
  return false;
}

namespace {

// Beside the running executable (the build folder, or the install's bin/).
std::string view_program_path() {
  if (const char* env = std::getenv("HOLORECON_VIEW"); env && *env) return env;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "holorecon-view";  // found through PATH by execvp
  return (self.parent_path() / "holorecon-view").string();
}

}  // namespace

int exec_view_program(char** argv) {
  const std::string path = view_program_path();
  // argv[0] stays "holorecon...": usage lines and messages name the command the user typed.
  execvp(path.c_str(), argv);
  std::fprintf(stderr,
               "holorecon: cannot start %s (%s): the editor, snapshot and run --snapshots need "
               "it; build the holorecon-view target or reinstall\n",
               path.c_str(), std::strerror(errno));
  return kInternal;
}

}  // namespace holo::cli
