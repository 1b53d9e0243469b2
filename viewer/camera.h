// The orbit camera of the viewport: orbit, pan, zoom, fit to the scene, view
// presets. Pure math (Eigen), so it is tested without a GL context.
#pragma once

#include <Eigen/Core>

#include "display.h"
#include "geometry.h"

namespace holo::view {

class Camera {
 public:
  using Preset = ViewPreset;

  // Angles in radians: yaw around +Y from +Z, pitch above the horizon.
  void orbit(float dyaw, float dpitch);
  // Moves the view so the scene follows the mouse, as a map does: dx, dy the
  // mouse's move (x right, y down) in fractions of the view height. A point
  // at the target's depth moves exactly with the mouse.
  void pan(float dx, float dy);
  // distance *= factor (factor < 1 moves closer).
  void zoom(float factor);
  // The same, about the point under the cursor at (nx, ny) (normalised device
  // coordinates, y up): that point, at the target's depth, stays under it.
  void zoom_at(float factor, float nx, float ny, float aspect);
  // Frames the box (with a small margin) for a viewport of this aspect ratio.
  void fit(const Box3& box, float aspect);
  // The same within the rectangle `free` (x0, y0, x1, y1 pixels, y down) of a
  // w x h pixel viewport (the space the panels leave), the box's middle at its
  // middle.
  // `corners`: in an orthographic view, the points whose extent across and
  // up the view is fitted (a turned room's own corners: its box's are wider);
  // none: the box's eight.
  void fit_between(const Box3& box, float w, float h, const float free[4],
                   const std::vector<Vec3>& corners = {});
  void set_preset(Preset p);
  void set_yaw(float yaw) { yaw_ = yaw; }  // radians around +Y from +Z
  float yaw() const { return yaw_; }
  // Where it looks from, whole (a session keeps it): the pitch kept off the poles.
  void set_pose(float yaw, float pitch, float distance, const Vec3& target);
  // Orthographic (the plan view: a map, no perspective), spanning what the
  // perspective view shows at the target's distance.
  void set_orthographic(bool on) { ortho_ = on; }
  bool orthographic() const { return ortho_; }

  Vec3 eye() const;
  Vec3 target() const { return target_; }
  float distance() const { return distance_; }
  float pitch() const { return pitch_; }
  Eigen::Matrix4f view() const;
  Eigen::Matrix4f projection(float aspect) const;

 private:
  Vec3 target_ = Vec3::Zero();
  float distance_ = 6.0f;
  float yaw_ = 0.7f, pitch_ = 0.6f;
  float fov_y_ = 0.8f;      // radians
  float scene_radius_ = 5;  // for near/far planes
  bool ortho_ = false;
};

}  // namespace holo::view
