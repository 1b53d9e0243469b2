// An output folder held by one run at a time.
#pragma once

#include <string>

namespace holo {

// Creates `dir` (and its parents); throws OutputError naming it when it
// cannot, or when a file is in the way.
void create_output_folder(const std::string& dir);

// Creates the folder, takes an exclusive lock on it (DIR/.holorecon.lock) so
// two runs cannot mix their files in it, and removes temporary files that
// runs killed mid-write left behind (`.NAME.holorecon-tmp-PID-RANDOM` of a
// PID no longer running; nothing else). The lock is released when the object goes (or the process
// dies). Throws OutputError naming the folder when any of this fails.
class OutputFolder {
 public:
  explicit OutputFolder(const std::string& dir);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

 private:
  int lock_fd_ = -1;
};

}  // namespace holo
