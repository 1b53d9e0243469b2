#include "mapped_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "error.h"
#include "import.h"

namespace holo {

MappedFile::MappedFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    copy_ = read_file_bytes(path);  // its checks give the message (a directory, no such file)
    data_ = copy_.data(), size_ = copy_.size();
    return;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_size == 0) {
    ::close(fd);
    copy_ = read_file_bytes(path);  // not regular: its message; empty: the parser's
    data_ = copy_.data(), size_ = copy_.size();
    return;
  }
  // MAP_POPULATE maps every page now, in one pass through the kernel, rather
  // than one fault per 16 pages as the parser walks the file.
  void* p = ::mmap(nullptr, size_t(st.st_size), PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  ::close(fd);
  if (p == MAP_FAILED) {
    copy_ = read_file_bytes(path);
    data_ = copy_.data(), size_ = copy_.size();
    return;
  }
  ::madvise(p, size_t(st.st_size), MADV_SEQUENTIAL);
  data_ = static_cast<const char*>(p), size_ = size_t(st.st_size), mapped_ = true;
}

MappedFile::~MappedFile() {
  if (mapped_) ::munmap(const_cast<char*>(data_), size_);
}

}  // namespace holo
