// A scan file's bytes, mapped read-only: the parsers read the page cache
// directly, with no copy and no zero-filled buffer (which were most of the
// import's time on a 3-million-triangle scan: a 195 MB memset, a 195 MB
// copy and twice the page faults).
//
// If another program truncates the file while it is mapped, reading past its
// new end raises SIGBUS; the mapping lives only as long as the import reads it.
#pragma once

#include <string>
#include <string_view>

namespace holo {

class MappedFile {
 public:
  // Throws InputError naming the file when it cannot be opened or is not a regular file.
  explicit MappedFile(const std::string& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view bytes() const { return {data_, size_}; }

 private:
  const char* data_ = nullptr;
  size_t size_ = 0;
  bool mapped_ = false;
  std::string copy_;  // when mapping fails (a file system without mmap): read instead
};

}  // namespace holo
