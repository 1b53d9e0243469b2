// One libFuzzer harness per input the program reads. A harness passes when
// the input is read or rejected with a holo::Error (InputError names the
// file); any other exception, a crash, a sanitizer report, a leak or a
// timeout is a finding. Seeds: tests/fuzz/seeds/<harness>/ and
// tests/data/bad_inputs/ (scripts/fuzz.sh passes both).
#pragma once

#include <unistd.h>
#include <cstddef>

#include <cstdint>
#include <fstream>
#include <string>

#include "error.h"

// For readers that take a path: the input written to this process's own
// temporary file, rewritten for each input.
inline const std::string& fuzz_file(const std::string& bytes) {
  static const std::string path = "/tmp/holorecon-fuzz-" + std::to_string(::getpid()) + ".json";
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  return path;
}

// Each harness defines this; it may throw holo::Error.
void fuzz_one(const std::string& bytes);

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    fuzz_one(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const holo::Error&) {
  }
  return 0;
}
