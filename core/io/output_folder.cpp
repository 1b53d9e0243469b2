#include "output_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "error.h"
#include "io/atomic_file.h"

namespace holo {

void create_output_folder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw OutputError(
        dir, "cannot create the output folder" +
                 (ec ? " (" + ec.message() + ")" : std::string(" (a file is in the way)")));
}

OutputFolder::OutputFolder(const std::string& dir) {
  namespace fs = std::filesystem;
  create_output_folder(dir);
  std::error_code ec;
  const std::string lock = (fs::path(dir) / ".holorecon.lock").string();
  // O_NOFOLLOW: a link planted as the lock (dangling or not) is refused, not
  // followed to create or open a file elsewhere.
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (lock_fd_ < 0 && errno == ELOOP)
    throw OutputError(dir,
                      ".holorecon.lock there is a link, not holorecon's lock: not following it");
  if (lock_fd_ < 0)
    throw OutputError(dir, std::string("cannot write into the folder: ") + std::strerror(errno));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw OutputError(dir, "another holorecon run is writing into this folder");
  }
  remove_stale_temporaries(dir);
}

OutputFolder::~OutputFolder() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

}  // namespace holo
