#include "plan_view.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "colours.h"

namespace holo::view {
namespace {

constexpr float kCornerPx = 8, kLinePx = 6;  // how near the mouse picks a corner, a line
constexpr float kSnapPx = 10;                // how near a snapping line pulls a corner

V2 outward(const Ring& r, size_t i) {
  const V2 d = (r[(i + 1) % r.size()] - r[i]).normalized();
  return V2(d.y(), -d.x());  // counter-clockwise: the room is on the left
}

std::string at_text(const V2& q) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f)", q.x(), q.y());
  return buf;
}

// The floor is sampled about as finely as the cells: a cell between seen
// ones was seen too (no speckle of empty cells across a seen floor).
bool seen_floor_near(const panels::PlanEvidence& ev, int i, int j) {
  int n = 0;
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di) {
      const int a = i + di, b = j + dj;
      n += a >= 0 && b >= 0 && a < ev.width && b < ev.height && ev.floor[ev.index(a, b)] > 0;
    }
  return n >= 3;
}

}  // namespace

Image evidence_image(const panels::PlanEvidence& ev) {
  Image img{ev.width, ev.height, std::vector<uint8_t>(size_t(ev.width) * ev.height * 4, 0)};
  for (int j = 0; j < ev.height; ++j)
    for (int i = 0; i < ev.width; ++i) {
      uint8_t* px = &img.rgba[ev.index(i, j) * 4];
      const size_t k = ev.index(i, j);
      const uint16_t v = ev.vertical[k], f = ev.floor[k], h = ev.high.empty() ? 0 : ev.high[k];
      if (v > 0) {
        // Darker where more was seen; black where it was seen above the
        // eyes (a wall), grey where only lower (furniture, or a wall behind it).
        const double a = std::min(1.0, 0.35 + 0.65 * std::min(1.0, v / 12.0));
        const Rgb& c = h > 0 ? kPlanSeenHigh : kPlanSeenLow;
        px[0] = c[0], px[1] = c[1], px[2] = c[2], px[3] = uint8_t(255 * a);
      } else if (f > 0 || seen_floor_near(ev, i, j)) {
        px[0] = kPlanFloor[0], px[1] = kPlanFloor[1], px[2] = kPlanFloor[2], px[3] = 200;
      }
    }
  return img;
}

void PlanView::update(const panels::PlanModel& plan, const ViewState& view) {
  // A run that went through mid-gesture (an earlier edit's, or a slider's)
  // changes the outline under the mouse: what was picked by number is no
  // longer what it named.
  if (plan.outline != seen_outline_ || plan.openings.size() != seen_openings_) {
    if (dragged_.kind != Hit::Kind::kNone) message_ = "the outline changed while dragging";
    dragged_ = {};
    menu_ = {};
    seen_outline_ = plan.outline;
    seen_openings_ = plan.openings.size();
  }
  plan_ = &plan;
  view_ = view;
  // Three plan points on screen give the affine map (exact for the
  // orthographic view from above).
  auto project = [&](const V2& q) {
    return to_pixels(view, plan.scan(q)).value_or(Eigen::Vector2d::Zero());
  };
  const Eigen::Vector2d o = project(V2(0, 0));
  to_screen_.col(0) = project(V2(1, 0)) - o;
  to_screen_.col(1) = project(V2(0, 1)) - o;
  to_screen_.col(2) = o;
  if (hovered_.index >= 0) hover(mouse_[0], mouse_[1]);  // the outline may have changed
}

std::array<float, 2> PlanView::on_screen(const V2& q) const {
  const Eigen::Vector2d s = to_screen_ * Eigen::Vector3d(q.x(), q.y(), 1);
  return {float(s.x()), float(s.y())};
}

V2 PlanView::under(float x, float y) const {
  const Eigen::Matrix2d a = to_screen_.leftCols<2>();
  if (std::abs(a.determinant()) < 1e-12) return V2(0, 0);
  return a.inverse() * (Eigen::Vector2d(x, y) - to_screen_.col(2));
}

double PlanView::pixels_per_metre() const {
  return std::sqrt(std::abs(to_screen_.leftCols<2>().determinant()));
}

PlanView::Hit PlanView::hit(float x, float y) const {
  const Ring& r = plan_->outline;
  auto px = [&](const V2& q) { return Eigen::Vector2d(on_screen(q)[0], on_screen(q)[1]); };
  const Eigen::Vector2d m(x, y);
  for (size_t i = 0; i < r.size(); ++i)
    if ((px(r[i]) - m).norm() <= kCornerPx) return {Hit::Kind::kCorner, int(i)};
  for (size_t i = 0; i < plan_->openings.size(); ++i)
    if (distance_to_segment(m, px(plan_->openings[i].a), px(plan_->openings[i].b)) <= kLinePx)
      return {Hit::Kind::kOpening, int(i)};
  for (size_t i = 0; i < r.size(); ++i)
    if (distance_to_segment(m, px(r[i]), px(r[(i + 1) % r.size()])) <= kLinePx)
      return {Hit::Kind::kEdge, int(i)};
  return {};
}

void PlanView::hover(float x, float y) {
  mouse_[0] = x, mouse_[1] = y;
  if (dragged_.kind == Hit::Kind::kNone) hovered_ = hit(x, y);
}

LayoutEdit PlanView::edit(LayoutEdit::Op op, const V2& at) const {
  LayoutEdit e;
  e.op = op;
  e.at = plan_->edit_point(at);
  return e;
}

bool PlanView::press(float x, float y) {
  if (!plan_->valid) return false;
  const V2 q = under(x, y);
  if (drawing_) {
    if (!wall_from_) {
      wall_from_ = q;
      wall_to_ = q;
      message_ = "wall from " + at_text(q) + ": click its other end (Alt: any direction)";
    }
    return true;  // the second end is placed on release
  }
  hovered_ = hit(x, y);
  if (hovered_.kind == Hit::Kind::kNone) return false;
  dragged_ = hovered_;
  drag_from_ = dragged_.kind == Hit::Kind::kCorner ? plan_->outline[size_t(dragged_.index)] : q;
  if (dragged_.kind == Hit::Kind::kOpening) {
    const auto& o = plan_->openings[size_t(dragged_.index)];
    drag_from_ = (o.a + o.b) / 2;
  }
  drag_to_ = drag_from_;
  wall_by_ = 0;
  snapped_.clear();
  return true;
}

V2 PlanView::dragged_corner(const V2& mouse, bool free) {
  snapped_.clear();
  if (free) return mouse;
  const auto lines =
      corner_snap_lines(plan_->outline, size_t(dragged_.index), plan_->directions, plan_->walls);
  const Snapped s = snap_point(mouse, lines, kSnapPx / std::max(pixels_per_metre(), 1e-6));
  snapped_ = s.onto;
  return s.at;
}

// A wall dragged across itself, snapping onto a seen wall's line parallel to it.
double PlanView::dragged_wall(const V2& mouse, bool free) {
  const size_t i = size_t(dragged_.index);
  const V2 out = outward(plan_->outline, i);
  double by = (mouse - drag_from_).dot(out);
  snapped_.clear();
  if (free) return by;
  const double reach = kSnapPx / std::max(pixels_per_metre(), 1e-6);
  const V2 dir(-out.y(), out.x());
  for (const SnapLine& l : plan_->walls) {
    if (std::abs(l.dir.dot(dir)) < std::cos(2 * M_PI / 180)) continue;
    const double to_line = (l.point - plan_->outline[i]).dot(out);
    if (std::abs(to_line - by) <= reach) {
      by = to_line;
      snapped_ = {l.what};
      break;
    }
  }
  return by;
}

// An opening slides along the wall nearest the mouse.
V2 PlanView::dragged_opening(const V2& mouse) const {
  const Ring& r = plan_->outline;
  V2 best = mouse;
  double d = 1e18;
  for (size_t i = 0; i < r.size(); ++i) {
    const V2 a = r[i], b = r[(i + 1) % r.size()], u = (b - a).normalized();
    const V2 p = a + u * std::clamp((mouse - a).dot(u), 0.0, (b - a).norm());
    if ((p - mouse).norm() < d) d = (p - mouse).norm(), best = p;
  }
  return best;
}

void PlanView::move_to(float x, float y, bool free) {
  mouse_[0] = x, mouse_[1] = y;
  const V2 q = under(x, y);
  if (drawing_ && wall_from_) {
    wall_to_ = free ? q : snap_direction(*wall_from_, q, plan_->directions, 5);
    return;
  }
  switch (dragged_.kind) {
    case Hit::Kind::kCorner:
      drag_to_ = dragged_corner(q, free);
      break;
    case Hit::Kind::kEdge:
      wall_by_ = dragged_wall(q, free);
      break;
    case Hit::Kind::kOpening:
      drag_to_ = dragged_opening(q);
      break;
    case Hit::Kind::kNone:
      hover(x, y);
  }
}

std::optional<LayoutEdit> PlanView::finish_drag(const V2& to) {
  using Op = LayoutEdit::Op;
  const Hit d = dragged_;
  dragged_ = {};
  const double moved_px = (Eigen::Vector2d(on_screen(to)[0], on_screen(to)[1]) -
                           Eigen::Vector2d(on_screen(drag_from_)[0], on_screen(drag_from_)[1]))
                              .norm();
  const std::string onto = snapped_.empty() ? "" : " (snapped: " + snapped_[0] + ")";
  if (d.kind == Hit::Kind::kEdge) {
    if (std::abs(wall_by_) * pixels_per_metre() < 2) return std::nullopt;  // a click
    LayoutEdit e = edit(Op::kMoveWall, drag_from_);
    e.by = wall_by_;
    char buf[96];
    std::snprintf(buf, sizeof buf, "moved %s %.2f m %s", plan_->labels[size_t(d.index)].c_str(),
                  std::abs(wall_by_), wall_by_ > 0 ? "out" : "in");
    message_ = buf + onto;
    return e;
  }
  if (moved_px < 2) return std::nullopt;
  if (d.kind == Hit::Kind::kCorner) {
    LayoutEdit e = edit(Op::kMoveCorner, drag_from_);
    e.to = plan_->edit_point(to);
    message_ = "moved the corner at " + at_text(e.at) + " to " + at_text(e.to) + onto;
    return e;
  }
  const auto& o = plan_->openings[size_t(d.index)];
  LayoutEdit e = edit(Op::kEditOpening, drag_from_);
  e.to = plan_->edit_point(to);
  e.width = o.width, e.sill = o.sill, e.head = o.head;
  message_ = "moved " + o.id + " to " + at_text(e.to);
  return e;
}

std::optional<LayoutEdit> PlanView::release(float x, float y, bool free) {
  move_to(x, y, free);
  if (drawing_) {
    if (!wall_from_ || (wall_to_ - *wall_from_).norm() * pixels_per_metre() < 4)
      return std::nullopt;  // the first click's release
    LayoutEdit e = edit(LayoutEdit::Op::kDrawWall, *wall_from_);
    e.to = plan_->edit_point(wall_to_);
    message_ = "drew a wall from " + at_text(e.at) + " to " + at_text(e.to);
    drawing_ = false;
    wall_from_.reset();
    return e;
  }
  if (dragged_.kind == Hit::Kind::kNone) return std::nullopt;
  return finish_drag(dragged_.kind == Hit::Kind::kEdge ? drag_from_ : drag_to_);
}

void PlanView::cancel() {
  dragged_ = {};
  drawing_ = false;
  wall_from_.reset();
}

std::optional<LayoutEdit> PlanView::command(panels::Command c, bool& used) {
  using C = panels::Command;
  using Op = LayoutEdit::Op;
  used = true;
  const V2 q = under(mouse_[0], mouse_[1]);
  const Hit h = hit(mouse_[0], mouse_[1]);
  const bool on_edge = h.kind == Hit::Kind::kEdge;
  const std::string label = on_edge ? plan_->labels[size_t(h.index)] : "";
  switch (c) {
    case C::kDrawWall:
      cancel();
      drawing_ = true;
      message_ = "draw a wall: click its two ends (Esc: cancel)";
      return std::nullopt;
    case C::kStopDrawing:
      used = drawing_;
      if (drawing_) cancel(), message_ = "no wall drawn";
      return std::nullopt;
    case C::kInsertCorner:
      if (!on_edge) break;
      message_ = "inserted a corner on " + label + " at " + at_text(plan_->edit_point(q));
      return edit(Op::kInsertCorner, q);
    case C::kAddDoor:
    case C::kAddWindow:
      if (!on_edge) break;
      {
        const bool window = c == C::kAddWindow;
        LayoutEdit e = edit(Op::kAddOpening, q);
        e.door = !window;
        if (window) e.width = 1.2, e.sill = 0.9, e.head = 2.1;
        message_ = std::string("added a ") + (window ? "window" : "door") + " on " + label;
        return e;
      }
    case C::kDelete:
      if (h.kind == Hit::Kind::kCorner) {
        message_ =
            "deleted the corner at " + at_text(plan_->edit_point(plan_->outline[size_t(h.index)]));
        return edit(Op::kDeleteCorner, plan_->outline[size_t(h.index)]);
      }
      if (h.kind == Hit::Kind::kOpening) {
        const auto& o = plan_->openings[size_t(h.index)];
        message_ = "removed " + o.id;
        return edit(Op::kRemoveOpening, (o.a + o.b) / 2);
      }
      if (!on_edge) break;
      message_ = "deleted " + label;
      return edit(Op::kDeleteWall, q);
    default:
      used = false;
      return std::nullopt;
  }
  message_ = "point at a wall, a corner or an opening first";
  return std::nullopt;
}

void PlanView::open_menu(float x, float y) {
  menu_ = hit(x, y);
  menu_at_ = under(x, y);
  menu_requested_ = menu_.kind != Hit::Kind::kNone;
  if (menu_.kind == Hit::Kind::kOpening) {
    const auto& o = plan_->openings[size_t(menu_.index)];
    menu_width_ = float(o.width), menu_sill_ = float(o.sill), menu_head_ = float(o.head);
  }
  if (menu_.kind == Hit::Kind::kCorner) {
    const Eigen::Vector2d at = plan_->edit_point(plan_->outline[size_t(menu_.index)]);
    menu_x_ = float(at.x()), menu_z_ = float(at.y());
    menu_focus_ = true;
  }
  if (menu_.kind == Hit::Kind::kEdge) {
    const Ring& r = plan_->outline;
    const size_t i = size_t(menu_.index);
    menu_length_ = float((r[(i + 1) % r.size()] - r[i]).norm());
    menu_out_ = 0;
    menu_focus_ = true;
  }
}

// A wall's numbers typed (Enter): its length, its end after it moving (the
// menu names the wall that follows it), or a move outwards.
std::optional<LayoutEdit> PlanView::wall_numbers(size_t i) {
  using Op = LayoutEdit::Op;
  const Ring& r = plan_->outline;
  const size_t next = (i + 1) % r.size();
  ImGui::TextDisabled("the end at %s moves", plan_->labels[next].c_str());
  if (menu_focus_) ImGui::SetKeyboardFocusHere(), menu_focus_ = false;
  const auto enter = ImGuiInputTextFlags_EnterReturnsTrue;
  if (ImGui::InputFloat("length (m)", &menu_length_, 0, 0, "%.3f", enter) &&
      menu_length_ >= 0.05f) {
    LayoutEdit e = edit(Op::kSetWallLength, (r[i] + r[next]) / 2);
    e.by = menu_length_;
    return e;
  }
  if (ImGui::InputFloat("move out (m)", &menu_out_, 0, 0, "%.3f", enter) && menu_out_ != 0) {
    LayoutEdit e = edit(Op::kMoveWall, (r[i] + r[next]) / 2);
    e.by = menu_out_;
    return e;
  }
  return std::nullopt;
}

// A corner's place typed (Enter in either field): x and z in the scan's
// frame, metres, as the scripts and the status line give them.
std::optional<LayoutEdit> PlanView::corner_numbers(size_t i) {
  using Op = LayoutEdit::Op;
  ImGui::TextDisabled("its place, scan frame:");
  if (menu_focus_) ImGui::SetKeyboardFocusHere(), menu_focus_ = false;
  const auto enter = ImGuiInputTextFlags_EnterReturnsTrue;
  bool typed = ImGui::InputFloat("x (m)", &menu_x_, 0, 0, "%.3f", enter);
  typed |= ImGui::InputFloat("z (m)", &menu_z_, 0, 0, "%.3f", enter);
  if (!typed || !std::isfinite(menu_x_) || !std::isfinite(menu_z_)) return std::nullopt;
  LayoutEdit e = edit(Op::kMoveCorner, plan_->outline[i]);
  e.to = Eigen::Vector2d(menu_x_, menu_z_);
  message_ = "moved the corner at " + at_text(e.at) + " to " + at_text(e.to);
  return e;
}

std::optional<LayoutEdit> PlanView::menu_items() {
  using Op = LayoutEdit::Op;
  const size_t i = size_t(menu_.index);
  const size_t n =
      menu_.kind == Hit::Kind::kOpening ? plan_->openings.size() : plan_->outline.size();
  if (menu_.kind == Hit::Kind::kNone || i >= n) {
    ImGui::TextDisabled("the outline changed");
    return std::nullopt;
  }
  if (menu_.kind == Hit::Kind::kCorner) {
    if (ImGui::MenuItem("Delete corner", "Del")) return edit(Op::kDeleteCorner, plan_->outline[i]);
    return corner_numbers(i);
  }
  if (menu_.kind == Hit::Kind::kOpening) {
    const auto& o = plan_->openings[i];
    ImGui::TextUnformatted(o.id.c_str());
    bool changed = false;
    ImGui::DragFloat("width (m)", &menu_width_, 0.01f, 0.3f, 5.0f, "%.2f");
    changed |= ImGui::IsItemDeactivatedAfterEdit();
    ImGui::DragFloat("sill (m)", &menu_sill_, 0.01f, 0.0f, 3.0f, "%.2f");
    changed |= ImGui::IsItemDeactivatedAfterEdit();
    ImGui::DragFloat("head (m)", &menu_head_, 0.01f, 0.2f, 4.0f, "%.2f");
    changed |= ImGui::IsItemDeactivatedAfterEdit();
    if (changed && menu_head_ > menu_sill_) {
      const V2 c = (o.a + o.b) / 2;
      LayoutEdit e = edit(Op::kEditOpening, c);
      e.to = e.at;
      e.width = menu_width_, e.sill = menu_sill_, e.head = menu_head_;
      return e;
    }
    if (ImGui::MenuItem("Remove", "Del")) return edit(Op::kRemoveOpening, (o.a + o.b) / 2);
    return std::nullopt;
  }
  ImGui::TextUnformatted(plan_->labels[i].c_str());
  if (auto e = wall_numbers(i)) return e;
  ImGui::Separator();
  if (ImGui::MenuItem("Insert corner here", "I")) return edit(Op::kInsertCorner, menu_at_);
  if (ImGui::MenuItem("Add door here", "O")) return edit(Op::kAddOpening, menu_at_);
  if (ImGui::MenuItem("Add window here", "Shift+O")) {
    LayoutEdit e = edit(Op::kAddOpening, menu_at_);
    e.door = false, e.width = 1.2, e.sill = 0.9, e.head = 2.1;
    return e;
  }
  if (ImGui::MenuItem("Delete wall", "Del")) return edit(Op::kDeleteWall, menu_at_);
  return std::nullopt;
}

std::optional<LayoutEdit> PlanView::draw_menu() {
  if (menu_requested_) ImGui::OpenPopup("plan-menu"), menu_requested_ = false;
  if (!ImGui::BeginPopup("plan-menu")) return std::nullopt;
  std::optional<LayoutEdit> e = menu_items();
  if (e) {
    message_ = std::string(layout_edit_name(e->op)) + " at " + at_text(e->at);
    if (e->op != LayoutEdit::Op::kEditOpening) ImGui::CloseCurrentPopup();
  }
  // Escape closes the menu (ImGui 1.86 closes a popup on a click outside
  // only); the key goes no further (gui.cpp: an open popup takes the keys).
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  return e;
}

}  // namespace holo::view
