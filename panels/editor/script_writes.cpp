#include "script_writes.h"

#include <unistd.h>

#include <filesystem>
#include <mutex>
#include <set>

#include "error.h"
#include "io/output_guard.h"

namespace holo::panels {
namespace {

namespace fs = std::filesystem;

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
  const fs::path target = resolved_path(l.words[1]);
  const fs::path here = resolved_path(fs::current_path().string());
  const fs::path script_dir = script_path.empty() ? here : resolved_path(script_path).parent_path();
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
  return written().count(resolved_path(file)) > 0;
}

void note_script_write(const std::string& file) {
  std::lock_guard<std::mutex> lock(written_mutex());
  written().insert(resolved_path(file));
}

}  // namespace holo::panels
