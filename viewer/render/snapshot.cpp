#include "snapshot.h"

#include "error.h"

namespace holo::view {

Snapshotter::Snapshotter(int w, int h)
    : context_(create_offscreen_context(w, h)), renderer_(std::make_unique<Renderer>()) {}

void Snapshotter::prepare(const Pipeline& p, const SnapshotOptions& o) {
  if (o.width < 16 || o.height < 16 || o.width > 8192 || o.height > 8192)
    throw Error("snapshot size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                " is out of range (16 .. 8192)");
  Scene scene = build_scene(p, o.scene);
  ViewState v = framed_view(scene, o.view, o.width, o.height);
  v.cutaway = o.cutaway;
  v.cutaway_height = o.cutaway_height;
  renderer_->set_scene(std::move(scene));
  renderer_->set_view(v);
}

Image Snapshotter::render(const Pipeline& p, const SnapshotOptions& o) {
  prepare(p, o);
  return renderer_->render_image();
}

std::vector<uint32_t> Snapshotter::render_item_ids(const Pipeline& p, const SnapshotOptions& o) {
  prepare(p, o);
  return renderer_->render_item_ids();
}

std::vector<uint32_t> Snapshotter::render_ids(const Pipeline& p, const SnapshotOptions& o) {
  prepare(p, o);
  return renderer_->render_ids();
}

}  // namespace holo::view
