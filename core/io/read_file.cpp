#include "read_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "error.h"

namespace holo {

int open_regular_file(const std::string& path, size_t& size) {
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer
  // (forever); the check below then refuses it. Regular files ignore the flag.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw InputError(path, "", std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    throw InputError(path, "", "cannot open: " + why);
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    // A FIFO or a device would block or never end (a session naming /dev/zero).
    throw InputError(path, "",
                     S_ISDIR(st.st_mode) ? "is a directory, not a file" : "is not a regular file");
  }
  size = size_t(st.st_size);
  return fd;
}

std::string read_file_bytes(const std::string& path) {
  size_t size = 0;
  const int fd = open_regular_file(path, size);
  std::string bytes(size, '\0');
  size_t done = 0;
  while (done < size) {
    const ssize_t n = ::read(fd, bytes.data() + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      throw InputError(path, "byte " + std::to_string(done), "read failed: " + why);
    }
    if (n == 0) break;  // the file shrank while it was read: what it has
    done += size_t(n);
  }
  ::close(fd);
  bytes.resize(done);
  return bytes;
}

}  // namespace holo
