// A session file (*.holorecon.json), read as the editor reads it: JSON, the
// parameters, segment sets, object decisions, stage and view. The stage ids
// and parameter declarations come from pipeline_names_for_fuzz.cpp. The same
// bytes as an autosave's journal of outline edits (a JSON line per edit).
#include "editor/edit_journal.h"
#include "editor/session.h"
#include "fuzz_main.h"

void fuzz_one(const std::string& bytes) {
  std::vector<std::string> warnings;
  const std::string& path = fuzz_file(bytes);
  try {
    holo::panels::parse_session(path, warnings);
  } catch (const holo::Error&) {
  }
  holo::panels::read_edit_journal(path, 64);
}
