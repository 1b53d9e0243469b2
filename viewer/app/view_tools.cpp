#include "view_tools.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "ids.h"
#include "plan_view.h"

namespace holo::view {
namespace {
// Where a point of the scene (scan frame) is drawn, in pixels from the top left.
std::optional<ImVec2> on_screen(const ViewState& v, const Vec3d& p) {
  const auto px = to_pixels(v, p);
  if (!px) return std::nullopt;
  return ImVec2(float(px->x()), float(px->y()));
}
}  // namespace

namespace {
std::string at_text(const Vec3& p) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f) m", double(p.x()), double(p.y()),
                double(p.z()));
  return buf;
}
}  // namespace

// The dimensions overlay: each wall's label and length where the wall's
// middle is on screen, and the room's figures at the top of the view; drawn
// under the panels (ImGui's background list), in the window's screenshots.
std::vector<ViewTools::DrawnLabel> ViewTools::place_wall_labels(
    const ViewState& v, const panels::PanelModel& m, bool plan,
    std::vector<LabelBox> covered) const {
  std::vector<LabelWish> wishes;
  std::vector<std::string> texts;
  // Beyond the window's edges: a label there would be cut.
  const double w = v.width, h = v.height, far = 1e6;
  for (const LabelBox& b : {LabelBox{-far, -far, 0, far}, LabelBox{w, -far, far, far},
                            LabelBox{-far, -far, far, 0}, LabelBox{-far, h, far, far}})
    covered.push_back(b);
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  char buf[160];
  for (const auto& w : m.wall_spans) {
    const auto at = on_screen(v, w.middle);
    if (!at || at->x < 0 || at->y < 0 || at->x > float(v.width) || at->y > float(v.height))
      continue;
    const auto a = on_screen(v, w.a), b = on_screen(v, w.b);
    Eigen::Vector2d away(0, 1);  // off the wall, across it on the screen
    if (a && b && std::hypot(b->x - a->x, b->y - a->y) > 1)
      away = Eigen::Vector2d(-(b->y - a->y), b->x - a->x).normalized();
    if (plan && a) covered.push_back(box_at({a->x, a->y}, {16, 16}));  // the corner's handle
    std::snprintf(buf, sizeof buf, "%s %.2f m", w.id.c_str(), w.length);
    const ImVec2 size = ImGui::CalcTextSize(buf);
    // The wall under the mouse first: its label shows whatever it covers.
    const LabelBox here = box_at({at->x, at->y}, {size.x + 8, size.y + 4});
    const bool hovered =
        mouse.x >= here.x0 && mouse.x <= here.x1 && mouse.y >= here.y0 && mouse.y <= here.y1;
    wishes.push_back({{at->x, at->y}, {size.x + 8, size.y + 4}, away, hovered ? 1e9 : w.length});
    texts.push_back(buf);
  }
  const auto placed = place_labels(wishes, covered, 1);  // half or one label's extent off
  std::vector<DrawnLabel> out;
  for (size_t i = 0; i < placed.size(); ++i)
    if (placed[i]) out.push_back({texts[i], *placed[i]});
  return out;
}

void ViewTools::draw_dimensions(const ViewState& v, const panels::PanelModel& m, bool plan,
                                const std::vector<LabelBox>& covered) const {
  drawn_.clear();
  if (!m.has_shell && m.wall_spans.empty()) return;
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  auto label = [&](const std::string& text, const LabelBox& b) {
    const ImVec2 p0(float(b.x0), float(b.y0)), p1(float(b.x1), float(b.y1));
    dl->AddRectFilled(p0, p1, IM_COL32(255, 255, 255, 225), 3);
    dl->AddRect(p0, p1, IM_COL32(70, 70, 70, 255), 3);
    dl->AddText(ImVec2(p0.x + 4, p0.y + 2), IM_COL32(20, 20, 20, 255), text.c_str());
  };
  char buf[160];
  if (m.has_shell)
    std::snprintf(buf, sizeof buf,
                  "floor %.2f m2   perimeter %.2f m   ceiling %.2f m   volume %.1f m3",
                  m.floor_area, m.perimeter, m.ceiling_height, m.volume);
  else  // the outline alone: the shell stage gives the height
    std::snprintf(buf, sizeof buf, "floor %.2f m2   perimeter %.2f m   (outline)", m.floor_area,
                  m.perimeter);
  // Centred between the columns of panels at the window's sides; on two
  // lines when one is wider than the space between them.
  double x0 = 0, x1 = v.width;
  for (const LabelBox& b : covered) {
    if (b.x0 < 20) x0 = std::max(x0, b.x1);
    if (b.x1 > v.width - 20) x1 = std::min(x1, b.x0);
  }
  std::string figures_text = buf;
  if (ImGui::CalcTextSize(buf).x + 8 > x1 - x0) {
    const size_t second = figures_text.find("   ", figures_text.find("   ") + 3);
    if (second != std::string::npos) figures_text.replace(second, 3, "\n");
  }
  const ImVec2 size = ImGui::CalcTextSize(figures_text.c_str());
  if (x1 - x0 < size.x + 8) x0 = 0, x1 = v.width;
  const LabelBox figures = box_at({(x0 + x1) / 2, 8 + (size.y + 4) / 2}, {size.x + 8, size.y + 4});
  std::vector<LabelBox> taken = covered;
  taken.push_back(figures);
  drawn_ = place_wall_labels(v, m, plan, std::move(taken));
  for (const DrawnLabel& l : drawn_) label(l.text, l.box);
  label(figures_text, figures);
}

// The segment or object under the mouse in the view (not over a panel, no
// button held): highlighted there, and its row in the lists. Picked again
// when the mouse moves (the pick draws a few pixels only).
void ViewTools::point_at_view(Renderer& r, const panels::PanelModel& m, int width, int height) {
  const ImGuiIO& io = ImGui::GetIO();
  const ImVec2 mouse = io.MousePos;
  const bool over_view = !io.WantCaptureMouse && !io.MouseDown[0] && !io.MouseDown[1] &&
                         mouse.x >= 0 && mouse.y >= 0 && mouse.x < float(width) &&
                         mouse.y < float(height);
  std::string id;
  if (over_view) {
    if (mouse.x == pointed_from_[0] && mouse.y == pointed_from_[1]) return;
    id = r.pick(int(mouse.x), int(mouse.y));
    pointed_from_[0] = mouse.x;
    pointed_from_[1] = mouse.y;
  } else {
    pointed_from_[0] = pointed_from_[1] = -1;
  }
  const bool has_row =
      std::any_of(m.segments.begin(), m.segments.end(),
                  [&](const auto& r) { return r.id == id; }) ||
      std::any_of(m.objects.begin(), m.objects.end(), [&](const auto& r) { return r.id == id; });
  if (!has_row) id.clear();  // the scan itself, or nothing
  if (id == flags_.pointed) return;
  flags_.pointed = id;
  flags_.scroll_to_pointed = !id.empty();
  if (flags_.hovered.empty()) r.set_highlight(id);
}

bool ViewTools::click(Renderer& r, const panels::PanelModel& m, const PlanView* plan, int x, int y,
                      bool shift, bool free) {
  if (shift) return measure(r, m, plan, x, y, free);
  const std::string id = r.pick(x, y);
  if (id_kind(id) != IdKind::kObject) {
    const auto p = r.pick_point(x, y);
    std::string what = id.empty() ? "scan" : id;
    // A wall of the shell says its length (the layout's edge).
    for (const auto& [wall, kind, len] : m.wall_lengths)
      if (wall == id) {
        char buf[64];
        std::snprintf(buf, sizeof buf, " (%.2f m long, %.2f m high)", len, m.ceiling_height);
        what += buf;
      }
    if (!id.empty() || p) flags_.message = what + (p ? " at " + at_text(*p) : "");
    return false;
  }
  Decision current = Decision::kDiscard;
  for (const auto& o : m.objects)
    if (o.id == id) current = o.decision;
  const Decision next = current == Decision::kKeep ? Decision::kDiscard : Decision::kKeep;
  editor_.apply(panels::action::SetDecision{id, next});
  flags_.message = id + ": " + decision_name(next);
  return false;
}

namespace {

// A plan point under the pixel (x, y), snapped to the outline's nearest
// corner within 10 px, else onto its nearest wall within 8 px; `onto` says
// which ("" where the mouse is).
V2 snapped_plan_point(const PlanView& plan, const panels::PlanModel& m, float x, float y,
                      std::string& onto) {
  const V2 q = plan.under(x, y);
  const Ring& r = m.outline;
  const double ppm = std::max(plan.pixels_per_metre(), 1e-9);
  for (size_t i = 0; i < r.size(); ++i)
    if ((r[i] - q).norm() * ppm <= 10) {
      onto = "corner " + std::to_string(i + 1);
      return r[i];
    }
  double best = 8 / ppm;
  V2 at = q;
  for (size_t i = 0; i < r.size(); ++i) {
    const V2 a = r[i], b = r[(i + 1) % r.size()];
    const double len = (b - a).norm();
    if (len < 1e-9) continue;
    const V2 p = a + (b - a) * std::clamp((q - a).dot(b - a) / (len * len), 0.0, 1.0);
    if ((p - q).norm() < best) {
      best = (p - q).norm(), at = p;
      onto = i < m.labels.size() ? m.labels[i] : "a wall";
    }
  }
  return at;
}

}  // namespace

// Shift+click: a first point, then a second one and their distance, split
// into its part along the floor's normal (vertical) and across it; kept
// (the last few) until M clears them.
bool ViewTools::measure(Renderer& r, const panels::PanelModel& m, const PlanView* plan, int x,
                        int y, bool free) {
  // In the plan view, on the floor: a plan's distances are across the room.
  std::string onto;
  std::optional<Vec3> p;
  if (plan && m.plan.valid) {
    const V2 q = free ? plan->under(float(x), float(y))
                      : snapped_plan_point(*plan, m.plan, float(x), float(y), onto);
    p = m.plan.scan(q).cast<float>();
  } else {
    p = r.pick_point(x, y);
  }
  if (!p) {
    flags_.message = "measure: nothing drawn there";
    return false;
  }
  const std::string at = at_text(*p) + (onto.empty() ? "" : " (" + onto + ")");
  if (!from_) {
    from_ = *p;
    flags_.message = "measure from " + at + ": Shift+click the second point";
    return true;  // the overlay changes
  }
  const Vec3 d = *p - *from_;
  measurements_.push_back({*from_, *p});
  if (measurements_.size() > kKeptMeasurements) measurements_.erase(measurements_.begin());
  from_.reset();
  const Scene& sc = r.scene();
  const Vec3 up = sc.has_floor ? Vec3(sc.floor.normal.cast<float>()) : Vec3::UnitY();
  const float v = std::abs(d.dot(up)), h = std::sqrt(std::max(d.squaredNorm() - v * v, 0.0f));
  char buf[160];
  std::snprintf(buf, sizeof buf, "distance %.3f m (across %.3f m, vertical %.3f m) to %s; M clears",
                double(d.norm()), double(h), double(v), at.c_str());
  flags_.message = buf;
  return true;
}

// The measuring points and the lines between them, over the scene (not framed).
void ViewTools::add_measure_overlay(Scene& scene) const {
  if (measurements_.empty() && !from_) return;
  DrawItem it;
  it.kind = DrawItem::Kind::kLines;
  it.key = "measure";
  const float r = 0.05f;
  auto seg = [&](const Vec3& a, const Vec3& b) {
    it.indices.push_back(uint32_t(it.positions.size()));
    it.positions.push_back(a);
    it.indices.push_back(uint32_t(it.positions.size()));
    it.positions.push_back(b);
    it.colors.insert(it.colors.end(), 2, Rgba{220, 30, 30, 255});
  };
  auto cross = [&](const Vec3& p) {
    for (int k = 0; k < 3; ++k) seg(p - r * Vec3::Unit(k), p + r * Vec3::Unit(k));
  };
  for (const Measurement& mm : measurements_) {
    cross(mm.a), cross(mm.b);
    seg(mm.a, mm.b);
  }
  if (from_) cross(*from_);
  stamp(it);
  scene.items.push_back(std::move(it));
}

void ViewTools::draw_measurements(const ViewState& v) const {
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  for (const Measurement& mm : measurements_) {
    const auto at = on_screen(v, ((mm.a + mm.b) / 2).cast<double>());
    if (!at) continue;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f m", double((mm.b - mm.a).norm()));
    const ImVec2 size = ImGui::CalcTextSize(buf);
    const ImVec2 p0(at->x - size.x / 2 - 3, at->y - size.y - 4),
        p1(at->x + size.x / 2 + 3, at->y - 2);
    dl->AddRectFilled(p0, p1, IM_COL32(255, 255, 255, 230), 2);
    dl->AddText(ImVec2(p0.x + 3, p0.y + 1), IM_COL32(200, 20, 20, 255), buf);
  }
}

}  // namespace holo::view
