// Every file holorecon writes goes through here: written to a temporary file
// beside the target, then renamed over it, so a crash never leaves half a file
// and never destroys the user's previous version.
#pragma once

#include <string>
#include <string_view>

namespace holo {

// Throws holo::Error naming the file on failure.
void write_file_atomic(const std::string& path, std::string_view contents);

}  // namespace holo
