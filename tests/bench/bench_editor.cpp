// Responsiveness of the editor (offscreen, 1280x800): the time from a slider
// change on the walls stage to the frame that shows the new walls, on a room
// of about 300 thousand triangles, and the longest the UI thread was blocked
// in one frame meanwhile (the pipeline runs on the worker thread).
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>

#include "app/editor_app.h"
#include "bench_rooms.h"
#include "render/offscreen_context.h"

namespace holo::bench {
namespace {

void BM_Editor_WallsSliderToFrame(benchmark::State& st) {
  auto ctx = view::create_offscreen_context(1280, 800);
  view::EditorApp app(1280, 800);
  app.open(room_file(size_t(st.range(0))));
  app.editor().apply(panels::action::SelectStage{"walls"});
  app.editor().worker().wait_idle();
  app.frame(1.0 / 60);
  double worst_frame = 0;
  bool flip = false;
  for (auto _ : st) {
    flip = !flip;
    const uint64_t gen = app.editor().worker().generation();  // before the edit: no race
    const auto t0 = std::chrono::steady_clock::now();
    app.editor().apply(panels::action::SetParam{"walls.distance", flip ? 0.032 : 0.03});
    // Frames go on while the worker runs; the walls show once it is done.
    while (app.editor().worker().busy() || app.editor().worker().generation() == gen) {
      const auto f0 = std::chrono::steady_clock::now();
      app.frame(1.0 / 60);
      worst_frame = std::max(
          worst_frame,
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - f0).count());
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
}

BENCHMARK(BM_Editor_WallsSliderToFrame)
    ->Unit(benchmark::kMillisecond)
    ->Arg(300000)
    ->UseManualTime()
    ->Iterations(5);

}  // namespace
}  // namespace holo::bench
