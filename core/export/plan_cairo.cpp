// The floor plan drawn with cairo onto an A4 landscape page, one drawing for
// both SVG and PDF: walls with their thickness, openings (a door's leaf and
// swing, a window's panes), a dimension line along every wall, each room's
// area and ceiling height, a scale bar and a title block. Text goes through
// cairo's toy font API (fontconfig; DejaVu Sans is installed with the
// project): SVG output carries the glyphs as outlines, PDF embeds the font.
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "error.h"
#include "io/atomic_file.h"
#include "label_layout.h"
#include "plan_module.h"

namespace holo {
namespace {

constexpr double kPt = 72.0 / 25.4;           // points per millimetre
constexpr double kPageW = 297, kPageH = 210;  // mm, A4 landscape
constexpr double kMargin = 10, kTitleH = 24;  // mm
constexpr double kDimOffset = 0.45;           // m outside the wall's outer face
constexpr double kPi = 3.14159265358979323846;

// The drawing's frame: plan metres to page millimetres at 1:scale, turned so
// that the room's longest wall runs along the page (the DXF keeps the plan's
// own frame, where it overlays the scan).
struct Frame {
  double scale = 50;  // 1:scale
  double turn = 0;    // radians, counter-clockwise
  V2 centre_m = V2::Zero(), centre_mm = V2::Zero();
  V2 turned(const V2& m) const {
    const double c = std::cos(turn), s = std::sin(turn);
    return {c * m.x() - s * m.y(), s * m.x() + c * m.y()};
  }
  V2 mm(const V2& m) const {
    const V2 d = (turned(m) - centre_m) * (1000.0 / scale);
    return {centre_mm.x() + d.x(), centre_mm.y() - d.y()};  // page y runs down
  }
  double len(double metres) const { return metres * 1000.0 / scale; }
};

// The turn (within 45 degrees either way) that lays the first room's longest wall
// level or upright.
double turn_for(const FloorPlan& plan) {
  if (plan.rooms.empty()) return 0;
  const PlanWall* longest = nullptr;
  for (const auto& w : plan.rooms[0].walls)
    if (!longest || w.length > longest->length) longest = &w;
  if (!longest || longest->length <= 0) return 0;
  const V2 d = longest->b - longest->a;
  return -std::remainder(std::atan2(d.y(), d.x()), kPi / 2);
}

// The smallest usual scale at which the rooms, their wall bands and their
// dimension lines fit the page above the title block.
Frame frame_for(const FloorPlan& plan) {
  Frame f;
  f.turn = turn_for(plan);
  V2 lo(1e18, 1e18), hi(-1e18, -1e18);
  for (const auto& r : plan.rooms)
    for (const V2& q : r.outline) lo = lo.cwiseMin(f.turned(q)), hi = hi.cwiseMax(f.turned(q));
  if (plan.rooms.empty()) lo = hi = V2::Zero();
  const double reach = plan.wall_thickness + kDimOffset + 0.35;
  lo -= V2::Constant(reach);
  hi += V2::Constant(reach);
  const double avail_w = kPageW - 2 * kMargin, avail_h = kPageH - 2 * kMargin - kTitleH - 4;
  f.centre_m = (lo + hi) / 2;
  f.centre_mm = V2(kPageW / 2, kMargin + avail_h / 2);
  for (double s : {10.0, 20.0, 25.0, 50.0, 75.0, 100.0, 150.0, 200.0, 250.0, 500.0, 1000.0}) {
    f.scale = s;
    if (f.len(hi.x() - lo.x()) <= avail_w && f.len(hi.y() - lo.y()) <= avail_h) break;
  }
  return f;
}

class Painter {
 public:
  Painter(cairo_t* cr, const FloorPlan& plan) : cr_(cr), plan_(plan), f_(frame_for(plan)) {
    cairo_scale(cr_, kPt, kPt);  // user units: millimetres
    cairo_select_font_face(cr_, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_line_join(cr_, CAIRO_LINE_JOIN_MITER);
  }

  void paint() {
    cairo_set_source_rgb(cr_, 1, 1, 1);
    cairo_paint(cr_);
    for (const auto& r : plan_.rooms) room_fill(r);
    for (const auto& r : plan_.rooms) wall_band(r);
    for (const auto& o : plan_.openings) opening(o);
    for (const auto& r : plan_.rooms)
      for (const auto& w : r.walls) dimension(r, w);
    for (const auto& r : plan_.rooms) room_text(r);
    place_and_draw_texts();
    scale_bar();
    title_block();
  }

 private:
  void move(const V2& m) { cairo_move_to(cr_, f_.mm(m).x(), f_.mm(m).y()); }
  void line(const V2& m) { cairo_line_to(cr_, f_.mm(m).x(), f_.mm(m).y()); }
  void ring_path(const Ring& r) {
    move(r[0]);
    for (size_t i = 1; i < r.size(); ++i) line(r[i]);
    cairo_close_path(cr_);
  }
  void grey(double g) { cairo_set_source_rgb(cr_, g, g, g); }

  // A text of the drawing placed with the others (label_layout.h) so that
  // none covers another: a wall's length and name move off its dimension
  // line (along `away`, page mm) or, with no room, are left out, the
  // shortest walls' first; a room's figures (`must`) stay where they are.
  struct PageText {
    std::string s;
    V2 at;
    double size, angle, grey;
    V2 away = V2::Zero();
    double priority = 0;
    bool must = false;
  };
  void queue(PageText t) { queued_.push_back(std::move(t)); }

  void place_and_draw_texts() {
    std::vector<LabelWish> wishes;
    for (const PageText& t : queued_) {
      cairo_save(cr_);
      cairo_set_font_size(cr_, t.size);
      cairo_text_extents_t e;
      cairo_text_extents(cr_, t.s.c_str(), &e);
      cairo_restore(cr_);
      // The turned text's upright box, with a little air round it.
      const double c = std::abs(std::cos(t.angle)), sn = std::abs(std::sin(t.angle));
      const double w = e.width + 0.6, h = t.size + 0.4;
      wishes.push_back(
          {t.at, V2(w * c + h * sn, w * sn + h * c), t.away, t.must ? 1e12 : t.priority});
    }
    const auto placed = place_labels(wishes, {});
    for (size_t i = 0; i < queued_.size(); ++i) {
      const PageText& t = queued_[i];
      if (!placed[i] && !t.must) continue;
      grey(t.grey);
      text(t.s,
           placed[i] ? V2((placed[i]->x0 + placed[i]->x1) / 2, (placed[i]->y0 + placed[i]->y1) / 2)
                     : t.at,
           t.size, t.angle);
    }
    queued_.clear();
  }

  // Text of `size` mm centred at page point p (mm), turned by `angle` radians.
  void text(const std::string& s, const V2& p, double size, double angle = 0) {
    cairo_save(cr_);
    cairo_set_font_size(cr_, size);
    cairo_text_extents_t e;
    cairo_text_extents(cr_, s.c_str(), &e);
    cairo_translate(cr_, p.x(), p.y());
    cairo_rotate(cr_, angle);
    cairo_move_to(cr_, -(e.width / 2 + e.x_bearing), -(e.height / 2 + e.y_bearing));
    cairo_show_text(cr_, s.c_str());
    cairo_restore(cr_);
  }

  void room_fill(const PlanRoom& r) {
    ring_path(r.outline);
    grey(0.94);
    cairo_fill(cr_);
  }

  // The wall band: between the outline (the walls' inner faces, what the
  // scan saw) and the outline grown by the walls' thickness.
  void wall_band(const PlanRoom& r) {
    ring_path(r.outline);
    Ring outer = offset_ring(r.outline, plan_.wall_thickness);
    std::reverse(outer.begin(), outer.end());
    ring_path(outer);
    cairo_set_fill_rule(cr_, CAIRO_FILL_RULE_EVEN_ODD);
    grey(0.2);
    cairo_fill(cr_);
    cairo_set_fill_rule(cr_, CAIRO_FILL_RULE_WINDING);
    // Walls no scan saw (gap-N: the layout's inference) in a lighter grey.
    const Ring grown = offset_ring(r.outline, plan_.wall_thickness);
    const size_t n = r.outline.size();
    for (size_t i = 0; i < n && r.walls.size() == n; ++i) {
      if (r.walls[i].kind != EdgeKind::kGap) continue;
      move(r.outline[i]);
      line(r.outline[(i + 1) % n]);
      line(grown[(i + 1) % n]);
      line(grown[i]);
      cairo_close_path(cr_);
      grey(0.68);
      cairo_fill(cr_);
    }
  }

  // Away from the room the opening is in (its ends may run either way).
  V2 outwards(const PlanOpening& o) const {
    const V2 d = (o.b - o.a).normalized(), mid = (o.a + o.b) / 2;
    const V2 right(d.y(), -d.x());
    // Openings are in the first room's walls (the layout finds them there).
    if (!plan_.rooms.empty() && point_in_ring(plan_.rooms[0].outline, mid + 0.05 * right))
      return -right;
    return right;
  }

  // A door: the gap in the band, its leaf open at right angles into the room
  // and the quarter circle it swings through. A window: the gap with two
  // panes along the wall.
  void opening(const PlanOpening& o) {
    const V2 out = outwards(o);
    const double t = plan_.wall_thickness;
    move(o.a);
    line(o.b);
    line(o.b + t * out);
    line(o.a + t * out);
    cairo_close_path(cr_);
    cairo_set_source_rgb(cr_, 1, 1, 1);
    cairo_fill(cr_);
    cairo_set_line_width(cr_, 0.25);
    grey(0.1);
    if (o.door) {
      const V2 leaf_end = o.a - o.width * out;  // hinged at a, opening into the room
      move(o.a);
      line(leaf_end);
      cairo_stroke(cr_);
      const V2 c = f_.mm(o.a);
      const V2 from = f_.mm(leaf_end) - c, to = f_.mm(o.b) - c;
      double a0 = std::atan2(from.y(), from.x()), a1 = std::atan2(to.y(), to.x());
      // The short way round (a quarter turn).
      if (std::remainder(a1 - a0, 2 * kPi) < 0) std::swap(a0, a1);
      cairo_new_sub_path(cr_);
      cairo_arc(cr_, c.x(), c.y(), f_.len(o.width), a0, a1);
      cairo_set_line_width(cr_, 0.15);
      cairo_stroke(cr_);
    } else {
      for (double k : {0.33, 0.67}) {
        move(o.a + k * t * out);
        line(o.b + k * t * out);
      }
      cairo_stroke(cr_);
      move(o.a);
      line(o.a + t * out);
      move(o.b);
      line(o.b + t * out);
      cairo_stroke(cr_);
    }
  }

  // A dimension line parallel to the wall, outside it: extension lines from
  // the wall's outer face, ticks at the ends, the length above the line and
  // the wall's label below it.
  void dimension(const PlanRoom& room, const PlanWall& w) {
    if (w.length < 0.05) return;
    const V2 d = (w.b - w.a) / w.length;
    V2 out(d.y(), -d.x());
    double at = plan_.wall_thickness + kDimOffset;
    // A wall shared with another room: dimensioned by the first room only,
    // inside it, not across the other one.
    const V2 beyond = (w.a + w.b) / 2 + (plan_.wall_thickness + 0.2) * out;
    for (const auto& other : plan_.rooms)
      if (&other != &room && point_in_ring(other.outline, beyond)) {
        if (&room != &plan_.rooms[0]) return;
        out = -out;
        at = kDimOffset;
        break;
      }
    const V2 a = w.a + at * out, b = w.b + at * out;
    cairo_set_line_width(cr_, 0.18);
    grey(0.25);
    const double from = at - kDimOffset + 0.05;  // off the wall's face, this side
    move(w.a + from * out);
    line(a + 0.1 * out);
    move(w.b + from * out);
    line(b + 0.1 * out);
    move(a);
    line(b);
    cairo_stroke(cr_);
    cairo_set_line_width(cr_, 0.35);
    const double tick = 0.08;
    for (const V2& e : {a, b}) {
      move(e - tick * (d + out));
      line(e + tick * (d + out));
    }
    cairo_stroke(cr_);
    // Readable from below or from the right, as drawings are read.
    const V2 pa = f_.mm(a), pb = f_.mm(b);
    double angle = std::atan2(pb.y() - pa.y(), pb.x() - pa.x());
    if (angle > kPi / 2 + 1e-9) angle -= kPi;
    if (angle <= -kPi / 2 + 1e-9) angle += kPi;
    const V2 page_out = (f_.mm(a + out) - pa).normalized();  // away from the room, on the page
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", w.length);
    // Lengths before names: a drawing is read for its lengths.
    queue({buf, (pa + pb) / 2 + 1.6 * page_out, 2.6, angle, 0.05, page_out, 1000 + w.length});
    if (!w.label.empty())
      queue({w.label, (pa + pb) / 2 - 1.6 * page_out, 1.8, angle, 0.45, page_out, w.length});
  }

  void room_text(const PlanRoom& r) {
    V2 c = V2::Zero();  // the outline's area centroid
    double a2 = 0;
    for (size_t i = 0; i < r.outline.size(); ++i) {
      const V2 &p = r.outline[i], &q = r.outline[(i + 1) % r.outline.size()];
      const double cr = p.x() * q.y() - q.x() * p.y();
      a2 += cr;
      c += (p + q) * cr;
    }
    if (std::abs(a2) > 1e-12) c /= 3 * a2;
    const V2 at = f_.mm(c);
    char area[48], height[48];
    std::snprintf(area, sizeof area, "%.2f m\u00b2", r.area);
    std::snprintf(height, sizeof height, "ceiling %.2f m", plan_.ceiling_height);
    queue({r.id, at + V2(0, -4.5), 3.2, 0, 0.05, V2::Zero(), 0, true});
    queue({area, at, 3.2, 0, 0.05, V2::Zero(), 0, true});
    queue({height, at + V2(0, 4.5), 2.4, 0, 0.3, V2::Zero(), 0, true});
  }

  // Alternating bars of a round length (1, 2 or 5 times a power of ten
  // metres) about a fifth of the page wide.
  void scale_bar() {
    double unit = 0.1;
    for (double u : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0})
      if (f_.len(u) * 4 <= 60) unit = u;
    const double x0 = kMargin, y0 = kPageH - kMargin - 6, h = 1.6, step = f_.len(unit);
    cairo_set_line_width(cr_, 0.2);
    for (int i = 0; i < 4; ++i) {
      cairo_rectangle(cr_, x0 + i * step, y0, step, h);
      grey(i % 2 ? 1.0 : 0.1);
      cairo_fill_preserve(cr_);
      grey(0.1);
      cairo_stroke(cr_);
    }
    char buf[24];
    for (int i = 0; i <= 4; i += 2) {
      std::snprintf(buf, sizeof buf, i == 4 ? "%g m" : "%g", i * unit);
      text(buf, V2(x0 + i * step, y0 + h + 2.6), 2.2);
    }
  }

  void title_block() {
    const double w = 110, x = kPageW - kMargin - w, y = kPageH - kMargin - kTitleH;
    cairo_set_line_width(cr_, 0.35);
    grey(0.1);
    cairo_rectangle(cr_, x, y, w, kTitleH);
    cairo_stroke(cr_);
    double area = 0, perimeter = 0;
    for (const auto& r : plan_.rooms) area += r.area, perimeter += r.perimeter;
    char scale[32], figures[96];
    std::snprintf(scale, sizeof scale, "1:%.0f  (A4)", f_.scale);
    std::snprintf(figures, sizeof figures, "floor %.2f m\u00b2   perimeter %.2f m   ceiling %.2f m",
                  area, perimeter, plan_.ceiling_height);
    const double cx = x + w / 2;
    text(plan_.title, V2(cx, y + 5), 3.4);
    text(figures, V2(cx, y + 11), 2.4);
    text("floor plan, metres   scale " + std::string(scale), V2(cx, y + 16), 2.2);
    text(plan_.date + "   holorecon   (light grey walls: not seen, inferred)", V2(cx, y + 20.5),
         2.2);
  }

  cairo_t* cr_;
  const FloorPlan& plan_;
  Frame f_;
  std::vector<PageText> queued_;  // texts placed together at the end (place_and_draw_texts)
};

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

// Drawn into memory, then written atomically: a failed export never leaves
// half a file over the user's previous one.
void draw_plan(const FloorPlan& plan, const std::string& path, bool pdf) {
  std::string bytes;
  cairo_surface_t* s =
      pdf ? cairo_pdf_surface_create_for_stream(append, &bytes, kPageW * kPt, kPageH * kPt)
          : cairo_svg_surface_create_for_stream(append, &bytes, kPageW * kPt, kPageH * kPt);
  if (pdf) {
    // The date on the plan, not the time of writing: the same plan, the same file.
    const std::string when = plan.date + "T00:00:00Z";
    cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATE_DATE, when.c_str());
    cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_TITLE, plan.title.c_str());
    cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, "holorecon");
  }
  cairo_t* cr = cairo_create(s);
  Painter(cr, plan).paint();
  const cairo_status_t drawn = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(s);
  const cairo_status_t finished = cairo_surface_status(s);
  cairo_surface_destroy(s);
  if (drawn != CAIRO_STATUS_SUCCESS || finished != CAIRO_STATUS_SUCCESS)
    throw Error(path + ": could not draw the floor plan (" +
                cairo_status_to_string(drawn != CAIRO_STATUS_SUCCESS ? drawn : finished) + ")");
  write_file_atomic(path, bytes);
}

}  // namespace holo
