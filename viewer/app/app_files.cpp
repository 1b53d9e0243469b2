#include "app_files.h"

#include "editor/known_sessions.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "editor/script_writes.h"
#include "editor/session.h"
#include "editor/state_dir.h"
#include "export/pipeline_exports.h"
#include "io/atomic_file.h"
#include "io/output_guard.h"

namespace holo::view {
namespace {
std::filesystem::path recent_file() {
  return panels::state_dir() / "recent.txt";
}
}  // namespace

AppFiles::AppFiles(panels::Editor& e, panels::PanelState& flags, std::function<void()> opened)
    : editor_(e), flags_(flags), opened_(std::move(opened)) {
  std::ifstream in(recent_file());
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) flags_.recent.push_back(line);
}

namespace {

// The session saved beside a scan (SCAN_STEM.holorecon.json naming this very
// scan), or "" when there is none or it cannot be read.
std::string session_beside(const std::string& scan) {
  const std::filesystem::path p(scan);
  const std::string beside = (p.parent_path() / p.stem()).string() + ".holorecon.json";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(beside, ec)) return "";
  try {
    std::vector<std::string> ignored;
    return same_file(panels::parse_session(beside, ignored).scan_path, scan) ? beside : "";
  } catch (const std::exception&) {
    return "";  // a damaged session is not opened in the scan's place
  }
}

}  // namespace

void AppFiles::open(const std::string& path) {
  flags_.offered_session.clear();
  if (path.ends_with(".holorecon.json")) {
    const auto warnings = editor_.open_session(path);
    flags_.message = !warnings.empty() ? warnings[0] : "opened " + editor_.session_path();
    // A crash of this session left edits in its autosave: offered back.
    flags_.recovery = editor_.recovery_path();
  } else {
    editor_.open_scan(path);
    flags_.message.clear();  // an earlier file's news is not this one's
    flags_.recovery = editor_.recovery_path();
    // A session of this scan (beside it, else the last saved for its bytes)
    // is offered first: the work saved on it is not hidden behind a blank
    // session that Ctrl+S would write over.
    std::string found = session_beside(path);
    if (found.empty()) found = panels::remembered_session(editor_.scan_hash(), path);
    if (!found.empty()) {
      flags_.offered_session = found;
      flags_.message = "a session of this scan is saved: " + found + ": open it?";
    }
  }
  sync_session_field();
  flags_.pending.clear();
  // Into Recent once the scan has been read (a file that fails to import
  // stays out: see note_import).
  recent_candidate_ = path;
  opened_();
}

std::string AppFiles::title() const {
  const std::string& session = editor_.session_path();
  const std::string& scan = editor_.state().scan_path;
  std::string name = !session.empty() ? std::filesystem::path(session).filename().string()
                     : !scan.empty()
                         ? std::filesystem::path(scan).filename().string() + " (unsaved session)"
                         : "";
  std::string t = "holorecon";
  if (!name.empty()) t += " - " + name;
  if (editor_.unsaved()) t += " *";
  return t;
}

// The status line says what the dialog asks (and the log has it: scripts
// and tests wait for it).
void AppFiles::request_quit() {
  if (editor_.unsaved()) {
    flags_.pending = "quit";
    flags_.message = "unsaved edits: save them before quitting?";
  } else {
    quit_ = true;
  }
}

void AppFiles::request_open(const std::string& path) {
  if (editor_.unsaved()) {
    flags_.pending = path;
    flags_.message = "unsaved edits: save them before opening " + path + "?";
  } else {
    open(path);
  }
}

// What the session dialogs answered.
void AppFiles::answer_dialogs(const panels::UiRequests& r) {
  if (r.offered == panels::UiRequests::kYes) {
    const std::string session = flags_.offered_session;
    open(session);
    flags_.message = "opened the session of this scan: " + editor_.session_path();
    return;
  }
  if (r.offered == panels::UiRequests::kNo) {
    flags_.message = "the scan alone: saving asks before replacing " + flags_.offered_session;
    flags_.offered_session.clear();
    return;
  }
  if (r.recover == panels::UiRequests::kYes) {
    const auto warnings = editor_.recover();
    flags_.message = warnings.empty() ? "recovered the unsaved edits" : warnings[0];
  } else if (r.recover == panels::UiRequests::kNo) {
    editor_.discard_recovery();
  }
  if (r.unsaved == panels::UiRequests::kNone) return;
  const std::string next = flags_.pending;
  flags_.pending.clear();
  if (r.unsaved == panels::UiRequests::kCancel) return;
  if (r.unsaved == panels::UiRequests::kYes) save_session();
  if (r.unsaved == panels::UiRequests::kNo) editor_.discard_recovery();
  if (next == "quit")
    quit_ = true;
  else
    open(next);
}

// The Save field follows the open session, or names one beside a scan opened
// without: whichever way it was opened (panels, keys, scripts), Save never
// writes into another scan's session. A name typed there (Save As) stays
// until another file is opened.
void AppFiles::sync_session_field() {
  const std::string& scan = editor_.state().scan_path;
  const std::string& session = editor_.session_path();
  if (scan == field_scan_ && session == field_session_) return;
  field_scan_ = scan;
  field_session_ = session;
  if (!session.empty()) {
    flags_.session_path = session;
  } else if (!scan.empty()) {
    const std::filesystem::path p(scan);
    flags_.session_path = (p.parent_path() / p.stem()).string() + ".holorecon.json";
  }
}

void AppFiles::remember_recent(const std::string& path) {
  // Recent files: newest first, eight at most, kept between sessions.
  const std::string abs = std::filesystem::absolute(path).lexically_normal().string();
  flags_.recent.erase(std::remove(flags_.recent.begin(), flags_.recent.end(), abs),
                      flags_.recent.end());
  flags_.recent.insert(flags_.recent.begin(), abs);
  if (flags_.recent.size() > 8) flags_.recent.resize(8);
  try {
    std::string text;
    for (const auto& r : flags_.recent) text += r + "\n";
    std::filesystem::create_directories(recent_file().parent_path());
    write_file_atomic(recent_file().string(), text);
  } catch (const std::exception&) {
    // Not being able to remember recent files must not stop opening one.
  }
}

// The open scan's import, once it ended: a good one goes into Recent.
void AppFiles::note_import(const std::vector<panels::StageStatus>& stages,
                           const std::string& scan) {
  if (recent_candidate_.empty() || stages.empty() || scan != editor_.state().scan_path) return;
  if (stages[0].state == panels::StageStatus::State::kDone) {
    remember_recent(recent_candidate_);
    recent_candidate_.clear();
  } else if (stages[0].state == panels::StageStatus::State::kFailed) {
    // The view is empty (rebuild_scene); the status line says why.
    flags_.message = "could not open " + editor_.state().scan_path + ": " + stages[0].message;
    recent_candidate_.clear();
  }
}

void AppFiles::export_model(const std::string& path) {
  // Only when the pipeline is not mid-stage: the UI never waits for it.
  const bool idle = editor_.worker().try_with([&](const Pipeline& p) { export_pipeline(p, path); });
  flags_.message = idle ? "exported " + path : "export: the pipeline is still running";
}

bool AppFiles::must_ask(const std::string& what, const std::string& path) {
  std::error_code ec;
  const bool there =
      std::filesystem::symlink_status(path, ec).type() != std::filesystem::file_type::not_found;
  if (there && !ec && !panels::editor_wrote(path) &&
      !(what == "save" && same_file(path, editor_.session_path()))) {
    flags_.replace_what = what;
    flags_.replace_path = path;
    flags_.message = path + " is there already: Replace it, or Escape to keep it";
    return true;
  }
  panels::note_script_write(path);
  return false;
}

void AppFiles::request_save() {
  if (!must_ask("save", flags_.session_path)) save_session();
}

std::string AppFiles::beside_session(const std::string& path) const {
  const std::filesystem::path p(path);
  if (p.is_absolute() || path.empty()) return path;
  const std::string& anchor =
      editor_.session_path().empty() ? editor_.state().scan_path : editor_.session_path();
  if (anchor.empty()) return path;
  return (std::filesystem::path(anchor).parent_path() / p).lexically_normal().string();
}

void AppFiles::request_export(const std::string& path) {
  check_export_path(path, {editor_.state().scan_path, editor_.session_path()});
  if (!must_ask("export", path)) export_model(path);
}

// Where the Save field says: the open session's file, or the one beside the scan.
void AppFiles::save_session() {
  if (before_save_) before_save_();
  editor_.save_session(flags_.session_path);
  flags_.session_path = editor_.session_path();
  flags_.message = "saved " + editor_.session_path();
}

}  // namespace holo::view
