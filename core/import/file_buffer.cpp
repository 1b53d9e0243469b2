#include "file_buffer.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "error.h"
#include "import.h"
#include "io/read_file.h"

namespace holo {
namespace {

constexpr size_t kLarge = size_t(4) << 20;  // below this, a plain read is as fast

}  // namespace

FileBuffer::FileBuffer(const std::string& path) {
  size_t file_size = 0;
  const int fd = open_regular_file(path, file_size);  // refuses a FIFO without waiting on it
  if (file_size < kLarge) {
    ::close(fd);
    small_ = read_file_bytes(path);
    data_ = small_.data(), size_ = small_.size();
    return;
  }
  capacity_ = file_size;
  void* p = ::mmap(nullptr, capacity_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) {
    ::close(fd);
    throw InputError(path, "",
                     "out of memory for a file of " + std::to_string(capacity_) + " bytes");
  }
  ::madvise(p, capacity_, MADV_HUGEPAGE);  // advice only: ignored where unsupported
  data_ = static_cast<char*>(p);
  while (size_ < capacity_) {
    const ssize_t n = ::read(fd, data_ + size_, capacity_ - size_);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::munmap(data_, capacity_);
      throw InputError(path, "byte " + std::to_string(size_), "read failed: " + why);
    }
    if (n == 0) break;  // the file shrank while it was read: parse what it has
    size_ += size_t(n);
  }
  ::close(fd);
}

FileBuffer::~FileBuffer() {
  if (capacity_) ::munmap(data_, capacity_);
}

}  // namespace holo
