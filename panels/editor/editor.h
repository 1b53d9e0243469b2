// The action layer: every edit the panels, the mouse, the keyboard and scripts
// make goes through Editor::apply, which records it for undo, autosaves the
// session and hands the new state to the pipeline worker.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "actions.h"
#include "editor_state.h"
#include "pipeline_worker.h"

namespace holo::panels {

class Editor {
 public:
  Editor();
  // Opens a scan; resets the state. Throws holo::Error if the file does not exist.
  void open_scan(const std::string& path);
  // Applies an edit; throws holo::Error for an unknown parameter, stage or value.
  void apply(const Action& a);
  bool undo();
  bool redo();
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }

  // Sessions (*.holorecon.json). open_session returns warnings (a scan that
  // changed on disk: its decisions are not applied).
  void save_session(const std::string& path);
  std::vector<std::string> open_session(const std::string& path);
  const std::string& session_path() const { return session_path_; }
  std::string autosave_path() const;

  const EditorState& state() const { return state_; }
  PipelineWorker& worker() { return worker_; }

 private:
  void commit(EditorState next);
  bool step(std::vector<EditorState>& from, std::vector<EditorState>& to);
  void autosave();
  EditorState state_;
  std::vector<EditorState> undo_, redo_;
  std::string dragging_;  // parameter whose slider is being dragged
  bool coalescing_ = false;
  std::string session_path_;
  PipelineWorker worker_;
};

}  // namespace holo::panels
