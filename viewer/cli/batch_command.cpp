// holorecon batch DIR --out OUT [--jobs N]: every scan of a folder through
// `holorecon run`, each in its own process (OUT/NAME/: the run's files, its
// floor plan, run.log and task.json), at most N at once, with a progress
// line; a scan whose content and settings are unchanged since a run that did
// not fail is not run again; then OUT/summary.json and OUT/summary.html.
// `--list` and `--task K` hand the same tasks to any other engine (GNU
// parallel, a Slurm array: scripts/batch-*.sh), `--summarize OUT` writes the
// summary after them. We write no scheduler: processes and waitpid.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>

#include "batch/batch_tasks.h"
#include "batch/project_file.h"
#include "batch/storey.h"
#include "commands.h"
#include "error.h"
#include "io/atomic_file.h"
#include "io/output_folder.h"
#include "io/read_file.h"
#include "worker_threads.h"

extern char** environ;

namespace holo::cli {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct BatchOptions {
  std::string dir, out, summarize;
  unsigned jobs = 1;
  size_t task = 0;
  bool list = false, force = false;
  std::vector<std::string> sets;
  std::string params;
};

// The arguments every task's run gets beyond its scan and folder.
std::vector<std::string> run_args(const BatchOptions& o) {
  std::vector<std::string> a;
  for (const std::string& s : o.sets) a.insert(a.end(), {"--set", s});
  if (!o.params.empty()) a.insert(a.end(), {"--params", fs::absolute(o.params).string()});
  return a;
}

std::string last_error_line(const std::string& log) {
  std::string text;
  try {
    text = read_file_bytes(log);
  } catch (const std::exception&) {
    return "";
  }
  std::string last;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(pos, end - pos);
    if (line.rfind("holorecon: ", 0) == 0) last = line;
    pos = end + 1;
  }
  return last;
}

// A task started: its process and what its record needs.
struct Running {
  BatchTask task;
  std::string scan_hash, settings_hash;
  Clock::time_point start;
};

class Batch {
 public:
  explicit Batch(const BatchOptions& o) : o_(o), args_(run_args(o)) {
    // The runs share the cores: each takes its share of the threads (the
    // environment as it is, HOLORECON_THREADS set or replaced).
    const unsigned share = std::max(1u, worker_threads() / std::max(1u, o.jobs));
    for (char** e = environ; *e; ++e)
      if (std::strncmp(*e, "HOLORECON_THREADS=", 18) != 0) env_text_.push_back(*e);
    env_text_.push_back("HOLORECON_THREADS=" + std::to_string(share));
    for (std::string& e : env_text_) env_.push_back(e.data());
    env_.push_back(nullptr);
  }

  // Starts task t unless its record stands; false when it was skipped.
  bool start(const BatchTask& t, std::map<pid_t, Running>& running) {
    const std::string dir = (fs::path(o_.out) / t.name).string();
    const std::string hash = scan_fingerprint(t.scan);
    // A project's scan runs with its session: that is part of its settings.
    const bool session = t.session.is_object() && !t.session.empty();
    std::vector<std::string> args = args_;
    // Beside the run's folder, not in it: a run's folder holds none of its inputs.
    const std::string session_file = (fs::path(o_.out) / (t.name + ".session.json")).string();
    if (session)
      args.insert(args.end(), {"--params", session_file, "--decisions", session_file, "--layout",
                               session_file});
    std::vector<std::string> hashed = args_;
    if (session) hashed.push_back(t.session.dump());
    const std::string settings = settings_fingerprint(hashed);
    const fs::path rec = fs::path(dir) / "task.json";
    std::error_code ec;
    if (!o_.force && fs::exists(rec, ec)) {
      try {
        if (task_is_current(nlohmann::json::parse(read_file_bytes(rec.string())), hash, settings))
          return false;
      } catch (const std::exception&) {
      }
    }
    // OUT/NAME is the batch's own folder: a link planted there is not followed.
    if (fs::is_symlink(dir, ec))
      throw OutputError(dir, "is a link, not a folder this batch made (remove it)");
    create_output_folder(dir);
    fs::remove(rec, ec);
    if (session) write_file_atomic(session_file, t.session.dump(1) + "\n");
    std::vector<std::string> argv = {
        self(),   "run", t.scan, "--out", dir, "--export", (fs::path(dir) / "plan.svg").string(),
        "--force"};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> cargv;
    for (std::string& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    const std::string log = (fs::path(dir) / "run.log").string();
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW,
                                     0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    pid_t pid = 0;
    const int err = posix_spawn(&pid, cargv[0], &fa, nullptr, cargv.data(), env_.data());
    posix_spawn_file_actions_destroy(&fa);
    if (err != 0) throw Error(t.scan + ": cannot start holorecon run: " + std::strerror(err));
    running[pid] = {t, hash, settings, Clock::now()};
    return true;
  }

  // Waits for one task; writes its record. Returns its status word.
  std::string finish(std::map<pid_t, Running>& running) {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    const auto it = running.find(pid);
    if (it == running.end()) return "";
    const Running r = it->second;
    running.erase(it);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    const double s = std::chrono::duration<double>(Clock::now() - r.start).count();
    const std::string dir = (fs::path(o_.out) / r.task.name).string();
    const nlohmann::json rec = task_record(r.task, code, s, dir, r.scan_hash, r.settings_hash,
                                           last_error_line((fs::path(dir) / "run.log").string()));
    write_file_atomic((fs::path(dir) / "task.json").string(), rec.dump(1));
    return rec["status"].get<std::string>();
  }

 private:
  static std::string self() {
    std::error_code ec;
    const fs::path p = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string("holorecon") : p.string();
  }

  const BatchOptions& o_;
  std::vector<std::string> args_;
  std::vector<std::string> env_text_;
  std::vector<char*> env_;
};

// A folder's scans, or a project's (its file named, or a folder holding one)
// with their sessions: then `project` is set.
std::vector<BatchTask> tasks_of(const std::string& dir, const std::string& out,
                                std::optional<Project>& project) {
  std::error_code ec;
  const fs::path named(dir);
  const fs::path file = named.filename() == kProjectFileName ? named : named / kProjectFileName;
  if (!fs::is_regular_file(file, ec)) return batch_tasks(dir, out);
  project = parse_project(file.string());
  std::fprintf(stderr, "holorecon batch: the project %s (%zu scans)\n", file.c_str(),
               project->scans.size());
  return project_tasks(*project);
}

// OUT/project.json: the project a batch ran, so that `--summarize OUT` after
// tasks run one by one elsewhere (GNU parallel, Slurm) writes its storey too.
constexpr const char* kBatchProject = "project.json";

void note_project(const std::string& out, const std::string& project_file) {
  const nlohmann::json j = {{"project", fs::absolute(project_file).lexically_normal().string()}};
  write_file_atomic((fs::path(out) / kBatchProject).string(), j.dump(1) + "\n");
}

// The project OUT/project.json names, when there is one.
std::optional<Project> noted_project(const std::string& out) {
  std::error_code ec;
  const fs::path note = fs::path(out) / kBatchProject;
  if (!fs::is_regular_file(note, ec)) return std::nullopt;
  const auto j = nlohmann::json::parse(read_file_bytes(note.string()), nullptr, false);
  if (!j.is_object() || !j.contains("project") || !j["project"].is_string())
    throw InputError(note.string(), "project", "not the path of a project file");
  return parse_project(j["project"].get<std::string>());
}

// A project's rooms in one plan: OUT/storey.json and OUT/storey.svg.
void write_storey(const Project& p, const std::string& out) {
  const Storey s = build_storey(p, out);
  write_file_atomic((fs::path(out) / "storey.json").string(), storey_json(s).dump(1) + "\n");
  write_file_atomic((fs::path(out) / "storey.svg").string(), storey_svg(s));
  std::fprintf(stderr, "holorecon batch: the storey: %zu rooms from %zu scans; %s\n",
               s.rooms.size(), p.scans.size(), (fs::path(out) / "storey.svg").c_str());
}

void write_summary(const std::string& out) {
  const nlohmann::json s = batch_summary(out);
  write_file_atomic((fs::path(out) / "summary.json").string(), s.dump(1));
  write_file_atomic((fs::path(out) / "summary.html").string(), batch_summary_html(s));
  const auto& c = s["counts"];
  std::fprintf(stderr, "holorecon batch: %zu scans: %d ok, %d with warnings, %d failed; %s\n",
               s["tasks"].size(), c["ok"].get<int>(), c["warnings"].get<int>(),
               c["failed"].get<int>(), (fs::path(out) / "summary.html").c_str());
}

int run_batch(const BatchOptions& o) {
  if (!o.summarize.empty()) {
    write_summary(o.summarize);
    if (const std::optional<Project> p = noted_project(o.summarize)) write_storey(*p, o.summarize);
    return kOk;
  }
  auto usage = [](const std::string& what) {
    std::fprintf(stderr, "holorecon batch: %s\n", what.c_str());
    return int(kUsage);
  };
  if (o.dir.empty() || (o.out.empty() && !o.list))
    return usage("give the scans' folder and --out (or --summarize OUT)");
  std::optional<Project> project;
  const std::vector<BatchTask> tasks = tasks_of(o.dir, o.out, project);
  if (o.list) {
    for (const BatchTask& t : tasks) std::printf("%zu\t%s\n", t.index, t.scan.c_str());
    return kOk;
  }
  create_output_folder(o.out);
  if (project) note_project(o.out, project_file(project->dir));
  Batch b(o);
  std::map<pid_t, Running> running;
  if (o.task) {
    if (o.task > tasks.size())
      return usage("--task " + std::to_string(o.task) + " of " + std::to_string(tasks.size()) +
                   " tasks");
    if (b.start(tasks[o.task - 1], running)) b.finish(running);
    return kOk;
  }
  size_t next = 0, done = 0, skipped = 0;
  auto progress = [&](const std::string& last) {
    std::fprintf(stderr, "\rholorecon batch: %zu of %zu done (%zu unchanged), last %s   ", done,
                 tasks.size(), skipped, last.c_str());
  };
  const unsigned jobs = std::max(1u, o.jobs);
  while (next < tasks.size() || !running.empty()) {
    while (next < tasks.size() && running.size() < jobs) {
      if (!b.start(tasks[next], running)) {
        ++skipped, ++done;
        progress("unchanged");
      }
      ++next;
    }
    if (running.empty()) continue;
    const std::string status = b.finish(running);
    ++done;
    progress(status);
  }
  std::fprintf(stderr, "\n");
  write_summary(o.out);
  if (project) write_storey(*project, o.out);
  return kOk;
}

}  // namespace

void add_batch_command(CLI::App& app) {
  auto o = std::make_shared<BatchOptions>();
  auto* cmd = app.add_subcommand(
      "batch", "Run every scan of a folder (in parallel processes) and summarise them");
  cmd->add_option("dir", o->dir,
                  "folder of scans (walked; run output folders skipped), a scan, or a project "
                  "(its .holorecon-project.json, or a folder holding one: each scan with its "
                  "session)");
  cmd->add_option("--out", o->out, "output folder: a folder per scan, summary.json, summary.html");
  cmd->add_option("--jobs,-j", o->jobs, "scans run at once")->default_val(1);
  cmd->add_option("--set", o->sets, "id=value for every scan's run (as run --set)");
  cmd->add_option("--params", o->params, "params file for every scan's run");
  cmd->add_flag("--list", o->list, "print the tasks (number, scan) and stop");
  cmd->add_option("--task", o->task, "run task K only (see --list): for another engine");
  cmd->add_option("--summarize", o->summarize, "write OUT's summary from its tasks' records");
  cmd->add_flag("--force", o->force, "run every scan again, finished or not");
  cmd->callback([o] {
    throw CLI::RuntimeError(exit_on_error(
        kBadInput, [&] { return run_batch(*o); }, "batch"));
  });
}

}  // namespace holo::cli
