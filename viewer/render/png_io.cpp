#include "png_io.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include "error.h"
#include "io/atomic_file.h"
#include "io/read_file.h"

namespace holo::view {

std::string png_bytes(const Image& img) {
  std::string out;
  stbi_write_png_to_func(
      [](void* ctx, void* data, int size) {
        static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), size_t(size));
      },
      &out, img.width, img.height, 4, img.rgba.data(), img.width * 4);
  if (out.empty()) throw Error("PNG encoding failed");
  return out;
}

void write_png(const std::string& path, const Image& img) {
  write_file_atomic(path, png_bytes(img));
}

Image read_png(const std::string& path) {
  const std::string bytes = read_file_bytes(path);
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(bytes.data()),
                                            int(bytes.size()), &w, &h, &n, 4);
  if (!px) throw Error(path + ": not a PNG image (" + stbi_failure_reason() + ")");
  Image img{w, h, std::vector<uint8_t>(px, px + size_t(w) * size_t(h) * 4)};
  stbi_image_free(px);
  return img;
}

}  // namespace holo::view
