// A scan file's bytes in memory, for the parsers to read as a string_view.
//
// Not a std::string: its zero fill (a 195 MB memset for a 3-million-triangle
// OBJ) and the extra copy were a third of the import. Not a mapping of the
// file either: when the file is rewritten while it is read (a user saving a new
// scan over the open one, tests/test_editor.cpp does it) a mapping raises
// SIGBUS. The bytes are read into fresh pages asked for as huge pages (512
// times fewer page faults), and a file that shrinks meanwhile is read as far as
// it goes.
#pragma once

#include <string>
#include <string_view>

namespace holo {

class FileBuffer {
 public:
  // Throws InputError naming the file when it cannot be read or is not a regular file.
  explicit FileBuffer(const std::string& path);
  ~FileBuffer();
  FileBuffer(const FileBuffer&) = delete;
  FileBuffer& operator=(const FileBuffer&) = delete;

  std::string_view bytes() const { return {data_, size_}; }

 private:
  char* data_ = nullptr;
  size_t size_ = 0, capacity_ = 0;
  std::string small_;  // files under a few MB, and special cases: read_file_bytes
};

}  // namespace holo
