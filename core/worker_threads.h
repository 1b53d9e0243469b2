// How many threads the parallel parts of a run use (the OBJ import today):
// every core, or $HOLORECON_THREADS when set (at least 1). `holorecon batch`
// sets it for its runs so that N jobs at once share the cores rather than
// each take them all.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <thread>

namespace holo {

inline unsigned worker_threads() {
  if (const char* env = std::getenv("HOLORECON_THREADS")) {
    const long n = std::strtol(env, nullptr, 10);
    if (n >= 1) return unsigned(std::min(n, 1024L));
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace holo
