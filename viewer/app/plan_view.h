// The plan view's gestures and drawing: the room from above with the scan's
// evidence under the outline (where walls and floor were seen), corner
// handles, wall labels, openings and a scale bar; the mouse and keys make
// outline edits (layout/layout_edits.h) that the caller applies through the
// action layer. Works in the layout's own frame (the aligned floor plane's
// x, z), where the edits are computed and snapped; draws with ImGui's lists
// and touches no GL itself (the evidence image comes as a texture id).
#pragma once

#include <array>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "layout/layout_edits.h"
#include "panel_model.h"
#include "render/renderer.h"
#include "shortcuts.h"

struct ImDrawList;

namespace holo::view {

// The evidence as an RGBA image, row j = cell row j (least z first): seen
// floor light blue, vertical surfaces dark by how many points the cell holds.
Image evidence_image(const panels::PlanEvidence& ev);

class PlanView {
 public:
  // The plan to edit (kept by the caller, alive while this view is used) and
  // the view it was last drawn in (orthographic, from above).
  void update(const panels::PlanModel& plan, const ViewState& view);
  // What the mouse is over: a corner, an opening or a wall, by pixels.
  struct Hit {
    enum class Kind { kNone, kCorner, kOpening, kEdge } kind = Kind::kNone;
    int index = -1;
  };
  Hit hit(float x, float y) const;
  void hover(float x, float y);
  // A press on a corner, a wall or an opening starts dragging it; in wall
  // drawing (W), a press places the wall's next end. True when it did (the
  // camera then stays).
  bool press(float x, float y);
  // `free`: no snapping (Alt held).
  void move_to(float x, float y, bool free);
  std::optional<LayoutEdit> release(float x, float y, bool free);
  // A plan command (shortcuts.h: delete, insert a corner, add a door or a
  // window, draw a wall, stop drawing) over what the mouse is on. Returns the
  // edit, if it made one; `used` is false when it was not the plan view's to
  // take (Esc while no wall is drawn).
  std::optional<LayoutEdit> command(panels::Command c, bool& used);
  void open_menu(float x, float y);  // a right click: what can be done there
  bool drawing_wall() const { return drawing_; }
  void cancel();
  const std::string& message() const { return message_; }

  // Under the panels: the evidence (`underlay`, an ImGui texture id; null:
  // none), the outline with its handles and what is being dragged or drawn,
  // the scale bar.
  void draw(ImDrawList* dl, void* underlay) const;
  // The right-click menu (an ImGui popup), drawn in the frame; it may make an edit.
  std::optional<LayoutEdit> draw_menu();
  // Where the plan is on screen: the affine map from an edit's scan (x, z)
  // to pixels, and the outline's corners, wall middles and openings in both.
  nlohmann::json geometry() const;

  std::array<float, 2> on_screen(const V2& q) const;
  V2 under(float x, float y) const;  // the plan point under a pixel
  double pixels_per_metre() const;

 private:
  LayoutEdit edit(LayoutEdit::Op op, const V2& at) const;
  std::optional<LayoutEdit> finish_drag(const V2& to);
  V2 dragged_corner(const V2& mouse, bool free);
  double dragged_wall(const V2& mouse, bool free);
  V2 dragged_opening(const V2& mouse) const;
  void draw_other_rooms(ImDrawList* dl) const;
  void draw_outline(ImDrawList* dl) const;
  void draw_scale_bar(ImDrawList* dl) const;
  std::optional<LayoutEdit> menu_items();
  std::optional<LayoutEdit> wall_numbers(size_t wall);
  std::optional<LayoutEdit> corner_numbers(size_t corner);

  // The caller's (EditorApp's model), not a copy: its evidence image is
  // large and the plan is drawn every frame. What it was last is kept apart.
  const panels::PlanModel* plan_ = &kNoPlan;
  static inline const panels::PlanModel kNoPlan{};
  Ring seen_outline_;
  size_t seen_openings_ = 0;
  ViewState view_;
  // Screen = a * (x, z, 1) of the plan: the orthographic view from above is affine.
  Eigen::Matrix<double, 2, 3> to_screen_ = Eigen::Matrix<double, 2, 3>::Zero();
  float mouse_[2] = {-1, -1};
  Hit hovered_, dragged_, menu_;
  V2 menu_at_{0, 0};
  bool menu_requested_ = false;
  V2 drag_from_{0, 0}, drag_to_{0, 0};  // plan points: where the drag started, where it is now
  double wall_by_ = 0;                  // a dragged wall's offset outwards, m
  std::vector<std::string> snapped_;    // what the dragged corner snapped to
  bool drawing_ = false;                // W: placing a wall's two ends
  std::optional<V2> wall_from_;
  V2 wall_to_{0, 0};
  std::string message_;
  float menu_width_ = 0.9f, menu_sill_ = 0, menu_head_ = 2.1f;
  float menu_length_ = 0, menu_out_ = 0;  // a wall's typed length and move, m
  float menu_x_ = 0, menu_z_ = 0;         // a corner's typed place (scan frame x, z), m
  bool menu_focus_ = false;               // the length field takes the keys when the menu opens
};

}  // namespace holo::view
