// The action layer: every edit the panels, the mouse, the keyboard and scripts
// make goes through Editor::apply, which records it for undo, autosaves the
// session and hands the new state to the pipeline worker.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "actions.h"
#include "edit_journal.h"
#include "editor_state.h"
#include "pipeline_worker.h"
#include "session.h"

namespace holo::panels {

// Decisions that name no object of p's finished objects stage, as
// "object-3 (keep)"; empty while the objects are not known.
std::vector<std::string> unmatched_decisions(const Pipeline& p,
                                             const std::map<std::string, Decision>& decisions);

class Editor {
 public:
  Editor();
  // Opens a scan: a new, unnamed session of it (the state reset). Throws
  // holo::Error if the file does not exist.
  void open_scan(const std::string& path);
  // Applies an edit; throws holo::Error for an unknown parameter, stage or value.
  void apply(const Action& a);
  bool undo();
  bool redo();
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }

  // Sessions (*.holorecon.json). A session is one scan: save_session names
  // it (Save As), open_session returns warnings (a scan that changed on disk:
  // its decisions are not applied). Paths are made absolute.
  void save_session(const std::string& path);
  std::vector<std::string> open_session(const std::string& path);
  const std::string& session_path() const { return session_path_; }
  const std::string& scan_hash() const { return scan_hash_; }  // file_hash of the open scan
  // Edits since the session was opened or saved (a view change is none).
  bool unsaved() const { return !same_model(state_, saved_); }

  // Every edit is written at once to the autosave: beside a named session
  // (NAME.autosave), else per scan, keyed by its content hash, in the state
  // directory: another scan never overwrites it. Its outline edits lie in a
  // journal beside it (AUTOSAVE.edits, a line each), so an edit costs the
  // same after 10 000 as after 10. Nothing is written when nothing the
  // session holds changed. After a crash, the next
  // open of the same scan offers it back (recovery_path), and recover() takes
  // it as unsaved edits. Saving removes the scan's autosave, so does
  // discard_recovery().
  std::string autosave_path() const;
  std::string recovery_path() const;  // "" when there is nothing to recover
  std::vector<std::string> recover();
  void discard_recovery();

  // Decisions that name no object of the current run (a session's object
  // that is gone), as "object-3 (keep)"; empty while objects are not known.
  std::vector<std::string> unmatched_decisions();

  const EditorState& state() const { return state_; }
  PipelineWorker& worker() { return worker_; }
  const PipelineWorker& worker() const { return worker_; }

 private:
  void commit(EditorState next);
  bool step(std::vector<EditorState>& from, std::vector<EditorState>& to);
  void autosave();
  void remove_autosave(const std::string& path);  // and its journal
  // What the worker's last run found, if it is of the open scan (sessions save it).
  FoundIds found_ids() const;
  std::string scan_autosave_path() const;
  EditorState state_, saved_;
  EditorState autosaved_;       // what the autosave holds (or the state opened)
  size_t autosaved_edits_ = 0;  // the journal lines it counts
  EditJournal journal_;
  std::string scan_hash_;
  std::vector<EditorState> undo_, redo_;
  std::string dragging_;  // parameter whose slider is being dragged
  bool coalescing_ = false;
  std::string session_path_;
  PipelineWorker worker_;
};

}  // namespace holo::panels
