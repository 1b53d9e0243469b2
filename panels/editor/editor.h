// The action layer: every edit the panels, the mouse, the keyboard and scripts
// make goes through Editor::apply, which records it for undo, autosaves the
// session and hands the new state to the pipeline worker.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "editor_state.h"
#include "pipeline_worker.h"

namespace holo::panels {

struct Action {
  enum class Kind {
    kSetParam,       // id, number
    kResetParam,     // id
    kSelectStage,    // id (stage id)
    kSetHidden,      // id, flag (true: hide)
    kSolo,           // id ("" ends solo)
    kSetExcluded,    // id, flag (true: exclude from the shell)
    kSetDecision,    // id (object), text keep | discard
    kDecideAllKind,  // text keep | discard, kind (pillar | furniture | clutter)
    kSetView,        // text iso | top | front | side
    kSetCutaway,     // flag, number (height)
    kSetDisplay,  // id: shading (text flat | smooth), wireframe (flag), colour (text), point-size
                  // (number)
  };
  Kind kind = Kind::kSelectStage;
  std::string id, text, kind_filter;
  double number = 0;
  bool flag = false;
  std::vector<std::string>
      ids;                // kDecideAllKind: the objects of that kind (else asked of the pipeline)
  bool coalesce = false;  // kSetParam while a slider is dragged: one undo step per drag
};

inline Action act(Action::Kind k, std::string id = "", std::string text = "",
                  std::string kind_filter = "", double number = 0, bool flag = false) {
  Action a;
  a.kind = k;
  a.id = std::move(id);
  a.text = std::move(text);
  a.kind_filter = std::move(kind_filter);
  a.number = number;
  a.flag = flag;
  return a;
}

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
  // The objects found so far (id, kind), for bulk decisions.
  std::vector<std::pair<std::string, std::string>> objects();

 private:
  void commit(EditorState next);
  void autosave();
  EditorState state_;
  std::vector<EditorState> undo_, redo_;
  std::string dragging_;  // parameter whose slider is being dragged
  bool coalescing_ = false;
  std::string session_path_;
  PipelineWorker worker_;
};

}  // namespace holo::panels
