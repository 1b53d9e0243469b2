// A batch of scans (`holorecon batch`): the tasks a folder gives, what a
// finished task leaves behind (task.json in its own output folder) and the
// summary over all of them (summary.json, summary.html). Each task is one
// independent `holorecon run`, so any engine can run them (the batch's own
// --jobs, GNU parallel, a Slurm array): this file holds no scheduler.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace holo {

struct BatchTask {
  size_t index = 0;  // 1-based, in the listing's order
  std::string scan;  // the scan's path
  std::string name;  // its output folder's name under OUT (unique, from the relative path)
  // A project's scan: its session (project_file.h), passed to its run as
  // --params, --decisions and --layout; null for a folder's.
  nlohmann::json session;
};

// A task's output folder name from the scan's path relative to the folder.
std::string task_name(const std::string& relative);

// The scans under `dir` (every file a scan format names, in sorted order,
// folders walked; `skip`, the output folder, left out), or the one scan
// `dir` is. Throws holo::Error naming the folder when it holds none.
std::vector<BatchTask> batch_tasks(const std::string& dir, const std::string& skip = "");

// What a task's record says of a run, and whether a record still stands: the
// same scan content (its fingerprint) and the same settings (the arguments
// passed on to `run`), and a run that ended (not one a signal killed).
std::string scan_fingerprint(const std::string& path);
std::string settings_fingerprint(const std::vector<std::string>& run_args);
bool task_is_current(const nlohmann::json& record, const std::string& scan_hash,
                     const std::string& settings_hash);

// A finished run's record from its exit status, time and output folder
// (report.json: area, walls, openings, warnings); status "ok", "warnings" or
// "failed" (with the run's last error line).
nlohmann::json task_record(const BatchTask& t, int exit_status, double seconds,
                           const std::string& out_dir, const std::string& scan_hash,
                           const std::string& settings_hash, const std::string& error_line);

// The records found under OUT (each task folder's task.json), failed first,
// then with warnings, then the rest, each group by name; and the page a
// person reads them in (a thumbnail of each room's plan, its numbers).
nlohmann::json batch_summary(const std::string& out_dir);
std::string batch_summary_html(const nlohmann::json& summary);

}  // namespace holo
