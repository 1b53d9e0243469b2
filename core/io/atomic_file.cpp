#include "atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <signal.h>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <random>
#include <set>

#include "error.h"

namespace holo {
namespace {

constexpr std::string_view kMarker = ".holorecon-tmp-";

std::string random_hex() {
  static thread_local std::mt19937_64 gen{std::random_device{}()};
  char buf[17];
  const auto r = std::to_chars(buf, buf + 16, gen() & 0xffffffffffffull, 16);
  return std::string(buf, r.ptr);
}

// Creates a temporary file beside `target` that no one else has: O_EXCL
// fails on anything already there (a link planted under the name included:
// O_CREAT | O_EXCL never follows one), and another name is tried.
int create_temporary(const std::filesystem::path& target, std::string& tmp) {
  for (int attempt = 0; attempt < 16; ++attempt) {
    tmp = (target.parent_path() / temporary_name(target.filename().string(), ::getpid())).string() +
          random_hex();
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  errno = EEXIST;
  return -1;
}

bool process_alive(long pid) {
  return ::kill(pid_t(pid), 0) == 0 || errno == EPERM;
}

// Whether this process has not yet swept `dir` (and now counts it swept): a
// folder is listed once, not at every write (the autosave writes at every edit).
bool first_write_in(const std::string& dir) {
  static std::mutex m;
  static std::set<std::string> swept;
  std::lock_guard<std::mutex> lock(m);
  return swept.insert(dir).second;
}

}  // namespace

void remove_stale_temporaries(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir.empty() ? "." : dir, ec)) {
    const long pid = temporary_owner(e.path().filename().string());
    // Plain files only: nothing of ours is a link or a folder.
    if (pid > 0 && pid != ::getpid() && !process_alive(pid) &&
        e.symlink_status(ec).type() == fs::file_type::regular)
      fs::remove(e.path(), ec);
  }
}

std::string temporary_name(const std::string& file, long pid) {
  return "." + file + std::string(kMarker) + std::to_string(pid) + "-";
}

long temporary_owner(const std::string& name) {
  const size_t at = name.rfind(kMarker);
  if (name.size() < 2 || name[0] != '.' || at == std::string::npos || at < 2) return 0;
  const char* first = name.data() + at + kMarker.size();
  const char* last = name.data() + name.size();
  long pid = 0;
  const auto r = std::from_chars(first, last, pid);
  if (r.ec != std::errc() || pid <= 0 || r.ptr == last || *r.ptr != '-') return 0;
  const char* hex = r.ptr + 1;
  if (hex == last) return 0;
  for (const char* c = hex; c != last; ++c)
    if (!std::isxdigit(static_cast<unsigned char>(*c))) return 0;
  return pid;
}

void write_file_atomic(const std::string& path, std::string_view contents) {
  const std::filesystem::path target(path);
  std::string tmp;
  auto fail = [&](const std::string& what) {
    const std::string msg = what + ": " + std::strerror(errno);
    if (!tmp.empty()) ::unlink(tmp.c_str());
    throw OutputError(path, msg);
  };
  // What runs killed while writing left here (an export outside any output
  // folder is swept nowhere else): once per folder and process.
  if (const std::string dir = target.parent_path().string(); first_write_in(dir))
    remove_stale_temporaries(dir);
  const int fd = create_temporary(target, tmp);
  if (fd < 0) {
    tmp.clear();  // nothing of ours to remove
    fail("cannot create temporary file");
  }
  size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      fail("write failed");
    }
    done += size_t(n);
  }
  if (::fsync(fd) != 0) {
    ::close(fd);
    fail("fsync failed");
  }
  if (::close(fd) != 0) fail("close failed");
  // rename replaces a link at `path` itself, never the file it points to.
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("rename failed");
}

}  // namespace holo
