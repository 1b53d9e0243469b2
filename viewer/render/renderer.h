// The OpenGL 3.3 core renderer, the same on screen and offscreen. It keeps
// each scene item on the GPU and uploads an item again only when its content
// changed; draw() does nothing when neither the scene nor the view changed.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "camera.h"
#include "render_target.h"
#include "scene/scene.h"

namespace holo::view {

struct ViewState {
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity(), projection = Eigen::Matrix4f::Identity();
  Vec3 eye = Vec3::Zero();
  bool cutaway = false;
  float cutaway_height = 0;  // m above the floor: everything higher is clipped
  int width = 640, height = 480;
  bool operator==(const ViewState& o) const {
    return view == o.view && projection == o.projection && eye == o.eye && cutaway == o.cutaway &&
           cutaway_height == o.cutaway_height && width == o.width && height == o.height;
  }
};

// Where a point of the scene (scan frame) is drawn, in pixels from the top
// left; none when it is behind the camera.
std::optional<Eigen::Vector2d> to_pixels(const ViewState& v, const Vec3d& p);

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  // top row first
};

class Renderer {
 public:
  Renderer();  // needs a current GL context with the functions loaded
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Takes the scene; returns how many items were (re)uploaded.
  size_t set_scene(Scene scene);
  void set_view(const ViewState& v);
  bool needs_redraw() const { return dirty_; }
  // Draws the items of this segment or object brighter ("" for none): the
  // editor's list row under the mouse.
  void set_highlight(const std::string& id);

  // Draws into the bound framebuffer (size from the view). Returns false, and
  // draws nothing, when nothing changed since the last draw and !force.
  bool draw(bool force = false);
  // Draws the scene into the bound framebuffer from a picture of it kept
  // offscreen, redrawn only when the scene or the view changed: the editor's
  // panels go over it every frame, and redrawing a 300-thousand-point scene
  // under them on a software rasteriser costs 20-150 ms a frame, time the
  // pipeline worker needs. Returns whether the scene was redrawn.
  bool draw_cached();

  // Offscreen: colour image of the scene, and the id pass (scene.ids index + 1
  // per pixel, 0 for the background).
  Image render_image();
  // With `surfaces`, items of no segment (the scan mesh, unlabelled points)
  // are drawn too, as background ids: for depth, where a point is measured.
  std::vector<uint32_t> render_ids(bool surfaces = false);
  // Every draw item by its own number (its index in scene().items + 1, 0 for
  // the background), grid, outlines and the scan included: which item each
  // pixel shows, for the goldens' per-item comparison (one missing wall,
  // object or outline edge is seen however small a share of the picture).
  std::vector<uint32_t> render_item_ids();
  // The id under a pixel (x, y from the top left), "" for none; an object a
  // few pixels away wins over the wall behind it. Cheap enough for every
  // mouse move: only the pixels around it are drawn and read.
  std::string pick(int x, int y);
  // The point of the scene drawn at a pixel (scan frame, metres): the id
  // pass's depth unprojected; nothing where only the background is.
  std::optional<Vec3> pick_point(int x, int y);

  const Scene& scene() const { return scene_; }
  size_t uploads() const { return uploads_; }  // items uploaded since creation

 private:
  struct Gpu;
  struct Programs;
  void draw_items(bool ids, bool surfaces = false);
  void draw_item(const DrawItem& it, bool ids, bool surfaces = false);
  void bind_target();
  void draw_id_pass(bool surfaces);  // into the target, bound after
  bool item_ids_ = false;            // the id pass numbers items, not segments
  // The id pass drawn only within r pixels of (x, y), top row first, as render_ids.
  std::vector<uint32_t> render_ids_near(
      int x, int y, int r,
      bool surfaces);  // the offscreen framebuffer, (re)made at the view's size
  std::unique_ptr<Programs> programs_;
  std::map<std::string, std::unique_ptr<Gpu>> gpu_;  // by item key
  Scene scene_;
  ViewState view_;
  bool dirty_ = true;
  bool cache_dirty_ = true;  // the picture draw_cached keeps is out of date
  std::string highlight_;
  size_t uploads_ = 0;
  std::unique_ptr<RenderTarget> target_;
  std::unique_ptr<RenderTarget> cache_;  // draw_cached's picture
};

// The view for a camera preset framing the scene (iso, top, front, side).
ViewState framed_view(const Scene& scene, Camera::Preset preset, int width, int height);

}  // namespace holo::view
