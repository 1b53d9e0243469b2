#include "scene_sync.h"

#include <algorithm>

#include "scene/scene_builder.h"

namespace holo::view {
namespace {

// How long a run may leave the view empty before the UI asks for a turn.
constexpr std::chrono::milliseconds kTurnAfter{250};
// How long a rerun keeps the picture of the stage on screen.
constexpr std::chrono::milliseconds kKeepFor{500};

SceneOptions scene_options(const panels::EditorState& s, int stage, bool plan) {
  SceneOptions so;
  so.stage = Pipeline::stage_id(stage);
  so.hidden = s.hidden;
  so.flat = s.flat;
  so.wireframe = s.wireframe;
  so.point_size = s.point_size;
  so.colour = s.colour;
  so.grid = !plan;  // the plan has its scale bar; the scan frame's grid would lie askew
  return so;
}

}  // namespace

bool SceneSync::stale(panels::Editor& e) const {
  return !ready_ || seen_generation_ != e.worker().generation() || !(seen_state_ == e.state());
}

SceneSync::Update SceneSync::rebuild(panels::Editor& e, bool plan, panels::PanelModel& model) {
  const panels::EditorState& s = e.state();
  Update u;
  // Only when the pipeline is not mid-stage: the UI never waits for it.
  const bool got = e.worker().try_with([&](const Pipeline& p) {
    // The latest stage done up to the selected one (-1: none).
    const int stage = std::min(s.stage, p.valid_count() - 1);
    // The picture and the panels stay as they are (stale: looked at again next frame).
    if (stage >= 0 && keep_picture(e, stage, s.stage)) return;
    // What this picture shows (taken first: a stage ending now is news for the next frame).
    seen_generation_ = e.worker().generation();
    seen_state_ = s;
    std::string status_scan;
    model = panels::build_panel_model(p, e.worker().status(status_scan));
    model.stages_scan = status_scan;
    model.unmatched = panels::unmatched_decisions(p, s.decisions);
    if (p.valid_count() == 0) {
      // Nothing run yet, or the import failed: no model of an earlier scan
      // stays on screen under this one's name.
      u.kind = Update::Kind::kEmpty;
      shown_stage_ = -1;
      return;
    }
    shown_stage_ = stage;
    u.kind = Update::Kind::kScene;
    u.scene = build_scene(p, scene_options(s, stage, plan));
  });
  // Nothing of this scan on screen yet while its run goes on: the worker
  // hands over the pipeline after its next stage (the import shows, not an
  // empty view until the final model). Not in a run's first quarter second:
  // a short open shows its final model as soon without it (a turn costs the
  // run the time the picture takes to build: 60 ms at 300k triangles).
  const auto now = std::chrono::steady_clock::now();
  if (shown_stage_ >= 0 || !e.worker().busy())
    empty_since_.reset();
  else if (!empty_since_)
    empty_since_ = now;
  if (!got && empty_since_ && now - *empty_since_ > kTurnAfter) e.worker().want_turn();
  if (!e.worker().busy()) model.stages = e.worker().status(model.stages_scan);
  return u;
}

// While the worker reruns the stages up to the one on screen (a slider
// moved), that stage's picture stays, older but whole, instead of stepping
// through the earlier stages' pictures: each would be built and uploaded in
// vain, holding the pipeline from the worker, and the view would flicker. A
// rerun longer than half a second shows what is done meanwhile.
bool SceneSync::keep_picture(panels::Editor& e, int can_show, int selected) {
  if (can_show >= selected || shown_stage_ != selected || !ready_ || !e.worker().busy()) {
    kept_since_.reset();
    return false;
  }
  const auto now = std::chrono::steady_clock::now();
  if (!kept_since_) kept_since_ = now;
  return now - *kept_since_ < kKeepFor;
}

}  // namespace holo::view
