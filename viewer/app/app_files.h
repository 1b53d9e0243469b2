// The editor's files: opening scans and sessions (asking first about unsaved
// edits, offering a crashed session's autosave back), Recent, where Save
// writes, export, quitting and the window's title. No GL.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "editor/editor.h"
#include "editor_panels.h"

namespace holo::view {

class AppFiles {
 public:
  // `opened` is called after each open, whatever asked for it (a dialog's
  // answer too): the view forgets the last file's picture and tools.
  AppFiles(panels::Editor& e, panels::PanelState& flags, std::function<void()> opened);
  // Called just before a session is written: the view puts its camera into
  // the state, so the session reopens as it was left.
  void set_before_save(std::function<void()> fn) { before_save_ = std::move(fn); }

  // Opens a scan (offering back a crashed session's autosave) or, for a
  // *.holorecon.json, a session. Throws holo::Error; a failed open is not
  // added to Recent.
  void open(const std::string& path);
  // Opens now, or asks first when there are unsaved edits.
  void request_open(const std::string& path);
  // Quits now, or asks first when there are unsaved edits.
  void request_quit();
  bool quit_requested() const { return quit_; }
  // What the session dialogs answered.
  void answer_dialogs(const panels::UiRequests& r);
  // Where the Save field says: the open session's file, or the one beside the scan.
  void save_session();
  void export_model(const std::string& path);
  // The same, asking first (PanelState::replace_what) when the file is there
  // already and is neither the open session nor one this editor wrote; an
  // export onto the scan or the session is refused.
  void request_save();
  void request_export(const std::string& path);
  // A file field's path as written to: a relative one lies beside the open
  // session, else beside the scan (as Save's does), not wherever the editor
  // was started.
  std::string beside_session(const std::string& path) const;
  // Whether a write to `path` must ask first; else notes that it will be ours.
  bool must_ask(const std::string& what, const std::string& path);
  // Keeps the Save field on the open session (each frame).
  void sync_session_field();
  // The open scan's import, once it ended: a good one goes into Recent.
  // `scan`: the scan the statuses are of; another's (the last scan's, in the
  // first frames after an open) say nothing about this one.
  void note_import(const std::vector<panels::StageStatus>& stages, const std::string& scan);
  // "holorecon - NAME" and a '*' while there are unsaved edits.
  std::string title() const;

 private:
  void remember_recent(const std::string& path);
  panels::Editor& editor_;
  panels::PanelState& flags_;
  std::function<void()> opened_;
  std::function<void()> before_save_;
  std::string field_scan_, field_session_;  // what the Save field was set from
  std::string recent_candidate_;            // opened, not yet known to import
  bool quit_ = false;
};

}  // namespace holo::view
