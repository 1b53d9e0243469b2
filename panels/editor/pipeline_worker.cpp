#include "pipeline_worker.h"

#include <algorithm>
#include <chrono>

#include "error.h"
#include "stages/objects_stage.h"
#include "stages/stage.h"
#include "stages/walls_stage.h"

namespace holo::panels {

int first_changed_stage(const EditorState& a, const EditorState& b) {
  if (a.scan_path != b.scan_path) return 0;
  int k = Pipeline::stage_count();
  for (const auto& d : b.params.decls())
    if (!same_value(a.params.get(d.id), b.params.get(d.id)))
      k = std::min(k, Pipeline::stage_index(d.stage()));
  auto reader = [&](bool changed, unsigned input) {
    if (changed) k = std::min(k, Pipeline::first_reader(input));
  };
  reader(a.excluded != b.excluded, kReadsExclusions);
  reader(a.decisions != b.decisions, kReadsDecisions);
  reader(a.objects != b.objects, kReadsObjectHints);
  reader(a.walls != b.walls, kReadsWallHints);
  reader(!(a.layout_edits == b.layout_edits), kReadsLayoutEdits);
  return k;
}

PipelineWorker::PipelineWorker() : status_(size_t(Pipeline::stage_count())) {
  thread_ = std::thread([this] { loop(); });
}

PipelineWorker::~PipelineWorker() {
  {
    std::lock_guard<std::mutex> l(m_);
    quit_ = true;
    cancel_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void PipelineWorker::post(const EditorState& s) {
  {
    std::lock_guard<std::mutex> l(m_);
    // A newer value cancels the stage in flight only if it makes that stage
    // stale: a layout edit while the scan is being cleaned lets the clean
    // finish (it restarted at every edit). The run stops before its next
    // stage either way and goes on with the newer state (run_stage).
    if (running_stage_ >= 0 && first_changed_stage(running_, s) <= running_stage_) cancel_ = true;
    wanted_ = s;
    posted_at_ = std::chrono::steady_clock::now();
    ++posted_;
    newer_ = true;
    busy_ = true;  // from now: the picture on screen is older than what was asked for
  }
  cv_.notify_all();
  { std::lock_guard<std::mutex> t(turn_m_); }  // a turn waited for ends now (lost-wakeup safe)
  turn_cv_.notify_all();
}

void PipelineWorker::wait_idle() {
  std::unique_lock<std::mutex> l(m_);
  idle_cv_.wait(l, [&] { return done_ == posted_; });
}

void PipelineWorker::set_notify(std::function<void()> fn) {
  std::lock_guard<std::mutex> l(m_);
  notify_ = std::move(fn);
}

void PipelineWorker::notify() {
  std::function<void()> fn;
  {
    std::lock_guard<std::mutex> l(m_);
    fn = notify_;
  }
  if (fn) fn();
}

RunSummary PipelineWorker::last_run() const {
  std::lock_guard<std::mutex> l(m_);
  return last_run_;
}

std::vector<StageStatus> PipelineWorker::status() const {
  std::lock_guard<std::mutex> l(m_);
  return status_;
}

std::vector<StageStatus> PipelineWorker::status(std::string& scan) const {
  std::lock_guard<std::mutex> l(m_);
  scan = status_scan_;
  return status_;
}

bool PipelineWorker::try_with(const std::function<void(const Pipeline&)>& fn) {
  std::unique_lock<std::mutex> l(pipeline_mutex_, std::try_to_lock);
  if (!l.owns_lock()) return false;
  if (turn_wanted_) {
    {
      std::lock_guard<std::mutex> t(turn_m_);
      turn_wanted_ = false;
    }
    turn_cv_.notify_all();
  }
  fn(pipeline_);
  return true;
}

void PipelineWorker::want_turn() {
  turn_wanted_ = true;
}

void PipelineWorker::give_turn() {
  std::unique_lock<std::mutex> t(turn_m_);
  turn_cv_.wait_for(t, kTurnWait, [&] { return !turn_wanted_ || newer_ || quit_; });
  turn_wanted_ = false;  // one turn per request: unanswered, the run goes on
}

void PipelineWorker::with(const std::function<void(const Pipeline&)>& fn) {
  std::lock_guard<std::mutex> l(pipeline_mutex_);
  fn(pipeline_);
}

void PipelineWorker::apply(const EditorState& s) {
  // Only what changed: set_params invalidates from the owning stage, nothing before.
  pipeline_.set_params(s.params);
  pipeline_.set_excluded(s.excluded);
  pipeline_.set_decisions(s.decisions);
  pipeline_.set_layout_edits(s.layout_edits.to_vector());
  if (s.scan_path != scan_applied_) {
    pipeline_.set_scan_path(s.scan_path);
    scan_applied_ = s.scan_path;
  }
  if (s.objects != pipeline_.inputs().object_hints) pipeline_.set_object_hints(s.objects);
  pipeline_.set_wall_hints(s.walls);
}

void PipelineWorker::refresh_status() {
  std::lock_guard<std::mutex> l(m_);
  std::lock_guard<std::mutex> pl(pipeline_mutex_);
  status_scan_ = scan_applied_;
  for (int i = 0; i < Pipeline::stage_count(); ++i) {
    if (pipeline_.done(i)) {
      status_[size_t(i)].state = StageStatus::State::kDone;
      status_[size_t(i)].time_ms = pipeline_.time_ms(i);
    } else {
      status_[size_t(i)] = {};
    }
  }
}

bool PipelineWorker::run_stage(int i, double& compute_ms) {
  std::unique_lock<std::mutex> pl(pipeline_mutex_);
  {
    std::lock_guard<std::mutex> l(m_);
    if (newer_) return false;  // a newer state waits: the loop takes it first
    if (pipeline_.done(i)) return true;
    running_stage_ = i;
    status_[size_t(i)] = {StageStatus::State::kRunning, 0, 0, ""};
  }
  const auto t0 = std::chrono::steady_clock::now();
  bool go_on = true;
  try {
    pipeline_.run_until(
        i,
        [&](int stage, double f) {
          std::lock_guard<std::mutex> l(m_);
          status_[size_t(stage)].progress = f;
        },
        &cancel_);
    set_status(i, {StageStatus::State::kDone, pipeline_.time_ms(i), 1, ""});
    keep_found_ids(i);
  } catch (const Cancelled&) {
    set_status(i, {});
    go_on = false;
  } catch (const std::exception& e) {
    set_status(i, {StageStatus::State::kFailed, 0, 0, e.what()});
    for (int k = i + 1; k < Pipeline::stage_count(); ++k) set_status(k, {});
    go_on = false;  // nothing after a failed stage can run
  }
  {
    std::lock_guard<std::mutex> l(m_);
    running_stage_ = -1;
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (ms > longest_ms_) longest_ms_ = ms;
  compute_ms += ms;
  pl.unlock();
  ++generation_;
  notify();
  if (go_on && turn_wanted_) give_turn();
  return go_on;
}

FoundIds PipelineWorker::found_ids() const {
  std::lock_guard<std::mutex> l(m_);
  return found_;
}

void PipelineWorker::keep_found_ids(int stage) {
  // run_until ran every stale stage up to `stage`: those two may be among them.
  if (stage < Pipeline::stage_index("walls")) return;
  FoundIds f;
  f.scan = scan_applied_;
  if (const WallsOut* w = pipeline_.find<WallsOut>()) f.walls = w->known;
  if (const ObjectsOut* o = pipeline_.find<ObjectsOut>(); o && pipeline_.done("objects"))
    for (const RoomObject& ob : o->objects)
      f.objects.push_back(object_in_scan_frame(pipeline_, ob));
  std::lock_guard<std::mutex> l(m_);
  if (f.objects.empty() && found_.scan == f.scan) f.objects = found_.objects;
  found_ = std::move(f);
}

void PipelineWorker::set_status(int stage, StageStatus s) {
  std::lock_guard<std::mutex> l(m_);
  status_[size_t(stage)] = std::move(s);
}

void PipelineWorker::loop() {
  for (;;) {
    EditorState want;
    uint64_t ticket = 0;
    std::chrono::steady_clock::time_point posted_at;
    {
      std::unique_lock<std::mutex> l(m_);
      cv_.wait(l, [&] { return quit_ || done_ < posted_; });
      if (quit_) return;
      want = running_ = wanted_;
      ticket = posted_;
      posted_at = posted_at_;
      cancel_ = false;
      newer_ = false;
      busy_ = true;
    }
    {
      std::lock_guard<std::mutex> pl(pipeline_mutex_);
      apply(want);
    }
    refresh_status();
    // One stage at a time, so each finished stage shows at once.
    double compute_ms = 0;
    int ran = 0, last = -1;
    if (!want.scan_path.empty())
      for (int i = 0; i <= want.stage && i < Pipeline::stage_count(); ++i) {
        const double before = compute_ms;
        const bool go_on = run_stage(i, compute_ms);
        if (compute_ms > before) ++ran;
        if (!go_on) break;
        last = i;
      }
    {
      std::lock_guard<std::mutex> l(m_);
      if (done_ < ticket) done_ = ticket;
      busy_ = done_ < posted_;
      // Gone through: nothing newer was posted meanwhile (that cancels it).
      if (posted_ == ticket && !want.scan_path.empty()) {
        const auto now = std::chrono::steady_clock::now();
        last_run_ = {last_run_.run + 1, last,
                     std::chrono::duration<double, std::milli>(now - posted_at).count(), compute_ms,
                     ran};
      }
    }
    idle_cv_.notify_all();
    notify();
  }
}

}  // namespace holo::panels
