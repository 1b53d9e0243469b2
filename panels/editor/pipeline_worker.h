// Runs the pipeline on a background thread so the UI never waits for it. The
// UI posts the state it wants; the worker cancels the stage in flight (between
// steps) if the new state makes it stale, else stops before the next stage,
// applies the new state and runs the stale stages up to the selected one,
// one stage at a time, so each finished stage shows at once.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "editor_state.h"
#include "pipeline.h"

namespace holo::panels {

struct StageStatus {
  enum class State { kStale, kRunning, kDone, kFailed } state = State::kStale;
  double time_ms = 0, progress = 0;
  std::string message;  // the error, for kFailed
};

// The last run that went through (not cancelled by a newer state): how long
// after its state was posted it was ready, and how much of that it computed.
struct RunSummary {
  uint64_t run = 0;       // counts runs that went through; 0: none yet
  int last_stage = -1;    // the stage it ran up to
  double ready_ms = 0;    // from the post of its state to its end
  double compute_ms = 0;  // its stages' own time
  int stages_run = 0;     // stages it ran (0: all were up to date)
};

// The first stage that going from state a to b makes stale (the stage count
// when none: a view change), as the pipeline's own invalidation decides it.
int first_changed_stage(const EditorState& a, const EditorState& b);

class PipelineWorker {
 public:
  PipelineWorker();
  ~PipelineWorker();

  // Hands over the wanted state; cancels the stage in flight if the state
  // makes it stale.
  void post(const EditorState& s);
  // Blocks until every posted state has been applied and run (scripts, tests).
  void wait_idle();
  bool busy() const { return busy_; }
  // Bumped whenever a stage finishes: the viewport rebuilds its scene then.
  uint64_t generation() const { return generation_; }

  // Called on the worker thread when a stage ends and when a run ends: a
  // window posts itself an empty event, so it draws the news at once and
  // need not redraw in a loop to find out.
  void set_notify(std::function<void()> fn);

  std::vector<StageStatus> status() const;
  // The same, with the scan they are of (read together: just after an open
  // they are still the previous scan's).
  std::vector<StageStatus> status(std::string& scan) const;
  RunSummary last_run() const;
  // The walls and objects the last run found (kept from the walls and objects
  // stages as each ends), without waiting for a run in flight.
  FoundIds found_ids() const;
  // Calls fn with the pipeline if it is not being run right now; false if busy.
  bool try_with(const std::function<void(const Pipeline&)>& fn);
  // Asks for the pipeline between two stages of the run in flight: the worker
  // waits a moment (kTurnWait) after the next stage for a try_with to take it.
  // For the first picture of a scan (the import, while the rest runs), which
  // a try_with between stages would otherwise almost never catch.
  void want_turn();
  static constexpr std::chrono::milliseconds kTurnWait{100};
  // Waits for the pipeline (never from the UI thread while a run is long).
  void with(const std::function<void(const Pipeline&)>& fn);
  // The longest the pipeline lock was held by one stage since the last reset,
  // ms (responsiveness; the open's import would otherwise hide every edit's).
  double longest_stage_ms() const { return longest_ms_; }
  void reset_longest_stage_ms() { longest_ms_ = 0; }

 private:
  void loop();
  void apply(const EditorState& s);
  void refresh_status();  // from the pipeline, after the state was applied
  // Runs stage i if stale; false when it was cancelled or failed (stop there).
  bool run_stage(int i, double& compute_ms);
  void set_status(int stage, StageStatus s);
  void keep_found_ids(int stage);  // with the pipeline held, after stage ran
  void notify();
  void give_turn();  // after a stage, if the UI wants the pipeline
  Pipeline pipeline_;
  std::mutex pipeline_mutex_;
  mutable std::mutex m_;
  std::condition_variable cv_, idle_cv_;
  EditorState wanted_;
  EditorState running_;     // the state of the run in flight (under m_)
  int running_stage_ = -1;  // the stage it is computing, -1 between stages (under m_)
  uint64_t posted_ = 0, done_ = 0;
  std::atomic<bool> cancel_{false}, quit_{false}, busy_{false};
  std::atomic<bool> newer_{false};  // a state was posted since the run in flight took its own
  std::atomic<uint64_t> generation_{0};
  std::vector<StageStatus> status_;
  std::string scan_applied_;
  std::string status_scan_;  // the scan status_ is of (under m_)
  std::atomic<double> longest_ms_{0};
  // want_turn's handshake: its own mutex, as try_with holds the pipeline's
  // (refresh_status takes m_ then the pipeline's: m_ here could deadlock).
  std::atomic<bool> turn_wanted_{false};
  std::mutex turn_m_;
  std::condition_variable turn_cv_;
  std::function<void()> notify_;                     // guarded by m_
  std::chrono::steady_clock::time_point posted_at_;  // of wanted_, guarded by m_
  RunSummary last_run_;                              // guarded by m_
  FoundIds found_;                                   // guarded by m_
  std::thread thread_;
};

}  // namespace holo::panels
