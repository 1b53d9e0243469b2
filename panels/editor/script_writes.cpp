#include "script_writes.h"

#include <unistd.h>

#include <filesystem>
#include <mutex>
#include <set>

#include "error.h"

namespace holo::panels {
namespace {

namespace fs = std::filesystem;

fs::path resolved(const fs::path& p) {
  std::error_code ec;
  const fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal() : r;
}

bool lies_in(const fs::path& file, const fs::path& dir) {
  const auto rel = file.lexically_relative(dir);
  return !rel.empty() && *rel.begin() != "..";
}

std::mutex& written_mutex() {
  static std::mutex m;
  return m;
}
std::set<fs::path>& written() {
  static std::set<fs::path> w;
  return w;
}

}  // namespace

void check_script_write(const ScriptLine& l, const std::string& script_path) {
  const fs::path target = resolved(l.words[1]);
  const fs::path here = resolved(fs::current_path());
  const fs::path script_dir =
      script_path.empty() ? here : resolved(fs::path(script_path)).parent_path();
  if (!lies_in(target, here) && !lies_in(target, script_dir))
    throw Error(l.words[1] + ": a script writes only inside its own folder (" +
                script_dir.string() + ") or the folder the editor was started in (" +
                here.string() + ")");
  std::error_code ec;
  const bool exists = fs::symlink_status(l.words[1], ec).type() != fs::file_type::not_found && !ec;
  const bool overwrite = l.words.back() == "--overwrite";
  std::lock_guard<std::mutex> lock(written_mutex());
  if (exists && !overwrite && !written().count(target))
    throw Error(l.words[1] + " exists: end the line with --overwrite to replace it");
}

bool editor_wrote(const std::string& file) {
  std::lock_guard<std::mutex> lock(written_mutex());
  return written().count(resolved(file)) > 0;
}

void note_script_write(const std::string& file) {
  std::lock_guard<std::mutex> lock(written_mutex());
  written().insert(resolved(file));
}

}  // namespace holo::panels
