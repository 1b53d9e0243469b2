// Session files (*.holorecon.json): the scan's path and content hash, the
// parameters, toggles, decisions and view. `holorecon run --params` and
// `--decisions` accept the same file ("params", "exclude", "objects").
#pragma once

#include <string>
#include <vector>

#include "editor_state.h"

namespace holo::panels {

std::string file_hash(const std::string& path);  // FNV-1a of the bytes, hex; "" if unreadable

// `scan_hash`: file_hash of s.scan_path (the caller keeps it: hashing a large
// scan on every autosave would cost each edit a full read). `found`: the
// current run's objects and walls; an object or wall not found now (or before
// the run got there) keeps the hint it was opened with.
std::string session_json(const EditorState& s, const std::string& scan_hash, const FoundIds& found);
// The editor's autosave: a session whose outline edits lie in a journal
// beside it (edit_journal.h), the first `count` lines of the file `journal`.
std::string autosave_json(const EditorState& s, const std::string& scan_hash, const FoundIds& found,
                          const std::string& journal, size_t count);
// Reads an autosave (or a session) with its journal's edits; throws InputError naming the file.
EditorState parse_autosave(const std::string& path, std::vector<std::string>& warnings);
// Reads a session; `warnings` gets what could not be applied. Throws InputError naming the file.
EditorState parse_session(const std::string& path, std::vector<std::string>& warnings);

}  // namespace holo::panels
