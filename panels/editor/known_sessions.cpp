#include "known_sessions.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "io/atomic_file.h"
#include "io/output_guard.h"
#include "session.h"
#include "state_dir.h"

namespace holo::panels {
namespace {

constexpr size_t kKept = 200;  // scans remembered: the oldest are forgotten

std::filesystem::path known_file() {
  return state_dir() / "sessions";
}

// Lines "HASH<TAB>PATH", oldest first.
std::vector<std::pair<std::string, std::string>> read_known() {
  std::vector<std::pair<std::string, std::string>> out;
  std::ifstream in(known_file());
  for (std::string line; std::getline(in, line);) {
    const size_t tab = line.find('\t');
    if (tab != std::string::npos && tab > 0)
      out.emplace_back(line.substr(0, tab), line.substr(tab + 1));
  }
  return out;
}

}  // namespace

void remember_session(const std::string& scan_hash, const std::string& session) {
  if (scan_hash.empty() || session.find('\n') != std::string::npos) return;
  try {
    auto known = read_known();
    std::erase_if(known, [&](const auto& k) { return k.first == scan_hash; });
    known.emplace_back(scan_hash, session);
    if (known.size() > kKept) known.erase(known.begin(), known.end() - long(kKept));
    std::ostringstream text;
    for (const auto& [hash, path] : known) text << hash << '\t' << path << '\n';
    std::filesystem::create_directories(state_dir());
    write_file_atomic(known_file().string(), text.str());
  } catch (const std::exception&) {
    // Only a convenience: the session itself was written.
  }
}

std::string remembered_session(const std::string& scan_hash, const std::string& scan_path) {
  if (scan_hash.empty()) return "";
  for (const auto& [hash, path] : read_known())
    if (hash == scan_hash) {
      try {
        std::vector<std::string> ignored;
        std::error_code ec;
        if (std::filesystem::is_regular_file(path, ec) &&
            same_file(parse_session(path, ignored).scan_path, scan_path))
          return path;
      } catch (const std::exception&) {
      }
      return "";
    }
  return "";
}

}  // namespace holo::panels
