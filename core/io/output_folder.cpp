#include "output_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>

#include "error.h"

namespace holo {
namespace {

// `.NAME.tmp-PID` as write_file_atomic names its temporaries; the PID, or 0.
long temporary_owner(const std::string& name) {
  const size_t at = name.rfind(".tmp-");
  if (name.empty() || name[0] != '.' || at == std::string::npos) return 0;
  long pid = 0;
  const char* first = name.data() + at + 5;
  const char* last = name.data() + name.size();
  const auto r = std::from_chars(first, last, pid);
  return r.ec == std::errc() && r.ptr == last ? pid : 0;
}

bool process_alive(long pid) {
  return ::kill(pid_t(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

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
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0)
    throw OutputError(dir, std::string("cannot write into the folder: ") + std::strerror(errno));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw OutputError(dir, "another holorecon run is writing into this folder");
  }
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const long pid = temporary_owner(e.path().filename().string());
    if (pid > 0 && pid != ::getpid() && !process_alive(pid)) fs::remove(e.path(), ec);
  }
}

OutputFolder::~OutputFolder() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

}  // namespace holo
