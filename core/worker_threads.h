// How many threads the parallel parts of a run use (the OBJ import today):
// every core, or $HOLORECON_THREADS when set (at least 1). `holorecon batch`
// sets it for its runs so that N jobs at once share the cores rather than
// each take them all.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <thread>
#include <vector>

namespace holo {

inline unsigned worker_threads() {
  if (const char* env = std::getenv("HOLORECON_THREADS")) {
    const long n = std::strtol(env, nullptr, 10);
    if (n >= 1) return unsigned(std::min(n, 1024L));
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

// Runs f(k) for k in [0, n) on n threads (the calling one among them); the
// first exception a call threw is rethrown once all have finished. Written
// by hand: a few long tasks, where a pool would cost more than it saves.
template <class F>
void on_threads(size_t n, F f) {
  if (n == 0) return;
  std::vector<std::exception_ptr> errors(n);
  auto guarded = [&](size_t k) {
    try {
      f(k);
    } catch (...) {
      errors[k] = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  for (size_t k = 1; k < n; ++k) threads.emplace_back(guarded, k);
  guarded(0);
  for (auto& t : threads) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

// [begin, end) of part k of n equal parts of [0, size).
inline std::pair<size_t, size_t> part_of(size_t size, size_t n, size_t k) {
  return {size * k / n, size * (k + 1) / n};
}

}  // namespace holo
