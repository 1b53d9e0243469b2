#include "batch_tasks.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "content_hash.h"
#include "error.h"
#include "formats.h"
#include "io/read_file.h"

namespace holo {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string hex(uint64_t h) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// A folder a run wrote (its report.json beside the files) holds outputs, not
// scans: its .ply clouds and .obj models are not taken as more scans.
bool is_run_output(const fs::path& dir) {
  std::error_code ec;
  return fs::exists(dir / "report.json", ec);
}

}  // namespace

std::string task_name(const std::string& relative) {
  std::string name;
  for (const auto& part : fs::path(relative)) name += (name.empty() ? "" : "__") + part.string();
  return name;
}

std::vector<BatchTask> batch_tasks(const std::string& dir, const std::string& skip) {
  std::error_code ec;
  std::vector<fs::path> scans;
  const fs::path root(dir);
  if (fs::is_regular_file(root, ec)) {
    if (!is_scan_file(dir)) throw Error(dir + ": not a scan (" + formats_list(true) + ")");
    scans.push_back(root);
  } else if (fs::is_directory(root, ec)) {
    const fs::path skipped = skip.empty() ? fs::path() : fs::weakly_canonical(skip, ec);
    fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec),
        end;
    for (; !ec && it != end; it.increment(ec)) {
      const fs::path p = it->path();
      if (it->is_directory(ec) &&
          ((!skipped.empty() && fs::weakly_canonical(p, ec) == skipped) || is_run_output(p))) {
        it.disable_recursion_pending();
        continue;
      }
      if (it->is_regular_file(ec) && is_scan_file(p.string()) && !is_run_output(p.parent_path()))
        scans.push_back(p);
    }
  } else {
    throw Error(dir + ": no such folder or scan");
  }
  std::sort(scans.begin(), scans.end());
  if (scans.empty()) throw Error(dir + ": holds no scan (" + formats_list(true) + ")");
  std::vector<BatchTask> tasks;
  for (const fs::path& p : scans) {
    const fs::path rel = scans.size() == 1 && p == root ? p.filename() : p.lexically_relative(root);
    tasks.push_back({tasks.size() + 1, p.string(), task_name(rel.string()), nullptr});
  }
  return tasks;
}

std::string scan_fingerprint(const std::string& path) {
  // In blocks: a 2 GB scan is not held in memory to be told unchanged.
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open");
  Fnv64 h;
  std::vector<char> block(size_t(1) << 20);
  while (in.read(block.data(), std::streamsize(block.size())) || in.gcount() > 0)
    h.words(block.data(), size_t(in.gcount()));
  return hex(h.value());
}

std::string settings_fingerprint(const std::vector<std::string>& run_args) {
  Fnv64 h;
  for (const std::string& a : run_args) h.bytes(a).bytes(std::string_view("\0", 1));
  return hex(h.value());
}

bool task_is_current(const json& record, const std::string& scan_hash,
                     const std::string& settings_hash) {
  // A run that failed on its input fails again; one killed by a signal (out
  // of memory, a stopped machine) may not: that one runs again.
  return record.is_object() && record.value("scan_hash", "") == scan_hash &&
         record.value("settings_hash", "") == settings_hash &&
         record.value("exit_status", 128) < 128;
}

json task_record(const BatchTask& t, int exit_status, double seconds, const std::string& out_dir,
                 const std::string& scan_hash, const std::string& settings_hash,
                 const std::string& error_line) {
  json r = {{"index", t.index},
            {"scan", t.scan},
            {"name", t.name},
            {"exit_status", exit_status},
            {"seconds", seconds},
            {"scan_hash", scan_hash},
            {"settings_hash", settings_hash}};
  json warnings = json::array();
  std::error_code ec;
  const fs::path report = fs::path(out_dir) / "report.json";
  if (fs::exists(report, ec)) {
    try {
      const json j = json::parse(read_file_bytes(report.string()));
      if (j.contains("shell")) {
        r["area_m2"] = j["shell"].value("floor_area_m2", 0.0);
        r["height_m"] = j["shell"].value("ceiling_height_m", 0.0);
        r["walls"] = j["shell"].contains("outline") ? j["shell"]["outline"].size() : 0;
      }
      if (j.contains("layout") && j["layout"].contains("openings"))
        r["openings"] = j["layout"]["openings"].size();
      if (j.contains("warnings")) warnings = j["warnings"];
    } catch (const std::exception& e) {
      warnings.push_back(std::string("report.json unreadable: ") + e.what());
    }
  }
  r["warnings"] = warnings;
  if (fs::exists(fs::path(out_dir) / "plan.svg", ec)) r["plan"] = t.name + "/plan.svg";
  r["status"] = exit_status != 0 ? "failed" : warnings.empty() ? "ok" : "warnings";
  if (exit_status != 0) r["error"] = error_line;
  return r;
}

json batch_summary(const std::string& out_dir) {
  std::vector<json> tasks;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out_dir, ec)) {
    const fs::path rec = e.path() / "task.json";
    if (!e.is_directory(ec) || !fs::exists(rec, ec)) continue;
    try {
      tasks.push_back(json::parse(read_file_bytes(rec.string())));
    } catch (const std::exception&) {
      continue;  // a task still being written (or broken) is not in the summary yet
    }
  }
  auto rank = [](const json& t) {
    const std::string s = t.value("status", "failed");
    return s == "failed" ? 0 : s == "warnings" ? 1 : 2;
  };
  std::sort(tasks.begin(), tasks.end(), [&](const json& a, const json& b) {
    return std::make_pair(rank(a), a.value("name", "")) <
           std::make_pair(rank(b), b.value("name", ""));
  });
  json counts = {{"ok", 0}, {"warnings", 0}, {"failed", 0}};
  double seconds = 0;
  for (const json& t : tasks) {
    counts[t.value("status", "failed")] = counts[t.value("status", "failed")].get<int>() + 1;
    seconds += t.value("seconds", 0.0);
  }
  return {{"tasks", tasks}, {"counts", counts}, {"run_seconds", seconds}};
}

}  // namespace holo
