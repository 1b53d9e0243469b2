// LZF (liblzf's format, which PCL writes) decoded by hand: Debian ships no
// liblzf, and PCL's copy lives in libpcl_io, which loads VTK at start-up. The
// format is two codes, so the bounds-checked decoder is short.
#include "lzf.h"

namespace holo {

long long lzf_decompress(const unsigned char* in, size_t in_size, unsigned char* out,
                         size_t out_size) {
  size_t ip = 0, op = 0;
  while (ip < in_size) {
    const unsigned ctrl = in[ip++];
    if (ctrl < 32) {  // a literal run of ctrl + 1 bytes
      const size_t len = ctrl + 1;
      if (len > in_size - ip || len > out_size - op) return -1;
      for (size_t i = 0; i < len; ++i) out[op++] = in[ip++];
      continue;
    }
    size_t len = ctrl >> 5;  // a back reference
    if (len == 7) {
      if (ip >= in_size) return -1;
      len += in[ip++];
    }
    if (ip >= in_size) return -1;
    const size_t distance = ((ctrl & 0x1f) << 8) + in[ip++] + 1;
    len += 2;
    if (distance > op || len > out_size - op) return -1;
    // Byte by byte: the source may overlap the bytes being written.
    for (size_t i = 0; i < len; ++i, ++op) out[op] = out[op - distance];
  }
  return static_cast<long long>(op);
}

}  // namespace holo
