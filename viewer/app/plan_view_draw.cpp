// The plan view's picture: the evidence image, the outline with what is
// being dragged or drawn, and the scale bar; and its geometry for scripts.
#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "layout/apply_layout_edits.h"
#include "plan_view.h"

namespace holo::view {
namespace {

constexpr ImU32 kOutline = IM_COL32(30, 80, 200, 255), kHot = IM_COL32(240, 120, 0, 255),
                kDoor = IM_COL32(20, 160, 60, 255), kWindow = IM_COL32(0, 170, 190, 255),
                kInk = IM_COL32(20, 20, 20, 255), kOther = IM_COL32(110, 110, 130, 255);

ImVec2 im(const std::array<float, 2>& p) {
  return ImVec2(p[0], p[1]);
}

}  // namespace

void PlanView::draw(ImDrawList* dl, void* underlay) const {
  if (!plan_->valid) return;
  const panels::PlanEvidence& ev = plan_->evidence;
  if (underlay && !ev.empty()) {
    const V2 o = ev.origin, x(ev.width * ev.cell, 0), z(0, ev.height * ev.cell);
    dl->AddImageQuad(underlay, im(on_screen(o)), im(on_screen(o + x)), im(on_screen(o + x + z)),
                     im(on_screen(o + z)), ImVec2(0, 0), ImVec2(1, 0), ImVec2(1, 1), ImVec2(0, 1));
  }
  draw_other_rooms(dl);
  draw_outline(dl);
  draw_scale_bar(dl);
}

// The rooms seen through the room's doors, thin and grey with their names:
// what the scan saw there is not this room's, and the shell does not close it.
void PlanView::draw_other_rooms(ImDrawList* dl) const {
  for (const auto& room : plan_->other_rooms) {
    if (room.polygon.size() < 3) continue;
    std::vector<ImVec2> pts;
    ImVec2 mid(0, 0);
    for (const V2& q : room.polygon) {
      pts.push_back(im(on_screen(q)));
      mid.x += pts.back().x / float(room.polygon.size());
      mid.y += pts.back().y / float(room.polygon.size());
    }
    dl->AddPolyline(pts.data(), int(pts.size()), kOther, ImDrawFlags_Closed, 1.5f);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s %.1f m2 (not closed)", room.id.c_str(), room.area);
    const ImVec2 size = ImGui::CalcTextSize(buf);
    dl->AddText(ImVec2(mid.x - size.x / 2, mid.y - size.y / 2), kOther, buf);
  }
}

void PlanView::draw_outline(ImDrawList* dl) const {
  Ring r = plan_->outline;
  if (r.size() < 3) return;
  const bool corner = dragged_.kind == Hit::Kind::kCorner, wall = dragged_.kind == Hit::Kind::kEdge;
  if (corner) r[size_t(dragged_.index)] = drag_to_;
  std::optional<MovedWall> moved;
  if (wall) {  // parallel to itself, its neighbours following, as the edit does
    moved = moved_wall(r, size_t(dragged_.index), wall_by_, plan_->step_angle);
    r = with_moved_wall(r, size_t(dragged_.index), *moved);
  }
  std::vector<ImVec2> pts;
  for (const V2& q : r) pts.push_back(im(on_screen(q)));
  dl->AddPolyline(pts.data(), int(pts.size()), kOutline, ImDrawFlags_Closed, 2.5f);
  const Hit hot = dragged_.kind != Hit::Kind::kNone ? dragged_ : hovered_;
  if (moved)
    dl->AddLine(im(on_screen(moved->start)), im(on_screen(moved->end)), kHot, 4.0f);
  else if (hot.kind == Hit::Kind::kEdge)
    dl->AddLine(pts[size_t(hot.index)], pts[(size_t(hot.index) + 1) % pts.size()], kHot, 4.0f);
  for (size_t k = 0; k < plan_->openings.size(); ++k) {
    const auto& o = plan_->openings[k];
    V2 a = o.a, b = o.b;
    if (dragged_.kind == Hit::Kind::kOpening && dragged_.index == int(k)) {
      const V2 shift = drag_to_ - (a + b) / 2;
      a += shift, b += shift;
    }
    const bool lit = hot.kind == Hit::Kind::kOpening && hot.index == int(k);
    dl->AddLine(im(on_screen(a)), im(on_screen(b)), lit ? kHot : o.door() ? kDoor : kWindow, 6.0f);
  }
  for (size_t k = 0; k < pts.size(); ++k) {
    const bool lit = hot.kind == Hit::Kind::kCorner && hot.index == int(k);
    dl->AddCircleFilled(pts[k], 5.5f, IM_COL32(255, 255, 255, 255));
    dl->AddCircle(pts[k], 5.5f, lit ? kHot : kOutline, 0, 2.0f);
  }
  if (drawing_ && wall_from_) {
    dl->AddLine(im(on_screen(*wall_from_)), im(on_screen(wall_to_)), kHot, 3.0f);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f m", (wall_to_ - *wall_from_).norm());
    dl->AddText(im(on_screen(wall_to_)), kInk, buf);
  }
  if (!snapped_.empty() && dragged_.kind != Hit::Kind::kNone)
    dl->AddText(ImVec2(mouse_[0] + 12, mouse_[1] + 12), kInk, ("snap: " + snapped_[0]).c_str());
}

// A bar of a round length (0.5, 1, 2 or 5 m ...) about a sixth of the view
// wide, at the bottom of the view above the status line.
void PlanView::draw_scale_bar(ImDrawList* dl) const {
  const double ppm = pixels_per_metre();
  if (ppm <= 0) return;
  double len = 0.1;
  for (double step : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0})
    if (step * ppm <= view_.width / 6.0) len = step;
  const float w = float(len * ppm), x0 = float(view_.width) * 0.5f - w / 2,
              y0 = float(view_.height) - 64;
  dl->AddRectFilled(ImVec2(x0 - 8, y0 - 18), ImVec2(x0 + w + 8, y0 + 8),
                    IM_COL32(255, 255, 255, 210), 3);
  dl->AddRectFilled(ImVec2(x0, y0), ImVec2(x0 + w / 2, y0 + 4), kInk);
  dl->AddRect(ImVec2(x0, y0), ImVec2(x0 + w, y0 + 4), kInk);
  char buf[32];
  std::snprintf(buf, sizeof buf, len < 1 ? "%.1f m" : "%.0f m", len);
  dl->AddText(ImVec2(x0 + w / 2 - ImGui::CalcTextSize(buf).x / 2, y0 - 16), kInk, buf);
}

nlohmann::json PlanView::geometry() const {
  using nlohmann::json;
  // The map from an edit's scan (x, z) to pixels, affine like the plan's own.
  const V2 o = plan_->plan_of({0, 0}), ex = plan_->plan_of({1, 0}), ez = plan_->plan_of({0, 1});
  const auto so = on_screen(o), sx = on_screen(ex), sz = on_screen(ez);
  json j = {{"width", view_.width},
            {"height", view_.height},
            {"pixels_per_metre", pixels_per_metre()},
            {"scan_xz_to_pixels",
             {{sx[0] - so[0], sz[0] - so[0], so[0]}, {sx[1] - so[1], sz[1] - so[1], so[1]}}}};
  auto point = [&](const V2& q) {
    const auto s = on_screen(q);
    const Eigen::Vector2d e = plan_->edit_point(q);
    return json{{"x", e.x()}, {"z", e.y()}, {"px", s[0]}, {"py", s[1]}};
  };
  const Ring& r = plan_->outline;
  j["corners"] = json::array();
  j["walls"] = json::array();
  for (size_t i = 0; i < r.size(); ++i) {
    j["corners"].push_back(point(r[i]));
    json w = point((r[i] + r[(i + 1) % r.size()]) / 2);
    w["label"] = plan_->labels[i];
    j["walls"].push_back(w);
  }
  j["openings"] = json::array();
  for (const auto& op : plan_->openings) {
    json w = point((op.a + op.b) / 2);
    w["id"] = op.id;
    j["openings"].push_back(w);
  }
  j["other_rooms"] = json::array();
  for (const auto& room : plan_->other_rooms) {
    json c = json::array();
    for (const V2& q : room.polygon) c.push_back(point(q));
    j["other_rooms"].push_back({{"id", room.id}, {"area_m2", room.area}, {"corners", c}});
  }
  return j;
}

}  // namespace holo::view
