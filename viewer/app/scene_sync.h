// The picture follows the pipeline and the editor's state: which run, state
// and stage the scene on screen shows, when it lags them, when the old
// picture is kept while the worker reruns, and when the UI asks the worker
// for a turn. It never waits for the pipeline (only try_with).
#pragma once

#include <chrono>
#include <optional>

#include "editor/editor.h"
#include "panel_model.h"
#include "scene/scene.h"

namespace holo::view {

class SceneSync {
 public:
  // The picture lags the pipeline or the state (a stage finished, or an edit
  // came, since it was last built).
  bool stale(panels::Editor& e) const;
  // The picture is to be built again (a new view, an overlay changed).
  void invalidate() { ready_ = false; }
  // A new file: nothing of the last one is shown.
  void forget() { ready_ = false, shown_stage_ = -1; }
  bool ready() const { return ready_; }

  // What one look at the pipeline gave: nothing new (busy mid-stage, or the
  // picture on screen kept), an empty view (nothing run yet, or the import
  // failed) or a scene to show. `model` is rebuilt with the last two.
  struct Update {
    enum class Kind { kNothing, kEmpty, kScene } kind = Kind::kNothing;
    Scene scene;
  };
  // `plan`: the plan view is on (no grid: it would lie askew).
  Update rebuild(panels::Editor& e, bool plan, panels::PanelModel& model);
  // The update is on screen.
  void shown() { ready_ = true; }

 private:
  bool keep_picture(panels::Editor& e, int can_show, int selected);
  uint64_t seen_generation_ = ~0ull;
  panels::EditorState seen_state_;
  bool ready_ = false;
  // The stage the picture shows (-1: none), and since when it has been kept
  // while the worker reruns the stages up to it.
  int shown_stage_ = -1;
  std::optional<std::chrono::steady_clock::time_point> kept_since_;
  // Since when the view has had nothing of the scan while its run goes on.
  std::optional<std::chrono::steady_clock::time_point> empty_since_;
};

}  // namespace holo::view
