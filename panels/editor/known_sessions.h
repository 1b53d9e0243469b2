// Which session was last saved or opened for a scan's bytes (file_hash), kept
// in the state folder: a scan opened again finds its session even where it
// was saved elsewhere than beside it (Save As), and it is offered first.
#pragma once

#include <string>

namespace holo::panels {

// Notes that `session` (absolute) holds the work on the scan of this hash.
// Never throws: a read-only home only loses the note.
void remember_session(const std::string& scan_hash, const std::string& session);
// The session last noted for this hash, if it is still there and names the
// scan at `scan_path` (the same file); else "".
std::string remembered_session(const std::string& scan_hash, const std::string& scan_path);

}  // namespace holo::panels
