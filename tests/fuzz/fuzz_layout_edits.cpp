// A layout file's "layout_edits" (`run --layout`, and sessions carry them):
// read, written back and read again to the same edits.
#include <cstdlib>

#include "fuzz_main.h"
#include "layout/layout_edits.h"

void fuzz_one(const std::string& bytes) {
  const auto edits = holo::parse_layout_edits(bytes, "f.json");
  if (holo::parse_layout_edits(holo::layout_edits_json(edits), "again.json") != edits) std::abort();
}
