#include "editor/script_syntax.h"
#include "fuzz_main.h"

void fuzz_one(const std::string& bytes) {
  holo::panels::parse_script(bytes, "fuzz.txt");
}
