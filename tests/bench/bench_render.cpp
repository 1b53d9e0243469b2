// The renderer offscreen (OSMesa, llvmpipe) at 1280x720: a frame of a scan mesh
// of about 100 thousand and 1 million triangles, the upload of that mesh, the
// read-back of a frame and the id (picking) pass.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "render/gl_api.h"
#include "render/offscreen_context.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "synth/synth_room.h"

namespace holo::bench {
namespace {

constexpr int kW = 1280, kH = 720;

struct Gl {
  std::unique_ptr<view::OffscreenContext> ctx = view::create_offscreen_context(kW, kH);
  std::unique_ptr<view::Renderer> renderer = std::make_unique<view::Renderer>();
};
Gl& gl() {
  static Gl g;
  return g;
}

const view::Scene& mesh_scene(size_t triangles) {
  static std::map<size_t, view::Scene> cache;
  auto& s = cache[triangles];
  if (s.items.empty()) {
    SynthOptions o;
    o.layout = "l-shape";
    o.target_triangles = triangles;
    const Mesh m = synth_room(o).mesh;
    view::DrawItem it;
    it.key = "scan";
    it.segment = "scan";
    it.positions = m.vertices;
    it.normals.assign(m.vertices.size(), Vec3::UnitY());
    it.colors.assign(m.vertices.size(), {190, 190, 190, 255});
    for (const Tri& t : m.triangles) it.indices.insert(it.indices.end(), t.begin(), t.end());
    view::stamp(it);
    for (const Vec3& v : it.positions) s.bounds.extend(v);
    s.ids = {"scan"};
    s.items.push_back(std::move(it));
  }
  return s;
}

void setup(benchmark::State& st) {
  gl().ctx->make_current();
  const view::Scene& s = mesh_scene(size_t(st.range(0)));
  gl().renderer->set_scene(s);
  gl().renderer->set_view(view::framed_view(s, view::Camera::Preset::kIso, kW, kH));
  st.counters["triangles"] = double(s.items[0].indices.size() / 3);
}

void BM_Render_Frame(benchmark::State& st) {
  setup(st);
  for (auto _ : st) {
    gl().renderer->draw(true);
    gl::glFinish();
  }
}

void BM_Render_FrameAndReadBack(benchmark::State& st) {
  setup(st);
  for (auto _ : st) benchmark::DoNotOptimize(gl().renderer->render_image());
}

void BM_Render_IdPass(benchmark::State& st) {
  setup(st);
  for (auto _ : st) benchmark::DoNotOptimize(gl().renderer->render_ids());
}

void BM_Render_Upload(benchmark::State& st) {
  gl().ctx->make_current();
  view::Scene s = mesh_scene(size_t(st.range(0)));
  for (auto _ : st) {
    s.items[0].version += 1;  // forces the upload, content unchanged
    gl().renderer->set_scene(s);
    gl::glFinish();
  }
}

#define SIZES Unit(benchmark::kMillisecond)->Arg(100000)->Arg(1000000)->UseRealTime()
BENCHMARK(BM_Render_Frame)->SIZES;
BENCHMARK(BM_Render_FrameAndReadBack)->SIZES;
BENCHMARK(BM_Render_IdPass)->SIZES;
BENCHMARK(BM_Render_Upload)->SIZES;

}  // namespace
}  // namespace holo::bench
