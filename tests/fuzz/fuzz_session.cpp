// A session file (*.holorecon.json), read as the editor reads it: JSON, the
// parameters, segment sets, object decisions, stage and view. The stage ids
// and parameter declarations come from pipeline_names_for_fuzz.cpp.
#include "editor/session.h"
#include "fuzz_main.h"

void fuzz_one(const std::string& bytes) {
  std::vector<std::string> warnings;
  holo::panels::parse_session(fuzz_file(bytes), warnings);
}
