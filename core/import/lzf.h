// LZF decompression, for PCD's binary_compressed bodies.
#pragma once

#include <cstddef>
#include <cstdint>

namespace holo {

// The most one compressed byte can expand to: a back reference of 3 bytes
// copies at most 264. A header claiming more than `compressed * kLzfMaxRatio`
// bytes is lying and is refused before the output is allocated.
inline constexpr uint64_t kLzfMaxRatio = 88;

// Decompresses `in` into `out` (capacity `out_size`). Returns the bytes
// written, or -1 if the data is corrupt: a reference before the start of the
// output, a run past the end of the input or of the output.
long long lzf_decompress(const unsigned char* in, size_t in_size, unsigned char* out,
                         size_t out_size);

}  // namespace holo
