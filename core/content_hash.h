// FNV-1a, 64 bits: a fast, stable fingerprint of bytes (not a secure hash).
// Used where the same content must give the same number on every run and
// machine: the renderer's upload stamps, a session's scan, a model's ids.
// std::hash promises neither, and no Debian library we link offers a small
// one without a dependency of its own.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

namespace holo {

class Fnv64 {
 public:
  static constexpr uint64_t kBasis = 1469598103934665603ull;
  static constexpr uint64_t kPrime = 1099511628211ull;

  explicit Fnv64(uint64_t basis = kBasis) : h_(basis) {}
  // Byte by byte: the classic FNV-1a of a string.
  Fnv64& bytes(std::string_view s) {
    for (unsigned char c : s) h_ = (h_ ^ c) * kPrime;
    return *this;
  }
  // 8-byte words, then the tail and the length: an array's content, several
  // times faster than byte by byte (a few ms for a million vertices).
  Fnv64& words(const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      uint64_t w;
      std::memcpy(&w, p + i, 8);
      h_ = (h_ ^ w) * kPrime;
    }
    for (; i < n; ++i) h_ = (h_ ^ p[i]) * kPrime;
    h_ = (h_ ^ n) * kPrime;
    return *this;
  }
  uint64_t value() const { return h_; }

 private:
  uint64_t h_;
};

}  // namespace holo
