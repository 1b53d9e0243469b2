// One call from a pipeline to a PNG: build the stage's scene, frame it, render
// it offscreen. Used by `holorecon snapshot`, `run --snapshots` and the tests.
#pragma once

#include <memory>
#include <string>

#include "camera.h"
#include "offscreen_context.h"
#include "renderer.h"
#include "scene/scene_builder.h"

namespace holo::view {

struct SnapshotOptions {
  SceneOptions scene;
  Camera::Preset view = Camera::Preset::kIso;
  int width = 960, height = 540;
  bool cutaway = false;
  float cutaway_height = 0;  // m above the floor
};

// An offscreen context and renderer kept for several snapshots.
class Snapshotter {
 public:
  Snapshotter(int max_width = 1920, int max_height = 1080);
  Image render(const Pipeline& p, const SnapshotOptions& o);
  std::vector<uint32_t> render_ids(const Pipeline& p, const SnapshotOptions& o);
  // Renderer::render_item_ids of the snapshot's scene (after render: the same framing).
  std::vector<uint32_t> render_item_ids(const Pipeline& p, const SnapshotOptions& o);
  Renderer& renderer() { return *renderer_; }
  std::string describe() const { return context_->describe(); }

 private:
  void prepare(const Pipeline& p, const SnapshotOptions& o);
  std::unique_ptr<OffscreenContext> context_;
  std::unique_ptr<Renderer> renderer_;
};

}  // namespace holo::view
