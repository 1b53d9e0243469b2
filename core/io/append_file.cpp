#include "append_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "error.h"

namespace holo {
namespace {

[[noreturn]] void fail(const std::string& path, const char* what) {
  throw Error(path + ": cannot " + what + " (" + std::strerror(errno) + ")");
}

}  // namespace

AppendFile::~AppendFile() {
  close();
}

void AppendFile::open(const std::string& path) {
  close();
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) fail(path, "open for appending");
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw Error(path + ": not a regular file, so not appended to");
  }
  fd_ = fd;
  path_ = path;
}

void AppendFile::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  path_.clear();
}

void AppendFile::append(std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(path_, "append");
    bytes.remove_prefix(size_t(n));
  }
}

void AppendFile::truncate(long long size) {
  if (::ftruncate(fd_, off_t(size)) != 0) fail(path_, "truncate");
}

}  // namespace holo
