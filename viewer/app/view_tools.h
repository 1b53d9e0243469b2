// The 3D view's tools: pointing (what the mouse is over, highlighted with its
// list row), picking (a click flips an object or says what is there),
// measuring (Shift+click two points) and the dimensions overlay. Edits go
// through the action layer; the status line says what happened.
#pragma once

#include <optional>
#include <vector>

#include "editor/editor.h"
#include "editor_panels.h"
#include "label_layout.h"
#include "render/renderer.h"

namespace holo::view {

class PlanView;

class ViewTools {
 public:
  ViewTools(panels::Editor& e, panels::PanelState& flags) : editor_(e), flags_(flags) {}

  // The segment or object under the mouse (not over a panel, no button
  // held), from ImGui's mouse: marked in the view and in its list.
  void point_at_view(Renderer& r, const panels::PanelModel& m, int width, int height);
  // An object flips keep / discard; anything else says what and where it is.
  // With Shift, measures: on the floor in the plan view (`plan`, null in 3D),
  // snapped to a corner or a wall there (not when `free`, Alt held).
  // Returns true when the measuring overlay changed.
  bool click(Renderer& r, const panels::PanelModel& m, const PlanView* plan, int x, int y,
             bool shift, bool free = false);
  struct Measurement {
    Vec3 a, b;  // scan frame
  };
  // The measurements kept (the last kKeptMeasurements) and a first point
  // waiting for its second.
  const std::vector<Measurement>& measurements() const { return measurements_; }
  const std::optional<Vec3>& measuring_from() const { return from_; }
  static constexpr size_t kKeptMeasurements = 8;
  void clear() { measurements_.clear(), from_.reset(); }
  // The measuring points and the lines between them, over the scene (not framed).
  void add_measure_overlay(Scene& scene) const;
  // Each measurement's length on its line (ImGui's background list).
  void draw_measurements(const ViewState& v) const;
  // Each wall's label and length where the wall's middle is on screen, and
  // the room's figures at the top of the view (ImGui's background list).
  // Labels do not cover each other, the panels (`covered`, pixels) nor, in
  // the plan view, the corner handles: moved off the wall a little, else left
  // out, the least long walls' first, and shown when the mouse is on their
  // wall's middle.
  void draw_dimensions(const ViewState& v, const panels::PanelModel& m, bool plan,
                       const std::vector<LabelBox>& covered) const;
  struct DrawnLabel {
    std::string text;
    LabelBox box;  // pixels
  };
  // The wall labels the last draw_dimensions drew (plan-geometry writes them).
  const std::vector<DrawnLabel>& drawn_labels() const { return drawn_; }

 private:
  bool measure(Renderer& r, const panels::PanelModel& m, const PlanView* plan, int x, int y,
               bool free);
  panels::Editor& editor_;
  panels::PanelState& flags_;
  std::vector<DrawnLabel> place_wall_labels(const ViewState& v, const panels::PanelModel& m,
                                            bool plan, std::vector<LabelBox> covered) const;
  mutable std::vector<DrawnLabel> drawn_;
  std::vector<Measurement> measurements_;
  std::optional<Vec3> from_;
  float pointed_from_[2] = {-1, -1};  // where the mouse was at the last pick
};

}  // namespace holo::view
