// PNG in and out through stb_image / stb_image_write, written atomically.
#pragma once

#include <string>

#include "renderer.h"

namespace holo::view {

void write_png(const std::string& path, const Image& img);  // throws holo::Error naming the file
Image read_png(const std::string& path);                    // RGBA; throws holo::Error
std::string png_bytes(const Image& img);

}  // namespace holo::view
