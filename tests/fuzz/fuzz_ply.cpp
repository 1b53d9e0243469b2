#include "fuzz_main.h"
#include "import/import.h"

void fuzz_one(const std::string& bytes) {
  holo::parse_ply(bytes, "fuzz.ply");
}
