// Session files (*.holorecon.json): the scan's path and content hash, the
// parameters, toggles, decisions and view. `holorecon run --params` and
// `--decisions` accept the same file ("params", "exclude", "objects").
#pragma once

#include <string>
#include <vector>

#include "editor_state.h"

namespace holo::panels {

std::string file_hash(const std::string& path);  // FNV-1a of the bytes, hex; "" if unreadable
// `found`: the objects of the current run (scan frame), which give each
// decided object's centre and box; a decided object not found now keeps the
// centre and box the session was opened with.
std::string session_json(const EditorState& s, const std::vector<ObjectHint>& found = {});
// Reads a session; `warnings` gets what could not be applied. Throws InputError naming the file.
EditorState parse_session(const std::string& path, std::vector<std::string>& warnings);

}  // namespace holo::panels
