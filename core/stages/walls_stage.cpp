// Candidates come from repeated PCL RANSAC or CGAL's Efficient RANSAC
// (walls.method); each is split into connected pieces, near-coplanar pieces
// are merged, and what does not span most of the floor-to-ceiling height or is
// too short (furniture sides, pillar faces) is rejected.
#include "walls_stage.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>

#include "align_stage.h"
#include "colours.h"
#include "display.h"
#include "downsample_stage.h"
#include "floor_stage.h"
#include "ids.h"
#include "io/output_files.h"
#include "io/ply_writer.h"
#include "outline_stage.h"
#include "plane_fit.h"
#include "polygon2d.h"
#include "scan_frame_json.h"
#include "stage.h"
#include "union_find.h"
#include "wall_detection.h"
#include "wall_ids.h"

namespace holo {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
using V2 = Eigen::Vector2d;

// A vertical plane through the points: the least-squares normal with its
// vertical part removed (walls are vertical by definition once aligned).
Plane vertical_plane(const std::vector<Vec3>& pts, const std::vector<uint32_t>& idx) {
  Plane p = fit_plane(pts, idx);
  Vec3d n(p.normal.x(), 0, p.normal.z());
  if (n.norm() < 1e-6) n = Vec3d::UnitX();
  n.normalize();
  Vec3d c = Vec3d::Zero();
  for (uint32_t i : idx) c += pts[i].cast<double>();
  c /= double(idx.size());
  return {n, -n.dot(c)};
}

V2 along(const Plane& p) {
  return V2(-p.normal.z(), p.normal.x());
}

struct Piece {
  Plane plane;
  std::vector<uint32_t> inliers;
  double t0 = 0, t1 = 0;  // extent along the wall (its own line)
  V2 a{0, 0}, b{0, 0};    // floor-plane ends of that extent
};

// Splits one plane's inliers into pieces connected through cells of size `gap`.
std::vector<Piece> split_pieces(const PointCloud& pc, const std::vector<uint32_t>& inl, double gap,
                                size_t min_points) {
  const Plane pl = vertical_plane(pc.positions, inl);
  const V2 dir = along(pl);
  std::map<std::pair<int, int>, std::vector<uint32_t>> cells;
  for (uint32_t i : inl) {
    const Vec3& q = pc.positions[i];
    const double t = dir.dot(V2(q.x(), q.z()));
    cells[{int(std::floor(t / gap)), int(std::floor(q.y() / gap))}].push_back(i);
  }
  std::map<std::pair<int, int>, int> label;
  std::vector<Piece> out;
  for (const auto& [key, pts] : cells) {
    if (label.count(key)) continue;
    std::vector<std::pair<int, int>> stack{key};
    label[key] = int(out.size());
    std::vector<uint32_t> members;
    while (!stack.empty()) {
      const auto c = stack.back();
      stack.pop_back();
      const auto& cp = cells.at(c);
      members.insert(members.end(), cp.begin(), cp.end());
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy) {
          const std::pair<int, int> nb{c.first + dx, c.second + dy};
          if (cells.count(nb) && !label.count(nb)) {
            label[nb] = int(out.size());
            stack.push_back(nb);
          }
        }
    }
    if (members.size() < min_points) continue;
    Piece p;
    p.inliers = std::move(members);
    out.push_back(std::move(p));
  }
  for (Piece& p : out) p.plane = vertical_plane(pc.positions, p.inliers);
  return out;
}

void measure(const PointCloud& pc, Piece& p) {
  const V2 dir = along(p.plane);
  std::vector<double> t;
  t.reserve(p.inliers.size());
  for (uint32_t i : p.inliers) t.push_back(dir.dot(V2(pc.positions[i].x(), pc.positions[i].z())));
  p.t0 = percentile(t, 0.01);
  p.t1 = percentile(t, 0.99);
  const V2 foot = -p.plane.d * V2(p.plane.normal.x(), p.plane.normal.z());  // closest to origin
  p.a = foot + dir * p.t0;
  p.b = foot + dir * p.t1;
}

// Gap between two pieces' extents measured along the first one's line.
double gap_between(const Piece& p, const Piece& q) {
  const V2 dir = along(p.plane);
  double q0 = dir.dot(q.a), q1 = dir.dot(q.b);
  if (q0 > q1) std::swap(q0, q1);
  return std::max(0.0, std::max(p.t0, q0) - std::min(p.t1, q1));
}

bool coplanar(const PointCloud& pc, const Piece& p, const Piece& q, double cos_angle,
              double distance, double max_gap) {
  if (std::abs(p.plane.normal.dot(q.plane.normal)) < cos_angle) return false;
  auto centroid = [&](const Piece& s) {
    Vec3d c = Vec3d::Zero();
    for (uint32_t i : s.inliers) c += pc.positions[i].cast<double>();
    return Vec3d(c / double(s.inliers.size()));
  };
  if (std::abs(p.plane.signed_distance(centroid(q))) > distance) return false;
  if (std::abs(q.plane.signed_distance(centroid(p))) > distance) return false;
  return gap_between(p, q) <= max_gap;
}

// The height band walls must span, aligned frame.
struct Band {
  double floor_y, ceil_y;
  double height() const { return ceil_y - floor_y; }
};

Band wall_band(const PointCloud& down, const FloorOut& fl) {
  std::vector<double> ys;
  ys.reserve(down.size());
  for (const Vec3& q : down.positions) ys.push_back(q.y());
  return {fl.floor ? fl.floor->level() : percentile(ys, 0.01),
          fl.ceiling ? fl.ceiling->level() : percentile(ys, 0.99)};
}

// Points no horizontal segment took, facing sideways, within the band.
std::vector<uint32_t> wall_candidates(const PointCloud& down, const SegmentLabels& taken,
                                      const Band& band, const WallsOptions& o) {
  const double sin_n = std::sin(o.normal_angle * kDeg);
  std::vector<uint32_t> cand;
  for (uint32_t i = 0; i < down.size(); ++i)
    if (!taken.labelled(i) && std::abs(down.normals[i].y()) <= sin_n &&
        down.positions[i].y() > band.floor_y - 0.1 && down.positions[i].y() < band.ceil_y + 0.1)
      cand.push_back(i);
  return cand;
}

InlierSets detect(const PointCloud& down, const std::vector<uint32_t>& cand, const WallsOptions& o,
                  const StageContext& ctx) {
  const bool cgal = o.method == WallsOptions::Method::kCgal;
  // Efficient RANSAC scores candidates on samples: it needs tighter normal
  // agreement and denser shapes than the axis-constrained PCL loop.
  const WallDetectionParams wp{
      o.distance,
      o.angle * kDeg,
      std::cos((cgal ? o.cgal_normal_angle : o.inlier_normal_angle) * kDeg),
      o.iterations,
      o.max_planes,
      size_t(cgal ? o.cgal_min_points : o.min_points),
      o.cgal_cluster,
      o.cgal_probability,
      uint32_t(o.cgal_seed)};
  // The detection is most of the stage: its progress is the stage's up to 0.7.
  const DetectionStep step = [&ctx](double f) { ctx.step(0.7 * std::clamp(f, 0.0, 1.0)); };
  if (o.method == WallsOptions::Method::kHistogram)
    return detect_walls_histogram(down, cand, wp, step);
  return cgal ? detect_walls_cgal(down, cand, wp, step) : detect_walls_pcl(down, cand, wp, step);
}

// Each plane's pieces, then near-coplanar pieces merged (one wall split by a
// door, or found twice).
std::vector<Piece> merged_pieces(const PointCloud& down, const InlierSets& sets,
                                 const WallsOptions& o, size_t min_points, size_t& candidates) {
  std::vector<Piece> pieces;
  for (const auto& s : sets)
    for (auto& p : split_pieces(down, s, o.piece_gap, min_points / 2)) {
      measure(down, p);
      pieces.push_back(std::move(p));
    }
  candidates = pieces.size();
  UnionFind group(pieces.size());
  const double cos_merge = std::cos(o.merge_angle * kDeg);
  for (uint32_t i = 0; i < pieces.size(); ++i)
    for (uint32_t j = i + 1; j < pieces.size(); ++j)
      if (coplanar(down, pieces[i], pieces[j], cos_merge, o.merge_distance, o.merge_gap))
        group.unite(i, j);
  std::map<uint32_t, Piece> merged;
  for (uint32_t i = 0; i < pieces.size(); ++i) {
    Piece& m = merged[group.find(i)];
    m.inliers.insert(m.inliers.end(), pieces[i].inliers.begin(), pieces[i].inliers.end());
  }
  std::vector<Piece> out;
  for (auto& [key, m] : merged) {
    m.plane = vertical_plane(down.positions, m.inliers);
    measure(down, m);
    out.push_back(std::move(m));
  }
  return out;
}

// What validation needs besides the piece.
struct RoomContext {
  const PointCloud& down;
  const std::vector<uint32_t>& cand;
  const Ring* footprint;  // null without one
  V2 centre;
  Band band;
};

V2 room_centre(const PointCloud& down, const Ring* footprint) {
  V2 c = V2::Zero();
  if (footprint) {
    for (const V2& q : *footprint) c += q;
    return c / double(footprint->size());
  }
  for (const Vec3& q : down.positions) c += V2(q.x(), q.z());
  return c / double(down.size());
}

// Turns the piece's normal into the room: towards the side of it that lies
// inside the footprint. True when the room lies on one side only (the piece
// is on the footprint's edge).
bool face_the_room(Piece& m, const RoomContext& r) {
  const V2 mid = (m.a + m.b) / 2, n2(m.plane.normal.x(), m.plane.normal.z());
  bool flip = n2.dot(r.centre - mid) < 0, boundary = false;
  if (r.footprint) {
    const bool front = point_in_ring(*r.footprint, mid + 0.3 * n2),
               back = point_in_ring(*r.footprint, mid - 0.3 * n2);
    if (front != back) flip = back;
    boundary = front != back;  // the room on one side, nothing scanned on the other
  }
  if (flip) {
    m.plane.normal = -m.plane.normal;
    m.plane.d = -m.plane.d;
    std::swap(m.a, m.b);
    std::swap(m.t0, m.t1);
    m.t0 = -m.t0;
    m.t1 = -m.t1;
  }
  return boundary;
}

// Candidate points facing like the piece, a little behind it and within its
// extent, from its bottom up to the ceiling (behind a wardrobe only the wall
// above it is seen).
size_t points_behind(const Piece& m, const RoomContext& r, double y0, const WallsOptions& o) {
  const double cos_in = std::cos(o.inlier_normal_angle * kDeg);
  const V2 dir = along(m.plane);
  size_t behind = 0;
  for (uint32_t i : r.cand) {
    const Vec3& q = r.down.positions[i];
    const double sd = m.plane.signed_distance(q.cast<double>());
    if (sd > -o.behind_min || sd < -o.behind_max || q.y() < y0 || q.y() > r.band.ceil_y) continue;
    const double t = dir.dot(V2(q.x(), q.z()));
    if (t < m.t0 || t > m.t1) continue;
    if (std::abs(r.down.normals[i].cast<double>().dot(m.plane.normal)) >= cos_in) ++behind;
  }
  return behind;
}

// Why the piece is not a wall, or "" when it is one.
std::string rejection(const Piece& m, bool boundary, double y0, double y1, const RoomContext& r,
                      const WallsOptions& o) {
  const double room_h = r.band.height();
  const double min_h =
      (boundary ? std::min(o.edge_min_height, o.min_height) : o.min_height) * room_h;
  // On the footprint's edge a wall may be seen lower: wearers rarely look up.
  if (y1 - y0 < min_h)
    return "spans " + std::to_string(y1 - y0) + " m of the " + std::to_string(room_h) +
           (boundary ? " m room height (walls.edge_min_height)"
                     : " m room height (walls.min_height; inside the footprint)");
  if (m.t1 - m.t0 < o.min_length)
    return "length " + std::to_string(m.t1 - m.t0) + " m (walls.min_length)";
  // A parallel surface a little behind it means it stands in front of a wall:
  // a cabinet or wardrobe front, not the room's boundary.
  if (o.behind_max > o.behind_min &&
      double(points_behind(m, r, y0, o)) > o.behind_share * double(m.inliers.size()))
    return "a parallel surface lies behind it: furniture in front of a wall (walls.behind_*)";
  return "";
}

Segment to_segment(Piece& m, double y0, double y1, double voxel_area) {
  Segment s;
  s.kind = SegmentKind::kWall;
  s.plane = m.plane;
  s.inliers = std::move(m.inliers);
  s.length = m.t1 - m.t0;
  s.height = y1 - y0;
  s.area = double(s.inliers.size()) * voxel_area;
  s.start = m.a;
  s.end = m.b;
  return s;
}

// Where walls were: this pipeline's last run, else the hints (a session).
// New hints win over the last run: the user opened a session whose ids name
// walls of its own run.
std::vector<WallHint> earlier_walls(const PipelineData& in, const StageContext& ctx) {
  const WallsOut* last = in.find<WallsOut>();
  if (last && last->hints_used == ctx.inputs.wall_hints) return last->known;
  return ctx.inputs.wall_hints;
}

void run_walls(const PipelineData& in, const WallsOptions& o, WallsOut& out,
               const StageContext& ctx) {
  const DownsampleOut& ds = in.get<DownsampleOut>();
  const FloorOut& fl = in.get<FloorOut>();
  const Band band = wall_band(ds.cloud, fl);
  if (band.height() <= 0.3)
    ctx.fail("room height " + std::to_string(band.height()) + " m is too small for walls");
  const std::vector<uint32_t> cand = wall_candidates(ds.cloud, fl.labels(ds.cloud.size()), band, o);
  const InlierSets sets = detect(ds.cloud, cand, o, ctx);
  ctx.step(0.7);
  const size_t min_points =
      size_t(o.method == WallsOptions::Method::kCgal ? o.cgal_min_points : o.min_points);
  std::vector<Piece> merged = merged_pieces(ds.cloud, sets, o, min_points, out.candidates);

  const OutlineOut& ol = in.get<OutlineOut>();
  const Ring fp = ol.footprint.empty() ? Ring() : to_ring(ol.footprint[0]);
  const Ring* footprint = fp.empty() ? nullptr : &fp;
  const RoomContext room{ds.cloud, cand, footprint, room_centre(ds.cloud, footprint), band};
  std::vector<std::pair<double, Segment>> walls;
  for (Piece& m : merged) {
    std::vector<double> wy;
    for (uint32_t i : m.inliers) wy.push_back(ds.cloud.positions[i].y());
    const double y0 = percentile(wy, 0.02), y1 = percentile(wy, 0.98);
    const bool boundary = face_the_room(m, room);
    const std::string reason = rejection(m, boundary, y0, y1, room, o);
    const V2 mid = (m.a + m.b) / 2;
    Segment s = to_segment(m, y0, y1, ds.voxel_area());
    if (!reason.empty())
      out.rejected.push_back({std::move(s), reason});
    else
      walls.emplace_back(std::atan2(mid.y() - room.centre.y(), mid.x() - room.centre.x()),
                         std::move(s));
  }
  // Around the room centre, so that fresh ids are given in azimuth order
  // (the same input gives the same ids); a wall where an earlier run had one
  // takes that one's id.
  std::sort(walls.begin(), walls.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [az, s] : walls) out.walls.push_back(std::move(s));
  out.hints_used = ctx.inputs.wall_hints;
  out.known = assign_wall_ids(out.walls, earlier_walls(in, ctx), in.get<AlignOut>(),
                              {o.id_distance, o.id_angle, o.id_overlap});
  if (out.walls.empty()) ctx.warn("no walls found");
}

SegmentLabels all_labels(const Pipeline& p, const WallsOut& out) {
  SegmentLabels l = p.get<FloorOut>().labels(p.get<DownsampleOut>().cloud.size());
  for (const Segment& w : out.walls) l.add(w);
  return l;
}

void report_walls(const Pipeline& p, const WallsOut& out, nlohmann::json& j) {
  j["walls"] = nlohmann::json::array();
  for (const auto& w : out.walls)
    j["walls"].push_back(segment_json(p, w, p.excluded().count(w.id)));
  j["wall_candidates"] = out.candidates;
  j["wall_rejected"] = out.rejected.size();
  j["rejected_walls"] = nlohmann::json::array();
  for (const auto& r : out.rejected) {
    nlohmann::json w = segment_json(p, r.piece, false);
    w.erase("id");
    w["reason"] = r.reason;
    j["rejected_walls"].push_back(w);
  }
}

void summarise_walls(const Pipeline& p, const WallsOut& out, std::vector<SummaryLine>& lines) {
  lines.push_back({"walls", std::to_string(out.walls.size()) + " found (" +
                                std::to_string(out.candidates) + " candidate pieces, " +
                                std::to_string(out.rejected.size()) + " rejected)"});
  for (const auto& w : out.walls) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "length %.2f m, height %.2f m%s", w.length, w.height,
                  p.excluded().count(w.id) ? " (excluded)" : "");
    lines.push_back({"  " + w.id, buf});
  }
}

void write_walls(const Pipeline& p, const WallsOut& out, OutputFiles& files) {
  files.intermediate("segments.ply", [&] {
    return ply_points(p.get<AlignOut>().cloud_to_scan(p.get<DownsampleOut>().cloud),
                      label_colours(all_labels(p, out)));
  });
}

void show_walls(const Pipeline& p, const WallsOut& out, Display& d) {
  const SegmentLabels labels = all_labels(p, out);
  d.cloud({.key = "segments",
           .cloud = &p.get<DownsampleOut>().cloud,
           .frame = Frame::kAligned,
           .labels = &labels});
}

// How a wall keeps its id across runs (wall_ids.h).
std::vector<OptionField<WallsOptions>> wall_id_options() {
  using O = WallsOptions;
  return {
      opt::real(&O::id_distance, "id_distance", "Id match distance", "m", 0.01, 2,
                "a wall keeps the id of an earlier one (a run before a parameter changed, a "
                "session) whose line is this close to its middle"),
      opt::real(&O::id_angle, "id_angle", "Id match angle", "deg", 0.5, 45,
                "...and which faces the same way within this"),
      opt::real(&O::id_overlap, "id_overlap", "Id match overlap", "ratio", 0, 1,
                "...and overlaps it along the line by this share of the shorter one"),
  };
}

std::vector<OptionField<WallsOptions>> with_wall_ids(std::vector<OptionField<WallsOptions>> f) {
  for (auto& o : wall_id_options()) f.push_back(std::move(o));
  return f;
}

const OptionTable<WallsOptions>& walls_options() {
  using O = WallsOptions;
  static const OptionTable<O> t(
      "walls",
      with_wall_ids({
          opt::choice(&O::method, "method", "Algorithm", {"pcl", "cgal", "histogram"},
                      "pcl: repeated SACSegmentation; cgal: Efficient RANSAC; histogram: peaks "
                      "of the normals' directions and of the offsets along each (no random "
                      "draws: a moved or resampled scan keeps its walls)"),
          opt::real(&O::normal_angle, "normal_angle", "Normal band", "deg", 5, 60,
                    "points whose normal is within this of horizontal are candidates"),
          opt::real(&O::inlier_normal_angle, "inlier_normal_angle", "Inlier normal cone", "deg", 5,
                    90, "an inlier's normal must be within this of the plane's"),
          opt::real(&O::distance, "distance", "Inlier distance", "m", 0.005, 0.2,
                    "points within this of a plane are its inliers"),
          opt::real(&O::angle, "angle", "Max plane tilt", "deg", 0.5, 20,
                    "how far from vertical a wall plane may be"),
          opt::integer(&O::iterations, "iterations", "RANSAC iterations", 10, 20000,
                       "iterations per plane (pcl)"),
          opt::integer(&O::max_planes, "max_planes", "Max planes", 1, 200,
                       "candidate planes before validation"),
          opt::integer(&O::min_points, "min_points", "Min points", 5, 100000,
                       "smaller candidate planes end the search"),
          opt::real(&O::cgal_probability, "cgal_probability", "CGAL miss probability", "", 0.001,
                    0.5, "chance that Efficient RANSAC misses the largest plane (cgal)"),
          opt::real(&O::cgal_normal_angle, "cgal_normal_angle", "CGAL normal cone", "deg", 1, 60,
                    "an inlier's normal must be within this of the plane's (cgal)"),
          opt::real(&O::cgal_cluster, "cgal_cluster", "CGAL cluster distance", "m", 0.02, 2,
                    "points of one shape must connect within this (cgal)"),
          opt::integer(&O::cgal_min_points, "cgal_min_points", "CGAL min points", 10, 100000,
                       "smallest shape Efficient RANSAC reports (cgal)"),
          opt::integer(&O::cgal_seed, "cgal_seed", "CGAL seed", 0, 1000000,
                       "Efficient RANSAC's random draws start from this: the same seed, the "
                       "same walls (cgal)"),
          opt::real(&O::piece_gap, "piece_gap", "Piece gap", "m", 0.05, 3,
                    "inliers farther apart than this along a plane are separate pieces"),
          opt::real(&O::merge_angle, "merge_angle", "Merge angle", "deg", 0.5, 30,
                    "pieces closer in angle than this may be merged"),
          opt::real(&O::merge_distance, "merge_distance", "Merge distance", "m", 0.005, 1,
                    "pieces closer in offset than this may be merged"),
          opt::real(&O::merge_gap, "merge_gap", "Merge gap", "m", 0, 10,
                    "pieces on one plane with a gap below this (a door) are one wall"),
          opt::real(&O::behind_min, "behind_min", "Behind from", "m", 0, 2,
                    "furniture test: look for a parallel surface from this far behind..."),
          opt::real(&O::behind_max, "behind_max", "Behind to", "m", 0, 3,
                    "...to this far behind a candidate (equal to behind_min: test off)"),
          opt::real(&O::behind_share, "behind_share", "Behind share", "ratio", 0, 5,
                    "a candidate with more points than this share behind it is furniture"),
          opt::real(&O::min_height, "min_height", "Min height", "ratio", 0.1, 1,
                    "a wall spans at least this share of the floor-to-ceiling height"),
          opt::real(&O::edge_min_height, "edge_min_height", "Min height at the edge", "ratio", 0.1,
                    1, "the same, for candidates on the footprint's edge (walls seen low)"),
          opt::real(&O::min_length, "min_length", "Min length", "m", 0.1, 20,
                    "shorter vertical pieces (pillar faces, furniture sides) are not walls"),
      }));
  return t;
}

}  // namespace

StageDef walls_stage() {
  return Stage<WallsOptions, WallsOut>("walls", "Walls", walls_options(), run_walls)
      .about("Finds the vertical planes (RANSAC) and keeps the walls, not the fronts of furniture.")
      .shows_inside()
      .reads(kReadsWallHints)
      .report(report_walls)
      .summary(summarise_walls)
      .files(write_walls)
      .display(show_walls);
}

}  // namespace holo
