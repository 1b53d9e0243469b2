// Where the editor keeps what outlives a session (autosave, recent files):
// $XDG_STATE_HOME/holorecon, else ~/.local/state/holorecon, else the temp dir.
#pragma once

#include <filesystem>

namespace holo::panels {

std::filesystem::path state_dir();

}  // namespace holo::panels
