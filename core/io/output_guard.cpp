#include "output_guard.h"

#include <cstdlib>
#include <filesystem>

#include "error.h"
#include "io/atomic_file.h"

namespace holo {
namespace fs = std::filesystem;

fs::path resolved_path(const std::string& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal() : r;
}

bool lies_in(const fs::path& inside, const fs::path& dir) {
  for (fs::path p = inside.parent_path(); !p.empty(); p = p.parent_path()) {
    if (p == dir) return true;
    if (p == p.root_path()) break;
  }
  return false;
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return resolved_path(a) == resolved_path(b);
}

void check_output_folder(const std::string& dir, const std::vector<std::string>& inputs,
                         bool force) {
  const fs::path d = resolved_path(dir);
  if (d == d.root_path())
    throw OutputError(dir, "refusing to write into the root folder: name a folder of its own");
  if (const char* home = std::getenv("HOME"); home && *home && d == resolved_path(home))
    throw OutputError(dir, "refusing to write into the home folder: name a folder of its own");
  for (const std::string& in : inputs)
    if (!in.empty() && lies_in(resolved_path(in), d))
      throw OutputError(dir, "the folder holds the input " + in +
                                 ", which the run's outputs could replace: choose another folder");
  std::error_code ec;
  if (fs::is_symlink(d / ".holorecon.lock", ec))
    throw OutputError(dir,
                      ".holorecon.lock there is a link, not holorecon's lock: not following it");
  if (force || !fs::is_directory(d, ec) || fs::exists(d / ".holorecon.lock", ec)) return;
  std::string names;
  size_t count = 0;
  for (const auto& e : fs::directory_iterator(d, ec)) {
    const std::string name = e.path().filename().string();
    if (temporary_owner(name) > 0) continue;  // ours: a killed run's (the lock swept them)
    if (count++ < 3) names += (names.empty() ? "" : ", ") + name;
  }
  if (count == 0) return;
  if (count > 3) names += ", ... (" + std::to_string(count) + " entries)";
  throw OutputError(dir,
                    "the folder holds files that are not holorecon's (" + names +
                        "): choose an empty or new folder, or add --force to write among them");
}

void check_export_path(const std::string& path, const std::vector<std::string>& inputs) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw OutputError(path, "is a folder: name a file to export to");
  for (const std::string& in : inputs)
    if (!in.empty() && same_file(path, in))
      throw OutputError(path, "is an input of this run (" + in + "): it would be replaced");
}

}  // namespace holo
