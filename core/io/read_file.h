// Reading a whole user file: a scan, a session, a params or script file.
#pragma once

#include <cstddef>
#include <string>

namespace holo {

// Reads a whole file into memory; throws InputError naming the file when it
// cannot (no such file, a directory, a FIFO or device, a failed read).
std::string read_file_bytes(const std::string& path);

// Opens a regular file for reading without blocking on a FIFO; its size in
// `size`. Throws InputError naming the file (no such file, a directory, a
// FIFO or device). The caller closes the descriptor.
int open_regular_file(const std::string& path, size_t& size);

}  // namespace holo
