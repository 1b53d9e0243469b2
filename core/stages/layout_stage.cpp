#include "layout_stage.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "align_stage.h"
#include "colours.h"
#include "display.h"
#include "downsample_stage.h"
#include "enum_names.h"
#include "floor_stage.h"
#include "ids.h"
#include "layout/apply_layout_edits.h"
#include "layout/openings.h"
#include "layout/room_cells.h"
#include "layout/short_walls.h"
#include "mesh/concave_outline.h"
#include "outline_stage.h"
#include "scan_frame_json.h"
#include "stage.h"
#include "walls_stage.h"

namespace holo {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// The height band of the room: floor to ceiling (or the scan's top).
struct Heights {
  double floor = 0, top = 0;
};

Heights room_heights(const PointCloud& down, const FloorOut& fl, const LayoutOptions& o) {
  Heights h;
  h.floor = fl.floor->level();
  if (fl.ceiling) {
    h.top = fl.ceiling->level();
  } else {
    std::vector<float> ys;
    for (const Vec3& p : down.positions) ys.push_back(p.y());
    const size_t k = std::min(ys.size() - 1, size_t(double(ys.size()) * o.top_share));
    std::nth_element(ys.begin(), ys.begin() + long(k), ys.end());
    h.top = ys[k];
  }
  return h;
}

// The vertical surfaces of the room seen from above (and their indices).
std::vector<WallPoint> wall_points(const PointCloud& down, const Heights& h,
                                   std::vector<uint32_t>& index, const LayoutOptions& o) {
  const double sin_n = std::sin(o.wall_angle * kDeg);
  std::vector<WallPoint> out;
  for (size_t i = 0; i < down.size(); ++i) {
    const Vec3& q = down.positions[i];
    const Vec3& n = down.normals[i];
    if (std::abs(n.y()) > sin_n || q.y() < h.floor + o.wall_margin || q.y() > h.top - o.wall_margin)
      continue;
    const V2 n2 = V2(n.x(), n.z()).normalized();
    out.push_back({V2(q.x(), q.z()), n2, q.y() - h.floor});
    index.push_back(uint32_t(i));
  }
  return out;
}

LineOptions line_options(const LayoutOptions& o, const Heights& h) {
  LineOptions l = o.lines;
  l.snap_angle = o.snap_angle;
  l.snap_offset = o.snap_offset;
  l.merge_distance = o.merge_distance;
  l.near = o.near;
  l.max_gap = o.max_gap;
  l.evidence_points = o.evidence_points;
  l.evidence_support = o.evidence_support;
  l.high_from = h.top - h.floor - o.high_band;
  return l;
}

// Every candidate line: detected walls (excluded ones kept, with no evidence),
// lines of the vertical surfaces, the footprint's edges.
std::vector<LayoutLine> candidate_lines(const std::vector<Segment>& walls, const Ring& footprint,
                                        const std::vector<WallPoint>& pts, const LineOptions& lo,
                                        const StageContext& ctx, std::vector<V2>& directions,
                                        const std::vector<V2>& low,
                                        std::vector<ExtentBand>& extent) {
  std::vector<LayoutLine> lines;
  std::vector<std::pair<V2, double>> weighted;
  for (const Segment& w : walls) {
    LayoutLine l;
    l.source = LayoutLine::Source::kWall;
    l.wall = w.id;
    l.point = 0.5 * (w.start + w.end);
    l.dir = V2(-w.plane.normal.z(), w.plane.normal.x()).normalized();
    l.excluded = ctx.inputs.excluded.count(w.id) > 0;
    l.support = w.length;
    if (!l.excluded) weighted.emplace_back(l.dir, w.length);
    lines.push_back(l);
  }
  directions = dominant_directions(weighted, pts, lo);
  extent = room_extent(low, directions, lo.extent_trim, lo);
  for (auto& l : evidence_lines(pts, directions, lo)) lines.push_back(l);
  for (auto& l : footprint_lines(footprint, directions, lo, extent)) lines.push_back(l);
  return regularize(std::move(lines), directions, pts, lo);
}

constexpr EnumName<LayoutLine::Source> kSources[] = {
    {LayoutLine::Source::kWall, "wall"},
    {LayoutLine::Source::kEvidence, "vertical surfaces"},
    {LayoutLine::Source::kFootprint, "footprint"},
    {LayoutLine::Source::kWallEnd, "wall end"}};

// The room the shell closes: the one the wearer stood in (HoloLens), else the largest.
size_t primary_room(const CellRooms& cr, const std::optional<V2>& head) {
  if (head)
    for (size_t i = 0; i < cr.rooms.size(); ++i)
      if (point_in_ring(cr.rooms[i].polygon, *head)) return i;
  return 0;
}

// Walls keep their ids across runs (wall_ids.h): a layout wall's fresh
// number comes after the highest one, not after how many there are.
size_t highest_wall_number(const std::vector<Segment>& walls) {
  size_t n = 0;
  for (const Segment& w : walls) n = std::max(n, size_t(id_number(w.id)));
  return n;
}

// Edge labels: a detected wall's id; a wall seen only from above gets the next
// wall-N; where nothing was seen, gap-N.
void label_edges(const RoomShape& room, const std::vector<LayoutLine>& lines, size_t walls,
                 double edge_seen, LayoutOut& out) {
  std::map<int, std::string> by_line;
  size_t next_wall = walls, next_gap = 0;
  for (size_t i = 0; i < room.polygon.size(); ++i) {
    const int li = room.line[i];
    const V2 a = room.polygon[i], b = room.polygon[(i + 1) % room.polygon.size()];
    OutlineEdge e;
    if (li >= 0) {
      const LayoutLine& l = lines[size_t(li)];
      e.seen = l.seen_share(std::min(l.t_of(a), l.t_of(b)), std::max(l.t_of(a), l.t_of(b)));
    }
    e.kind = EdgeKind::kWall;
    if (li >= 0 && !lines[size_t(li)].wall.empty() && !lines[size_t(li)].excluded)
      e.label = lines[size_t(li)].wall;
    else if (li >= 0 && e.seen >= edge_seen && by_line.count(li))
      e.label = by_line[li];
    else if (li >= 0 && e.seen >= edge_seen)
      e.label = by_line[li] = make_id(IdKind::kWall, ++next_wall);
    else
      e.label = make_id(IdKind::kGap, ++next_gap), e.kind = EdgeKind::kGap;
    out.edges.push_back(e);
  }
}

// A corner is seen when the walls on both sides of it were seen next to it.
void mark_corners(const RoomShape& room, const std::vector<LayoutLine>& lines,
                  const LayoutOptions& o, LayoutOut& out) {
  const size_t n = room.polygon.size();
  auto seen_near = [&](size_t edge, const V2& corner, const V2& other) {
    const int li = room.line[edge];
    if (li < 0 || out.edges[edge].kind == EdgeKind::kGap) return false;
    const LayoutLine& l = lines[size_t(li)];
    const double tc = l.t_of(corner), to = l.t_of(other);
    const double t1 = tc + std::clamp(to - tc, -o.corner_reach, o.corner_reach);
    return l.seen_share(std::min(tc, t1), std::max(tc, t1)) >= o.corner_seen;
  };
  for (size_t i = 0; i < n; ++i) {
    const size_t before = (i + n - 1) % n;
    const V2 c = room.polygon[i];
    out.corner_seen.push_back(seen_near(before, c, room.polygon[before]) &&
                              seen_near(i, c, room.polygon[(i + 1) % n]));
  }
}

// An edited outline's gap or drawn edge that lies on a seen wall's line (a
// wall moved or drawn onto it, the half of a wall a corner was inserted in)
// is that wall: its name and seen share, not "gap-N" (a wall the scan never
// saw) or "edit-N". On the line: parallel within 5 deg, both ends within
// `near` of it (layout.near, as the automatic outline's walls are), and seen
// along at least edge_seen of it (as label_edges asks).
void name_edges_on_seen_walls(LayoutOut& out, double near, const LayoutOptions& o) {
  const double parallel = std::sin(o.edge_parallel * kDeg);
  const size_t n = out.polygon.size();
  for (size_t i = 0; i < n; ++i) {
    OutlineEdge& e = out.edges[i];
    if (e.kind != EdgeKind::kGap && e.kind != EdgeKind::kDrawn) continue;
    const V2 a = out.polygon[i], b = out.polygon[(i + 1) % n];
    const V2 d = (b - a).normalized();
    for (const LayoutLine& l : out.lines) {
      if (l.wall.empty() || l.excluded ||
          std::abs(d.x() * l.dir.y() - d.y() * l.dir.x()) > parallel)
        continue;
      if (std::abs(l.offset_of(a)) > near || std::abs(l.offset_of(b)) > near) continue;
      const double seen =
          l.seen_share(std::min(l.t_of(a), l.t_of(b)), std::max(l.t_of(a), l.t_of(b)));
      if (seen < o.edge_seen) continue;
      e = {l.wall, EdgeKind::kWall, seen};
      break;
    }
  }
}

// The technician's corrections over the automatic outline (layout_edits.h):
// their points from the scan frame to the aligned one, on the floor; the
// openings kept by where they are and put back on the nearest wall.
void apply_edits(const PipelineData& in, LayoutOut& out, const StageContext& ctx, double near,
                 const LayoutOptions& o) {
  const AlignOut& al = in.get<AlignOut>();
  const Plane floor = al.to_scan(in.get<FloorOut>().floor->plane);
  const double y = std::abs(floor.normal.y()) > 1e-6 ? -floor.d / floor.normal.y() : 0;
  auto aligned = [&](const Eigen::Vector2d& xz) {
    const Vec3d a = al.to_aligned_frame(Vec3d(xz.x(), y, xz.y()));
    return V2(a.x(), a.z());
  };
  EditableOutline eo{out.polygon, out.edges, out.corner_seen, {}, o.edits};
  for (const Opening& op : out.openings) {
    const V2 a = out.polygon[op.edge], b = out.polygon[(op.edge + 1) % out.polygon.size()];
    eo.openings.push_back({op.id, op.kind, a + (b - a).normalized() * (op.offset + op.width / 2),
                           op.width, op.sill, op.head});
  }
  std::vector<PlacedEdit> placed;
  for (const LayoutEdit& e : ctx.inputs.layout_edits)
    placed.push_back({e, aligned(e.at), aligned(e.to)});
  {
    const Ring fp = to_ring(in.get<OutlineOut>().footprint[0]);
    V2 lo = fp[0], hi = fp[0];
    for (const V2& q : fp) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    check_edit_reach(placed, lo, hi);
  }
  out.edit_results = apply_layout_edits(eo, placed);
  for (size_t i = 0; i < out.edit_results.size(); ++i)
    if (!out.edit_results[i].empty())
      ctx.warn("layout edit " + std::to_string(i + 1) + " (" +
               layout_edit_name(ctx.inputs.layout_edits[i].op) +
               ") skipped: " + out.edit_results[i]);
  out.polygon = eo.polygon;
  out.edges = eo.edges;
  out.corner_seen = eo.corner_seen;
  out.rooms[0].polygon = eo.polygon;
  out.rooms[0].area = signed_area(eo.polygon);
  name_edges_on_seen_walls(out, near, o);  // before the openings take their walls' names
  out.openings.clear();
  for (const auto& op : eo.openings) {
    size_t edge = 0;
    double offset = 0;
    if (!place_opening(out.polygon, op.centre, op.width, edge, offset, o.edits.opening_reach)) {
      ctx.warn(op.id + " no longer fits a wall of the edited outline: left out");
      continue;
    }
    out.openings.push_back(
        {op.id, op.kind, out.edges[edge].label, edge, offset, op.width, op.sill, op.head});
  }
}

// The room cells' options: their finer rules (layout.cells), and the ones
// the layout's other steps share.
CellOptions cell_options(const LayoutOptions& o) {
  CellOptions co = o.cells;
  co.cell = o.cell;
  co.margin = o.margin;
  co.boundary_cost = o.boundary_cost;
  co.corner_cost = o.corner_cost;
  co.min_room_area = o.min_room_area;
  co.merge_distance = o.merge_distance;
  co.shadow_depth = o.shadow_depth;
  co.eye_height = o.eye_height;
  co.widest_door = o.widest_door;
  co.well_past = o.well_past;
  co.min_step = o.min_step;
  return co;
}

// Where the scan saw the room: the surfaces from just under the floor to
// layout.low_band above it (`low`), and those to layout.foot_height above it
// (`feet`: the floor, the feet of walls and furniture).
void near_floor(const PointCloud& down, const Heights& h, const LayoutOptions& o,
                std::vector<V2>& low, std::vector<V2>& feet) {
  for (const Vec3& q : down.positions) {
    if (q.y() <= h.floor - o.below_floor) continue;
    if (q.y() < h.floor + o.low_band) low.emplace_back(q.x(), q.z());
    if (q.y() < h.floor + o.foot_height) feet.emplace_back(q.x(), q.z());
  }
}

// The outline of the surfaces near the floor: the room's own evidence, its
// points snapped to cells as the footprint's are (outline.cell is a fifth of
// outline.alpha), coarser as the downsample (`k`) is; made only when asked.
FeetOutline feet_outline(const std::vector<V2>& feet, double k, const LayoutOptions& o) {
  constexpr double kAlphaCells = 5;
  return [&feet, k, &o] {
    return concave_outline(feet, k * o.foot_alpha / kAlphaCells, k * o.foot_alpha);
  };
}

void run_layout(const PipelineData& in, const LayoutOptions& o, LayoutOut& out,
                const StageContext& ctx) {
  const FloorOut& fl = in.get<FloorOut>();
  if (!fl.floor) ctx.fail("no floor was found, so the room has no outline (see floor.min_area)");
  const OutlineOut& ol = in.get<OutlineOut>();
  if (ol.footprint.empty()) ctx.fail("no footprint (outline stage) to find the room in");
  const PointCloud& down = in.get<DownsampleOut>().cloud;
  const Heights h = room_heights(down, fl, o);
  const std::vector<WallPoint> pts = wall_points(down, h, out.wall_points, o);
  const LineOptions lo = line_options(o, h);
  const Ring footprint = to_ring(ol.footprint[0]);
  const auto& walls = in.get<WallsOut>().walls;
  std::vector<V2> low, feet;
  near_floor(down, h, o, low, feet);
  std::vector<ExtentBand> extent;
  out.lines = candidate_lines(walls, footprint, pts, lo, ctx, out.directions, low, extent);
  // Where the wearer stood: a HoloLens scan's origin (floor stage).
  const std::optional<V2> viewpoint =
      fl.head_at_origin() ? std::optional<V2>(V2(fl.head.x(), fl.head.z())) : std::nullopt;
  out.eye_height = o.eye_height;
  out.edits = o.edits;
  extend_to_walls(extent, out.directions, out.lines, viewpoint, o.eye_height, lo);
  ctx.step(0.3);
  CellRooms cr;
  try {
    cr = choose_rooms(out.lines, footprint, cell_options(o), viewpoint, extent,
                      feet_outline(feet, in.get<DownsampleOut>().coarsening, o));
  } catch (const StageError&) {
    throw;
  } catch (const Error& e) {
    ctx.fail(e.what());
  }
  ctx.step(0.8);
  out.cells = cr.cells;
  out.flips = cr.flips;
  for (RoomShape& room : cr.rooms) merge_short_walls(room, o.min_wall);
  const size_t primary = primary_room(cr, viewpoint);
  std::swap(cr.rooms[0], cr.rooms[primary]);
  for (size_t i = 0; i < cr.rooms.size(); ++i)
    out.rooms.push_back({make_id(IdKind::kRoom, i + 1), cr.rooms[i].polygon, cr.rooms[i].area});
  const RoomShape& room = cr.rooms[0];
  out.polygon = room.polygon;
  label_edges(room, out.lines, highest_wall_number(walls), o.edge_seen, out);
  mark_corners(room, out.lines, o, out);
  out.openings = find_openings(out.polygon, out.edges, pts, h.top - h.floor, lo.near, o.openings);
  if (!ctx.inputs.layout_edits.empty()) apply_edits(in, out, ctx, lo.near, o);
  size_t gaps = 0;
  for (const OutlineEdge& e : out.edges) gaps += e.kind == EdgeKind::kGap;
  if (gaps) ctx.warn(std::to_string(gaps) + " edge(s) of the outline follow no seen wall (gap-N)");
  if (cr.rooms.size() > 1)
    ctx.warn(std::to_string(cr.rooms.size() - 1) +
             " more room(s) seen through doors or openings: closed only room-1");
}

// A point of the floor polygon back in the scan frame, as JSON.
nlohmann::json at_floor(const Pipeline& p, const V2& q) {
  return vec_json(floor_point_in_scan(p, q));
}

nlohmann::json ring_json(const Pipeline& p, const Ring& r) {
  nlohmann::json j = nlohmann::json::array();
  for (const V2& q : r) j.push_back(at_floor(p, q));
  return j;
}

void report_layout(const Pipeline& p, const LayoutOut& out, nlohmann::json& j) {
  nlohmann::json walls = nlohmann::json::array(), corners = nlohmann::json::array();
  const size_t n = out.polygon.size();
  for (size_t i = 0; i < n; ++i) {
    walls.push_back({{"label", out.edges[i].label},
                     {"length_m", out.edge_length(i)},
                     {"seen_share", out.edges[i].seen},
                     {"start", at_floor(p, out.polygon[i])},
                     {"end", at_floor(p, out.polygon[(i + 1) % n])}});
    corners.push_back({{"at", at_floor(p, out.polygon[i])},
                       {"seen", bool(out.corner_seen[i])},
                       {"how", out.corner_seen[i] ? "two seen walls meet" : "inferred"}});
  }
  nlohmann::json rooms = nlohmann::json::array(), openings = nlohmann::json::array();
  for (const auto& r : out.rooms)
    rooms.push_back({{"id", r.id},
                     {"area_m2", r.area},
                     {"corners", r.polygon.size()},
                     {"outline", ring_json(p, r.polygon)}});
  for (const auto& o : out.openings)
    openings.push_back({{"id", o.id},
                        {"wall", o.wall},
                        {"offset_m", o.offset},
                        {"width_m", o.width},
                        {"sill_m", o.sill},
                        {"head_m", o.head}});
  nlohmann::json edits = nlohmann::json::array();
  for (size_t i = 0; i < out.edit_results.size() && i < p.inputs().layout_edits.size(); ++i)
    edits.push_back({{"op", layout_edit_name(p.inputs().layout_edits[i].op)},
                     {"applied", out.edit_results[i].empty()},
                     {"why_not", out.edit_results[i]}});
  nlohmann::json cand = nlohmann::json::array();
  for (const LayoutLine& l : out.lines)
    cand.push_back(
        {{"source", name_in(kSources, l.source)},
         {"wall", l.wall},
         {"through", at_floor(p, l.point)},
         {"angle_deg", std::atan2(l.dir.y(), l.dir.x()) / kDeg},
         {"seen_m", l.support},
         {"top_m", l.top},
         {"tall_m", l.tall},
         {"seen_from_deg", l.seen_from_one_side()
                               ? nlohmann::json(std::atan2(l.front.y(), l.front.x()) / kDeg)
                               : nlohmann::json()}});
  j["layout"] = {{"corners", n},
                 {"lines", cand},
                 {"area_m2", signed_area(out.polygon)},
                 {"walls", walls},
                 {"corner_list", corners},
                 {"rooms", rooms},
                 {"openings", openings},
                 {"edits", edits},
                 {"candidate_lines", out.lines.size()},
                 {"cells", out.cells},
                 {"cells_flipped_for_corners", out.flips}};
}

void summarise_layout(const Pipeline&, const LayoutOut& out, std::vector<SummaryLine>& lines) {
  size_t seen = 0, doors = 0;
  for (bool c : out.corner_seen) seen += c;
  for (const auto& o : out.openings) doors += o.door();
  char buf[160];
  std::snprintf(buf, sizeof buf,
                "%zu corners (%zu seen), %.2f m2, %zu room(s), %zu door(s), %zu window(s)",
                out.polygon.size(), seen, signed_area(out.polygon), out.rooms.size(), doors,
                out.openings.size() - doors);
  lines.push_back({"layout", buf});
}

std::vector<Vec3> loop_at(const Ring& r, float y) {
  std::vector<Vec3> loop;
  for (const V2& q : r) loop.emplace_back(float(q.x()), y, float(q.y()));
  return loop;
}

// The plan: the seen floor, the vertical surfaces by height, the candidate
// lines, the rooms seen through doors and the outline.
void show_layout(const Pipeline& p, const LayoutOut& out, Display& d) {
  const PointCloud& down = p.get<DownsampleOut>().cloud;
  const Segment& floor = *p.get<FloorOut>().floor;
  d.cloud({.key = "layout-floor",
           .cloud = &down,
           .frame = Frame::kAligned,
           .segment = "floor",
           .subset = &floor.inliers,
           .dimmed = true});
  d.cloud({.key = "layout-walls",
           .cloud = &down,
           .frame = Frame::kAligned,
           .subset = &out.wall_points,
           .unlabelled = PointColour::kHeight});
  const float y = float(floor.level()) + 0.02f;
  for (const LayoutLine& l : out.lines) {
    const double t0 = l.t0, t1 = l.t0 + l.step * double(l.seen.size());
    d.lines({.key = "layout/line-" + std::to_string(&l - out.lines.data()),
             .loop = loop_at({l.point + t0 * l.dir, l.point + t1 * l.dir}, y - 0.01f),
             .frame = Frame::kAligned,
             .colour = Rgb{205, 205, 205}});
  }
  for (size_t i = 1; i < out.rooms.size(); ++i)
    d.lines({.key = "layout/" + out.rooms[i].id,
             .loop = loop_at(out.rooms[i].polygon, y),
             .frame = Frame::kAligned,
             .colour = Rgb{150, 150, 150}});
  show_outline(p, d);
  for (const Opening& o : out.openings) {
    const size_t n = out.polygon.size();
    const V2 a = out.polygon[o.edge], dir = (out.polygon[(o.edge + 1) % n] - a).normalized();
    const V2 p0 = a + dir * o.offset, p1 = a + dir * (o.offset + o.width);
    const float y0 = y + float(o.sill), y1 = y + float(o.head);
    d.lines(
        {.key = "layout/" + o.id,
         .loop = {Vec3(float(p0.x()), y0, float(p0.y())), Vec3(float(p1.x()), y0, float(p1.y())),
                  Vec3(float(p1.x()), y1, float(p1.y())), Vec3(float(p0.x()), y1, float(p0.y()))},
         .frame = Frame::kAligned,
         .colour = id_colour(o.id)});
  }
}

// What a door and a window are (openings.h).
std::vector<OptionField<LayoutOptions>> opening_fields() {
  using O = LayoutOptions;
  return {
      opt::real(&O::openings, &OpeningOptions::cell, "opening_cell", "Opening grid", "m", 0.02, 0.2,
                "cells of the grid of each wall on which doors and windows are looked for"),
      opt::real(&O::openings, &OpeningOptions::door_min_width, "door_min_width", "Door min width",
                "m", 0.3, 2, "a narrower gap in a wall is not a door"),
      opt::real(&O::openings, &OpeningOptions::door_max_width, "door_max_width", "Door max width",
                "m", 0.5, 4, "a wider gap in a wall is not a door"),
      opt::real(&O::openings, &OpeningOptions::door_clear_height, "door_clear_height",
                "Door clear height", "m", 1.2, 2.5,
                "a door's gap is empty from the floor to at least this"),
      opt::real(&O::openings, &OpeningOptions::window_min_width, "window_min_width",
                "Window min width", "m", 0.1, 3, "a narrower hole is not a window"),
      opt::real(&O::openings, &OpeningOptions::window_min_sill, "window_min_sill",
                "Window min sill", "m", 0, 2, "a window's sill is at least this above the floor"),
      opt::real(&O::openings, &OpeningOptions::window_min_height, "window_min_height",
                "Window min height", "m", 0.1, 2.5, "a window is at least this tall"),
      opt::real(&O::openings, &OpeningOptions::window_glass, "window_glass", "Window glass", "",
                0.5, 1, "share of a window's rectangle the scan did not see, at least"),
      opt::real(&O::openings, &OpeningOptions::window_frame, "window_frame", "Window frame", "", 0,
                1, "share of the wall beside, under and over a window the scan saw, at least"),
      opt::real(&O::openings, &OpeningOptions::window_patch, "window_patch", "Window patch", "m", 0,
                3,
                "the largest round unseen patch the scan leaves in a wall: a hole wider or taller "
                "than this is no patch, and one of its sides may have one run into it"),
      opt::real(&O::openings, &OpeningOptions::window_open_side, "window_open_side",
                "Window open side", "", 0, 1,
                "share of the wall the scan saw on such a hole's least seen side, at least"),
      opt::real(&O::openings, &OpeningOptions::window_corners, "window_corners", "Window corners",
                "", 0, 1,
                "share of a window's corners the scan saw, at most (a round unseen patch's "
                "box has its corners seen)"),
  };
}

// The openings' finer rules, advanced.
std::vector<OptionField<LayoutOptions>> opening_detail_fields() {
  using P = OpeningOptions;
  const auto g = opt::group(&LayoutOptions::openings);
  return {
      g.real(&P::opening_normal_angle, "opening_normal_angle", "Opening facing", "deg", 1, 89,
             "a vertical point facing a wall within this sees it (its grid, the fronts before it)"),
      g.real(&P::door_floor, "door_floor", "Door floor band", "m", 0, 0.5,
             "a door's gap is empty from this over the floor up (the floor's own points under it)"),
      g.real(&P::door_jamb, "door_jamb", "Door jamb", "m", 0, 0.5,
             "the wall is seen within this beside a door's gap, on each side"),
      g.real(&P::front_near, "front_near", "Front near", "m", 0, 2,
             "furniture stands at least this far before a wall..."),
      g.real(&P::front_far, "front_far", "Front far", "m", 0.1, 3, "...and at most this far..."),
      g.real(&P::front_low, "front_low", "Front low", "m", 0, 1, "...seen from this height..."),
      g.real(&P::front_high, "front_high", "Front high", "m", 0.5, 3, "...up to this..."),
      g.real(&P::front_tall, "front_tall", "Front tall", "m", 0.1, 3,
             "...over this much of its height: a gap behind it is no door"),
      g.real(&P::front_band, "front_band", "Front band", "m", 0.01, 0.5,
             "the front's height is counted in bands this tall"),
      g.real(&P::window_frame_band, "window_frame_band", "Window frame band", "m", 0.02, 0.5,
             "the wall beside, under and over a window (and its corners) is looked at this wide"),
      g.real(&P::window_column, "window_column", "Window column", "", 0, 1,
             "a window goes on along the wall while a column over its hole is seen this share at "
             "most"),
  };
}

// The stage's own finer rules, advanced too.
std::vector<OptionField<LayoutOptions>> stage_fields() {
  using O = LayoutOptions;
  return {
      opt::real(
          &O::top_share, "top_share", "Top share", "", 0.5, 1,
          "without a ceiling the room's top is the height this share of its points lie under"),
      opt::real(&O::wall_angle, "wall_angle", "Wall point angle", "deg", 1, 60,
                "a point whose normal is within this of horizontal is a vertical surface..."),
      opt::real(&O::wall_margin, "wall_margin", "Wall point margin", "m", 0, 0.5,
                "...when at least this far over the floor and under the top"),
      opt::real(&O::high_band, "high_band", "Near the ceiling", "m", 0, 1,
                "a wall seen within this under the room's top is seen up to the ceiling"),
      opt::real(&O::low_band, "low_band", "Low band", "m", 0.2, 3,
                "the room's extent comes from its surfaces up to this over the floor..."),
      opt::real(&O::below_floor, "below_floor", "Below the floor", "m", 0, 0.5,
                "...and from this far under it"),
      opt::real(&O::foot_height, "foot_height", "Foot height", "m", 0.05, 2,
                "surfaces up to this over the floor (the floor, the feet of walls and "
                "furniture) are the room's own evidence (layout.overhead_cover)..."),
      opt::real(&O::foot_alpha, "foot_alpha", "Foot outline radius", "m", 0.1, 5,
                "...their outline an alpha shape of this radius (as outline.alpha)"),
      opt::real(&O::edge_seen, "edge_seen", "Wall seen share", "", 0, 1,
                "an outline edge seen along this share of it is a wall, else gap-N"),
      opt::real(&O::edge_parallel, "edge_parallel", "Edited edge on a wall", "deg", 0, 20,
                "an edited edge this close in direction to a seen wall's line (and within "
                "layout.near of it) is that wall"),
      opt::real(&O::corner_reach, "corner_reach", "Corner reach", "m", 0.05, 2,
                "a corner is seen where both its walls were seen within this of it..."),
      opt::real(&O::corner_seen, "corner_seen", "Corner seen share", "", 0, 1,
                "...along this share of it"),
  };
}

// The candidate lines' finer rules (core/layout/layout_lines.h), advanced
// as the cells' are.
std::vector<OptionField<LayoutOptions>> line_fields() {
  using L = LineOptions;
  const auto g = opt::group(&LayoutOptions::lines);
  return {
      g.real(&L::measure_angle, "measure_angle", "Seeing angle", "deg", 1, 60,
             "a vertical point whose normal is within this of a line's sees the line"),
      g.integer(&L::front_points, "front_points", "Front points", 1, 1000,
                "a line is seen from one side when this many points see it..."),
      g.real(
          &L::front_agreement, "front_agreement", "Front agreement", "", 0, 1,
          "...and (those facing one way - the other) / all is at least this (0.6: four in five)"),
      g.real(&L::wall_end_support, "wall_end_support", "Wall end length", "m", 0, 10,
             "a wall seen over this length offers a line across each of its seen ends"),
      g.real(&L::same_angle, "same_angle", "Same line angle", "deg", 0, 30,
             "a line this close in direction..."),
      g.real(&L::same_distance, "same_distance", "Same line distance", "m", 0, 1,
             "...and offset to one already on offer is that line (footprint, extent, wall ends)"),
      g.real(&L::direction_share, "direction_share", "Direction share", "", 0, 1,
             "a wall direction with this share of the strongest's weight is a dominant direction"),
      g.real(&L::direction_smooth, "direction_smooth", "Direction smoothing", "deg", 0, 20,
             "the directions' histogram (1 degree bins) is smoothed over +- this"),
      g.real(&L::direction_refine, "direction_refine", "Direction refine", "deg", 0.5, 20,
             "a dominant direction is the mean of the wall directions this close to its peak"),
      g.real(&L::direction_clear, "direction_clear", "Direction spacing", "deg", 1, 45,
             "the next dominant direction lies at least this far from the ones found"),
      g.real(&L::direction_perp, "direction_perp", "Perpendicular within", "deg", 0.5, 20,
             "the main direction's perpendicular is added unless a direction lies this close"),
      g.real(&L::evidence_bin, "evidence_bin", "Evidence bin", "m", 0.005, 0.2,
             "the vertical points' offsets along each direction are counted in bins this wide"),
      g.real(&L::evidence_angle, "evidence_angle", "Evidence angle", "deg", 1, 60,
             "a vertical point counts for a direction when its normal is within this"),
      g.real(&L::support_bin, "support_bin", "Support bin", "m", 0.01, 1,
             "how much of a line was seen is counted in bins this long"),
      g.real(&L::echo_distance, "echo_distance", "Echo distance", "m", 0, 1,
             "a weaker line of vertical surfaces this close to a stronger one is its echo"),
      g.integer(&L::evidence_max_lines, "evidence_max_lines", "Evidence lines", 1, 200,
                "lines of the vertical surfaces kept per direction, the strongest"),
      g.real(&L::footprint_simplify, "footprint_simplify", "Footprint simplify", "m", 0, 1,
             "the footprint's outline is simplified by this before its edges are lines"),
      g.real(&L::footprint_min_edge, "footprint_min_edge", "Footprint edge", "m", 0, 5,
             "a shorter footprint edge offers no line..."),
      g.real(&L::footprint_free_edge, "footprint_free_edge", "Footprint free edge", "m", 0, 10,
             "...and one along no dominant direction only when at least this long"),
      g.real(&L::main_angle, "main_angle", "Main directions", "deg", 0.5, 30,
             "a direction this close to the main one or its perpendicular is one of the room's two "
             "(the extent's box)"),
      g.real(&L::extend_support, "extend_support", "Extent wall length", "m", 0, 10,
             "a wall seen over this (from the wearer's side, above the eyes) widens the room's "
             "extent to its ends..."),
      g.real(&L::band_angle, "band_angle", "Extent band angle", "deg", 1, 89,
             "...along each band whose direction is within this of the wall's"),
      g.real(&L::band_step, "band_step", "Extent step", "m", 0, 1,
             "an extent end that moves less than this offers no side of its own"),
      g.real(&L::extent_trim, "extent_trim", "Extent trim", "", 0, 0.2,
             "the room's extent leaves out this share of its surfaces near the floor at each end "
             "(strays, a whisker seen through a door)"),
  };
}

// The room cells' finer rules: rarely touched, each declared (issue 26's
// "no literal with a meaning"), defaults as the rules were written.
std::vector<OptionField<LayoutOptions>> cell_fields() {
  using C = CellOptions;
  const auto g = opt::group(&LayoutOptions::cells);
  return {
      g.real(&C::length_cost, "length_cost", "Boundary length cost", "m2/m", 0, 1,
             "energy per metre of any outline, seen or not: of two outlines explaining the "
             "scan alike, the shorter"),
      g.real(&C::enclosed_cover, "enclosed_cover", "Enclosed cover", "", 0, 1,
             "floor not seen between two walls seen facing each other counts as covered "
             "this much (the space between walls the wearer saw is room)"),
      g.real(&C::enclosure_span, "enclosure_span", "Enclosure span", "m", 0.5, 30,
             "...when the walls are no farther than this from it"),
      g.real(&C::enclosure_reach, "enclosure_reach", "Enclosure reach", "m", 0.05, 2,
             "a wall counts as seen at a point's foot where it was seen within this either "
             "side of it..."),
      g.real(&C::enclosure_seen, "enclosure_seen", "Enclosure seen share", "", 0.05, 1,
             "...over at least this share"),
      g.real(&C::facing_support, "facing_support", "Facing wall length", "m", 0, 10,
             "a wall facing back across the room from one seen at a point encloses it when "
             "seen over this length"),
      g.real(&C::parallel_angle, "parallel_angle", "Parallel within", "deg", 0.1, 15,
             "lines this close in direction are parallel (enclosure, jogs)"),
      g.real(&C::shadow_start, "shadow_start", "Shadow start", "m", 0, 0.5,
             "a wall's shadow starts this far behind its line (its surface's own spread)"),
      g.real(&C::seen_through_angle, "seen_through_angle", "Seen-through angle", "deg", 0, 90,
             "a line behind a wall facing its way within this was seen through or over it: "
             "the wall casts no shadow there"),
      g.real(&C::twice_apart, "twice_apart", "One wall twice", "m", 0, 1,
             "two parallel walls this close, facing alike, are one wall found twice (each "
             "parts rooms where either does)..."),
      g.real(&C::twice_angle, "twice_angle", "One wall twice angle", "deg", 0, 15,
             "...when their directions and facings agree within this"),
      g.real(&C::parting_share, "parting_share", "Parting share", "", 0, 1,
             "an outline edge seen up to the ceiling (or walked past) along this share of it "
             "parts two rooms"),
      g.real(&C::trim_cover, "trim_cover", "Trim cover", "", 0, 1,
             "a frayed side is cut straight where what it cuts off was covered this share at "
             "most"),
      g.real(&C::kink_angle, "kink_angle", "Kink angle", "deg", 0, 20,
             "a corner where the outline turns less than this..."),
      g.real(&C::kink_offset, "kink_offset", "Kink offset", "m", 0, 0.5,
             "...and lies within this of the straight edge past it goes (a wall found twice, "
             "a degree apart)"),
  };
}

// The rules of what the room's own evidence is: a mouth in its walls, what
// was seen over a parapet (core/layout/cell_mouths.cpp, cell_sight.h).
std::vector<OptionField<LayoutOptions>> evidence_fields() {
  using C = CellOptions;
  using L = LineOptions;
  const auto g = opt::group(&LayoutOptions::cells);
  const auto gl = opt::group(&LayoutOptions::lines);
  return {
      g.real(&C::mouth_walled, "mouth_walled", "Mouth: room walled", "", 0, 1.01,
             "where the room runs on through a gap in a seen wall line, the part walled along "
             "this share of its outline is the room... (above 1: off)"),
      g.real(&C::beyond_walled, "beyond_walled", "Mouth: beyond walled", "", 0, 1,
             "...and the part beyond, walled along at most this share, another space (a hall "
             "before a booth, a corridor seen through a door; 0: off)"),
      g.real(&C::mouth_flank, "mouth_flank", "Mouth flank", "m", 0.05, 3,
             "the wall line must be seen this far on both sides of the gap..."),
      g.real(&C::mouth_flank_seen, "mouth_flank_seen", "Mouth flank seen", "", 0.05, 1,
             "...over at least this share of each (and the gap itself less)"),
      g.real(&C::overhead_cover, "overhead_cover", "Overhead cover", "", 0, 1,
             "footprint outside the outline of the surfaces near the floor (layout.foot_height) "
             "was seen only over something (a parapet, a low wall the wearer never went past) "
             "and counts as covered this much (1: off)..."),
      g.real(&C::over_span, "over_span", "Seen-over span", "", 0, 1,
             "...behind a line lower than the eyes (layout.eye_height, for layout.tall_share of "
             "its points), facing the wearer and seen across this share of the footprint's "
             "extent along it (a parapet, a railing across the room; not a table)"),
      gl.real(&L::tall_share, "tall_share", "Line height share", "", 0.5, 1,
              "a line's height is what this share of its points lie under (a parapet with a few "
              "strays above it is still low: layout.over_span)"),
  };
}

// The outline edits' tolerances (core/layout/apply_layout_edits.h).
std::vector<OptionField<LayoutOptions>> edit_fields() {
  using E = EditTolerances;
  const auto g = opt::group(&LayoutOptions::edits);
  return {
      g.real(&E::reach, "edit_reach", "Edit reach", "m", 0.05, 5,
             "an edit names the corner, wall or opening nearest its point within this"),
      g.real(&E::opening_reach, "edit_opening_reach", "Opening reach", "m", 0.01, 2,
             "an opening stays on the wall within this of its centre (edited outline)"),
      g.real(&E::min_area, "edit_min_area", "Edited room's least area", "m2", 0, 10,
             "an edit leaving the room smaller than this is skipped (the room vanished)"),
      g.real(&E::on_corner, "edit_on_corner", "On a corner", "m", 0, 0.5,
             "a corner inserted this close to one is on it (skipped)"),
      g.real(&E::min_wall, "edit_min_wall", "Drawn wall's least length", "m", 0, 1,
             "a drawn wall line shorter than this is a slip of the hand (skipped)"),
      g.real(&E::step_angle, "edit_step_angle", "Step angle", "deg", 0, 60,
             "a moved wall whose neighbour is within this of its own line gets a step "
             "instead of sliding its end far along it"),
  };
}

// The finer rules, folded away under "Advanced" in the parameter panel.
void append_advanced(std::vector<OptionField<LayoutOptions>>& fields) {
  for (auto* more : {&stage_fields, &opening_detail_fields, &cell_fields, &evidence_fields,
                     &line_fields, &edit_fields})
    for (auto& f : (*more)()) {
      f.decl.advanced = true;
      fields.push_back(std::move(f));
    }
}

const OptionTable<LayoutOptions>& layout_options() {
  using O = LayoutOptions;
  static const OptionTable<O> t("layout", [] {
    std::vector<OptionField<O>> fields = {
        opt::real(&O::snap_angle, "snap_angle", "Snap angle", "deg", 0, 10,
                  "detected walls this close to a dominant direction are turned onto it"),
        opt::real(&O::snap_offset, "snap_offset", "Snap offset", "m", 0, 0.5,
                  "...and those a turn onto it moves no more than this at the far end (a short "
                  "wall's fitted direction is uncertain: it snaps within the angle its length "
                  "allows; 0: the angle alone)"),
        opt::real(&O::merge_distance, "merge_distance", "Merge distance", "m", 0.01, 0.5,
                  "parallel candidate lines closer than this are one"),
        opt::real(&O::near, "near", "On-line distance", "m", 0.01, 0.3,
                  "vertical points this close to a line count as seeing it"),
        opt::real(&O::max_gap, "max_gap", "Door width", "m", 0, 3,
                  "a gap in a wall up to this wide continues the wall: what is beyond stays out"),
        opt::integer(&O::evidence_points, "evidence_points", "Evidence points", 2, 10000,
                     "a wall seen only from above needs this many vertical points..."),
        opt::real(&O::evidence_support, "evidence_support", "Evidence length", "m", 0.1, 10,
                  "...along at least this length"),
        opt::real(&O::cell, "cell", "Cover raster", "m", 0.01, 0.5,
                  "raster measuring how much of a cell the footprint covers"),
        opt::real(&O::margin, "margin", "Footprint margin", "m", 0, 1,
                  "the footprint is grown by this much: walls a little outside it count"),
        opt::real(&O::boundary_cost, "boundary_cost", "Unseen boundary cost", "m2/m", 0, 5,
                  "energy per metre of outline along which no wall was seen"),
        opt::real(&O::corner_cost, "corner_cost", "Corner cost", "m2", 0, 10,
                  "energy per corner: higher gives straighter outlines"),
        opt::real(&O::shadow_depth, "shadow_depth", "Shadow depth", "m", 0, 10,
                  "what the scan saw behind a detected wall (on the side away from the wearer, "
                  "through a door or over the wall) is outside the room up to this far behind "
                  "it, unless another seen wall facing it stands between (0: off)"),
        opt::real(&O::min_room_area, "min_room_area", "Min room area", "m2", 0.1, 100,
                  "smaller inside regions are not rooms"),
        opt::real(&O::eye_height, "eye_height", "Eye height", "m", 1.2, 2.5,
                  "a wall seen higher than a standing wearer's eyes cannot be looked over and "
                  "is no furniture"),
        opt::real(&O::widest_door, "widest_door", "Widest door", "m", 0.5, 4,
                  "a wall the wearer walked past (seen only from beyond it, above the eyes) "
                  "parts the rooms across gaps this wide: the door gone through"),
        opt::real(&O::well_past, "well_past", "Walked past by", "m", 0, 5,
                  "how far behind such a wall the scan must start for the wearer to have gone "
                  "past it (closer, the head may be over furniture)"),
        opt::real(&O::min_step, "min_step", "Min step", "m", 0, 1,
                  "a jog of the outline shorter than this between two parallel walls is "
                  "straightened: the shorter wall moves onto the longer's line (0: kept)"),
        opt::real(&O::min_wall, "min_wall", "Min wall", "m", 0, 1,
                  "an outline edge shorter than this (a sliver where lines cross near a "
                  "corner) is merged: its two corners become one, where its neighbours meet "
                  "(0: kept; the technician's edits are not merged)"),
    };
    for (auto& f : opening_fields()) fields.push_back(std::move(f));
    append_advanced(fields);
    return fields;
  }());
  return t;
}

}  // namespace

void show_outline(const Pipeline& p, Display& d) {
  const LayoutOut& out = p.get<LayoutOut>();
  const float y = float(p.get<FloorOut>().floor->level()) + 0.02f;
  d.lines({.key = "layout/outline",
           .loop = loop_at(out.polygon, y),
           .frame = Frame::kAligned,
           .colour = Rgb{20, 20, 20}});
}

StageDef layout_stage() {
  return Stage<LayoutOptions, LayoutOut>("layout", "Room layout", layout_options(), run_layout)
      .about(
          "The room's outline: wall lines regularised and continued across gaps, the polygon "
          "chosen by seen floor, wall evidence and a cost per corner.")
      .shows_inside()
      .reads(kReadsExclusions | kReadsLayoutEdits)
      .report(report_layout)
      .summary(summarise_layout)
      .display(show_layout);
}

}  // namespace holo
