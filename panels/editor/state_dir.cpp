#include "state_dir.h"

#include <cstdlib>

namespace holo::panels {

std::filesystem::path state_dir() {
  const char* xdg = std::getenv("XDG_STATE_HOME");
  const char* home = std::getenv("HOME");
  if (xdg && *xdg) return std::filesystem::path(xdg) / "holorecon";
  if (home && *home) return std::filesystem::path(home) / ".local/state/holorecon";
  return std::filesystem::temp_directory_path() / "holorecon";
}

}  // namespace holo::panels
