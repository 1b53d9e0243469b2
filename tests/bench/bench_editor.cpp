// Responsiveness of the editor (offscreen, 1280x800): the time from a slider
// change of the walls stage to the frame that shows its result, on a room of
// about 300 thousand triangles, with the walls stage on screen (walls only
// rerun) and with the final model on screen (walls through final rerun), and
// the longest the UI thread was blocked in one frame meanwhile (the pipeline
// runs on the worker thread). And a burst of outline edits (a script's):
// per-edit cost and peak memory at 1 000 and 10 000 edits.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "app/editor_app.h"
#include "bench_rooms.h"
#include "render/offscreen_context.h"
#include "stages/layout_stage.h"
#include "stages/scan_frame_json.h"

namespace holo::bench {
namespace {

// The room of `triangles` open on `stage`, every stage up to it done and drawn once.
void open_on(view::EditorApp& app, size_t triangles, const std::string& stage = "walls") {
  app.open(room_file(triangles));
  app.editor().apply(panels::action::SelectStage{stage});
  app.editor().worker().wait_idle();
  app.frame(1.0 / 60);
}

void slider_to_frame(benchmark::State& st, const std::string& stage) {
  // Declared before the app: the worker, which calls the notify below, ends first.
  std::mutex m;
  std::condition_variable cv;
  bool news = false;
  auto ctx = view::create_offscreen_context(1280, 800);
  view::EditorApp app(1280, 800);
  open_on(app, size_t(st.range(0)), stage);
  app.editor().worker().reset_longest_stage_ms();  // the edits' stages, not the open's import
  app.editor().worker().set_notify([&] {
    {
      std::lock_guard<std::mutex> l(m);
      news = true;
    }
    cv.notify_all();
  });
  double worst_frame = 0;
  bool flip = false;
  for (auto _ : st) {
    flip = !flip;
    const uint64_t gen = app.editor().worker().generation();  // before the edit: no race
    const auto t0 = std::chrono::steady_clock::now();
    app.editor().apply(panels::action::SetParam{"walls.distance", flip ? 0.032 : 0.03});
    // Frames go on while the worker runs as the window's event loop draws
    // them: 20 a second for the progress bars, and at once when the worker
    // says a stage ended; the result shows once it is done.
    while (app.editor().worker().busy() || app.editor().worker().generation() == gen) {
      const auto f0 = std::chrono::steady_clock::now();
      app.frame(1.0 / 60);
      worst_frame = std::max(
          worst_frame,
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - f0).count());
      std::unique_lock<std::mutex> l(m);
      cv.wait_for(l, std::chrono::milliseconds(50), [&] { return news; });
      news = false;
      if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(20)) {
        st.SkipWithError("the walls never showed");
        return;
      }
    }
    app.frame(1.0 / 60);  // the frame with the new walls
    st.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  st.counters["longest_ui_frame_ms"] = worst_frame;
  st.counters["longest_stage_ms"] = app.editor().worker().longest_stage_ms();
  // What the last edit's stages took on the worker: the rest is waiting and drawing.
  double stages_ms = 0;
  const auto status = app.editor().worker().status();
  for (int i = Pipeline::stage_index("walls"); i <= Pipeline::stage_index(stage); ++i)
    stages_ms += status[size_t(i)].time_ms;
  st.counters["stages_ms"] = stages_ms;
}

void BM_Editor_WallsSliderToFrame(benchmark::State& st) {
  slider_to_frame(st, "walls");
}

// What the "walls through final" means: the model on screen.
void BM_Editor_WallsSliderToFinalFrame(benchmark::State& st) {
  slider_to_frame(st, "final");
}

// A newer value while an 8 s walls run is in flight (RANSAC at 20000
// iterations): the time until the newer value's walls are on screen, that is
// the cancel latency plus the newer run's own compute time.
void BM_Editor_CancelLongWallsRun(benchmark::State& st) {
  auto ctx = view::create_offscreen_context(1280, 800);
  view::EditorApp app(1280, 800);
  open_on(app, size_t(st.range(0)));
  for (auto _ : st) {
    app.editor().apply(panels::action::SetParam{"walls.iterations", 20000.0});
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the long run is under way
    const auto t0 = std::chrono::steady_clock::now();
    app.editor().apply(panels::action::SetParam{"walls.iterations", 300.0});
    app.editor().worker().wait_idle();
    app.frame(1.0 / 60);  // the frame with the newer walls
    st.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
}

// A script's burst of st.range(0) outline edits on the room of 300 thousand
// triangles with the final model on screen: each moves the outline's first
// wall 5 cm out or back in (so the room stays a room), then the run that
// applies them all. Per edit: the undo step, the autosave and the worker's
// runs meanwhile. Linear means per_edit_us about equal at 1 000 and 10 000
// (each edit once wrote the whole session: 10 000 took minutes).
void BM_Editor_LayoutEditBurst(benchmark::State& st) {
  const size_t n = size_t(st.range(0));
  const std::filesystem::path state =
      std::filesystem::temp_directory_path() / "holorecon-bench-state";
  setenv("XDG_STATE_HOME", state.c_str(), 1);  // the autosaves: not the user's
  auto ctx = view::create_offscreen_context(1280, 800);
  for (auto _ : st) {
    view::EditorApp app(1280, 800);  // manual time: the open is not timed
    open_on(app, 300000, "final");
    Eigen::Vector2d wall{0, 0};  // the middle of the outline's first wall, scan frame x z
    app.editor().worker().with([&](const Pipeline& p) {
      const auto& poly = p.get<LayoutOut>().polygon;
      const Vec3d m = floor_point_in_scan(p, (poly[0] + poly[1]) / 2);
      wall = {m.x(), m.z()};
    });
    const auto t0 = std::chrono::steady_clock::now();
    for (size_t i = 0; i < n; ++i) {
      LayoutEdit e;
      e.op = LayoutEdit::Op::kMoveWall;
      e.at = wall;
      e.by = i % 2 ? -0.05 : 0.05;
      app.editor().apply(panels::action::AddLayoutEdit{e});
    }
    app.editor().worker().wait_idle();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    st.SetIterationTime(s);
    st.counters["per_edit_us"] = s / double(n) * 1e6;
    std::string why = "no layout";
    app.editor().worker().with([&](const Pipeline& p) {
      if (const LayoutOut* o = p.find<LayoutOut>()) {
        why = o->edit_results.size() == n ? "" : "not every edit was made";
        for (const auto& r : o->edit_results)
          if (!r.empty()) why = r;
      }
    });
    if (!why.empty()) st.SkipWithError(why.c_str());
  }
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  st.counters["peak_rss_mb"] = double(ru.ru_maxrss) / 1024;
  std::filesystem::remove_all(state);
}

BENCHMARK(BM_Editor_LayoutEditBurst)
    ->Unit(benchmark::kMillisecond)
    ->Arg(1000)
    ->Arg(10000)
    ->UseManualTime()
    ->Iterations(3);

BENCHMARK(BM_Editor_CancelLongWallsRun)
    ->Unit(benchmark::kMillisecond)
    ->Arg(300000)
    ->UseManualTime()
    ->Iterations(3);

BENCHMARK(BM_Editor_WallsSliderToFrame)
    ->Unit(benchmark::kMillisecond)
    ->Arg(300000)
    ->UseManualTime()
    ->Iterations(5);

BENCHMARK(BM_Editor_WallsSliderToFinalFrame)
    ->Unit(benchmark::kMillisecond)
    ->Arg(300000)
    ->UseManualTime()
    ->Iterations(5);

}  // namespace
}  // namespace holo::bench
