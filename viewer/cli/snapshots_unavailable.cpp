// holorecon (the headless program) draws nothing: `run --snapshots` is handed
// to holorecon-view before any command runs (view_program.h), so this
// stand-in for snapshot_command.cpp's writer is never reached.
#include <stdexcept>

#include "commands.h"

namespace holo::cli {

std::vector<std::string> write_stage_snapshots(const Pipeline&, const std::string&) {
  throw std::logic_error("run --snapshots runs in holorecon-view");
}

}  // namespace holo::cli
