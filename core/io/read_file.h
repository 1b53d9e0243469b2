// Reading a whole user file: a scan, a session, a params or script file.
#pragma once

#include <string>

namespace holo {

// Reads a whole file into memory; throws InputError naming the file when it
// cannot (no such file, a directory, a FIFO or device, a failed read).
std::string read_file_bytes(const std::string& path);

}  // namespace holo
