// walls: vertical planes among what the floor stage left. Candidates come from
// repeated PCL RANSAC or CGAL's Efficient RANSAC (walls.method); each is split
// into connected pieces, near-coplanar pieces are merged, and what does not
// span most of the floor-to-ceiling height or is too short (furniture sides,
// pillar faces) is rejected.
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>

#include "plane_fit.h"
#include "stage.h"
#include "wall_detection.h"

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

bool inside(const std::vector<Eigen::Vector2f>& poly, const V2& q) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const V2 a = poly[i].cast<double>(), b = poly[j].cast<double>();
    if ((a.y() > q.y()) != (b.y() > q.y()) &&
        q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

void run_walls(PipelineData& d, const StageContext& ctx) {
  d.walls.clear();
  d.wall_candidates = d.wall_rejected = 0;
  d.rejected_walls.clear();
  for (auto& l : d.down.labels)
    if (l >= 2) l = PointCloud::kUnlabelled;
  const double sin_n = std::sin(ctx.p("normal_angle") * kDeg);

  // Height band the walls must span.
  std::vector<double> ys;
  for (const Vec3& q : d.down.positions) ys.push_back(q.y());
  const double floor_y =
      d.floor ? -d.floor->plane.d / d.floor->plane.normal.y() : percentile(ys, 0.01);
  const double ceil_y =
      d.ceiling ? -d.ceiling->plane.d / d.ceiling->plane.normal.y() : percentile(ys, 0.99);
  const double room_h = ceil_y - floor_y;
  if (room_h <= 0.3)
    ctx.fail("room height " + std::to_string(room_h) + " m is too small for walls");

  std::vector<uint32_t> cand;
  for (uint32_t i = 0; i < d.down.size(); ++i)
    if (d.down.labels[i] == PointCloud::kUnlabelled && std::abs(d.down.normals[i].y()) <= sin_n &&
        d.down.positions[i].y() > floor_y - 0.1 && d.down.positions[i].y() < ceil_y + 0.1)
      cand.push_back(i);

  WallDetectionParams wp;
  wp.distance = ctx.p("distance");
  wp.max_tilt_rad = ctx.p("angle") * kDeg;
  wp.cos_normal = std::cos(ctx.p("inlier_normal_angle") * kDeg);
  wp.iterations = ctx.params.get_int("walls.iterations");
  wp.max_planes = ctx.params.get_int("walls.max_planes");
  wp.min_points = size_t(ctx.p("min_points"));
  wp.cluster_epsilon = ctx.p("cgal_cluster");
  wp.probability = ctx.p("cgal_probability");
  const bool cgal = ctx.params.get_choice("walls.method") == "cgal";
  if (cgal) {
    // Efficient RANSAC scores candidates on samples: it needs tighter normal
    // agreement and denser shapes than the axis-constrained PCL loop.
    wp.cos_normal = std::cos(ctx.p("cgal_normal_angle") * kDeg);
    wp.min_points = size_t(ctx.p("cgal_min_points"));
  }
  const InlierSets sets =
      cgal ? detect_walls_cgal(d.down, cand, wp) : detect_walls_pcl(d.down, cand, wp);
  ctx.step(0.7);

  std::vector<Piece> pieces;
  for (const auto& s : sets) {
    auto ps = split_pieces(d.down, s, ctx.p("piece_gap"), wp.min_points / 2);
    for (auto& p : ps) {
      measure(d.down, p);
      pieces.push_back(std::move(p));
    }
  }
  d.wall_candidates = pieces.size();

  // Merge near-coplanar pieces (one wall split by a door, or found twice).
  std::vector<size_t> group(pieces.size());
  std::iota(group.begin(), group.end(), 0);
  std::function<size_t(size_t)> root = [&](size_t i) {
    return group[i] == i ? i : group[i] = root(group[i]);
  };
  const double cos_merge = std::cos(ctx.p("merge_angle") * kDeg);
  for (size_t i = 0; i < pieces.size(); ++i)
    for (size_t j = i + 1; j < pieces.size(); ++j)
      if (coplanar(d.down, pieces[i], pieces[j], cos_merge, ctx.p("merge_distance"),
                   ctx.p("merge_gap")))
        group[root(i)] = root(j);
  std::map<size_t, Piece> merged;
  for (size_t i = 0; i < pieces.size(); ++i) {
    Piece& m = merged[root(i)];
    m.inliers.insert(m.inliers.end(), pieces[i].inliers.begin(), pieces[i].inliers.end());
  }

  const double min_h = ctx.p("min_height") * room_h, min_len = ctx.p("min_length");
  const double min_h_edge = std::min(ctx.p("edge_min_height"), ctx.p("min_height")) * room_h;
  const V2 centre = [&] {
    V2 c = V2::Zero();
    if (!d.outline.footprint.empty()) {
      for (const auto& q : d.outline.footprint[0]) c += q.cast<double>();
      return V2(c / double(d.outline.footprint[0].size()));
    }
    for (const Vec3& q : d.down.positions) c += V2(q.x(), q.z());
    return V2(c / double(d.down.size()));
  }();
  const double cos_in = std::cos(ctx.p("inlier_normal_angle") * kDeg);
  const double behind_min = ctx.p("behind_min"), behind_max = ctx.p("behind_max");
  std::vector<std::pair<double, Segment>> walls;
  for (auto& [key, m] : merged) {
    m.plane = vertical_plane(d.down.positions, m.inliers);
    measure(d.down, m);
    std::vector<double> wy;
    for (uint32_t i : m.inliers) wy.push_back(d.down.positions[i].y());
    const double y0 = percentile(wy, 0.02), y1 = percentile(wy, 0.98);
    const double len = m.t1 - m.t0;

    // Into the room: the side of the wall that lies inside the footprint.
    const V2 mid = (m.a + m.b) / 2, n2(m.plane.normal.x(), m.plane.normal.z());
    bool flip = false, boundary = false;
    if (!d.outline.footprint.empty()) {
      const auto& fp = d.outline.footprint[0];
      const bool front = inside(fp, mid + 0.3 * n2), back = inside(fp, mid - 0.3 * n2);
      flip = front == back ? n2.dot(centre - mid) < 0 : back;
      boundary = front != back;  // the room on one side, nothing scanned on the other
    } else {
      flip = n2.dot(centre - mid) < 0;
    }
    if (flip) {
      m.plane.normal = -m.plane.normal;
      m.plane.d = -m.plane.d;
      std::swap(m.a, m.b);
      std::swap(m.t0, m.t1);
      m.t0 = -m.t0;
      m.t1 = -m.t1;
    }

    // A parallel surface a little behind it means it stands in front of a
    // wall: a cabinet or wardrobe front, not the room's boundary.
    size_t behind = 0;
    if (behind_max > behind_min) {
      const V2 dir = along(m.plane);
      for (uint32_t i : cand) {
        const Vec3& q = d.down.positions[i];
        const double sd = m.plane.signed_distance(q.cast<double>());
        // Up to the ceiling: behind a wardrobe only the wall above it is seen.
        if (sd > -behind_min || sd < -behind_max || q.y() < y0 || q.y() > ceil_y) continue;
        const double t = dir.dot(V2(q.x(), q.z()));
        if (t < m.t0 || t > m.t1) continue;
        if (std::abs(d.down.normals[i].cast<double>().dot(m.plane.normal)) >= cos_in) ++behind;
      }
    }
    std::string reason;
    // On the footprint's edge a wall may be seen lower: wearers rarely look up.
    if (y1 - y0 < (boundary ? min_h_edge : min_h))
      reason = "spans " + std::to_string(y1 - y0) + " m of the " + std::to_string(room_h) +
               (boundary ? " m room height (walls.edge_min_height)"
                         : " m room height (walls.min_height; inside the footprint)");
    else if (len < min_len)
      reason = "length " + std::to_string(len) + " m (walls.min_length)";
    else if (double(behind) > ctx.p("behind_share") * double(m.inliers.size()))
      reason = "a parallel surface lies behind it: furniture in front of a wall (walls.behind_*)";

    Segment s;
    s.kind = reason.empty() ? "wall" : "rejected";
    s.plane = m.plane;
    s.inliers = std::move(m.inliers);
    s.length = len;
    s.height = y1 - y0;
    s.area = double(s.inliers.size()) * d.voxel * d.voxel;
    s.start = m.a;
    s.end = m.b;
    if (!reason.empty()) {
      ++d.wall_rejected;
      d.rejected_walls.push_back({std::move(s), reason});
      continue;
    }
    walls.emplace_back(std::atan2(mid.y() - centre.y(), mid.x() - centre.x()), std::move(s));
  }
  // Ids by azimuth around the room centre: the same input gives the same ids.
  std::sort(walls.begin(), walls.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [az, s] : walls) {
    s.id = "wall-" + std::to_string(d.walls.size() + 1);
    for (uint32_t i : s.inliers) d.down.labels[i] = int32_t(2 + d.walls.size());
    d.walls.push_back(std::move(s));
  }
  if (d.walls.empty()) d.warnings["walls"].push_back("no walls found");
}

}  // namespace

StageDef walls_stage() {
  return {"walls",
          "Walls",
          {
              choice_param("walls.method", "Algorithm", {"pcl", "cgal"}, 0,
                           "pcl: repeated SACSegmentation; cgal: Efficient RANSAC"),
              real_param("walls.normal_angle", "Normal band", "deg", 5, 60, 30,
                         "points whose normal is within this of horizontal are candidates"),
              real_param("walls.inlier_normal_angle", "Inlier normal cone", "deg", 5, 90, 35,
                         "an inlier's normal must be within this of the plane's"),
              real_param("walls.distance", "Inlier distance", "m", 0.005, 0.2, 0.03,
                         "points within this of a plane are its inliers"),
              real_param("walls.angle", "Max plane tilt", "deg", 0.5, 20, 3,
                         "how far from vertical a wall plane may be"),
              int_param("walls.iterations", "RANSAC iterations", 10, 20000, 300,
                        "iterations per plane (pcl)"),
              int_param("walls.max_planes", "Max planes", 1, 200, 40,
                        "candidate planes before validation"),
              int_param("walls.min_points", "Min points", 5, 100000, 40,
                        "smaller candidate planes end the search"),
              real_param("walls.cgal_probability", "CGAL miss probability", "", 0.001, 0.5, 0.05,
                         "chance that Efficient RANSAC misses the largest plane (cgal)"),
              real_param("walls.cgal_normal_angle", "CGAL normal cone", "deg", 1, 60, 15,
                         "an inlier's normal must be within this of the plane's (cgal)"),
              real_param("walls.cgal_cluster", "CGAL cluster distance", "m", 0.02, 2, 0.12,
                         "points of one shape must connect within this (cgal)"),
              int_param("walls.cgal_min_points", "CGAL min points", 10, 100000, 150,
                        "smallest shape Efficient RANSAC reports (cgal)"),
              real_param("walls.piece_gap", "Piece gap", "m", 0.05, 3, 0.3,
                         "inliers farther apart than this along a plane are separate pieces"),
              real_param("walls.merge_angle", "Merge angle", "deg", 0.5, 30, 5,
                         "pieces closer in angle than this may be merged"),
              real_param("walls.merge_distance", "Merge distance", "m", 0.005, 1, 0.08,
                         "pieces closer in offset than this may be merged"),
              real_param("walls.merge_gap", "Merge gap", "m", 0, 10, 1.5,
                         "pieces on one plane with a gap below this (a door) are one wall"),
              real_param("walls.behind_min", "Behind from", "m", 0, 2, 0.3,
                         "furniture test: look for a parallel surface from this far behind..."),
              real_param("walls.behind_max", "Behind to", "m", 0, 3, 1.0,
                         "...to this far behind a candidate (equal to behind_min: test off)"),
              real_param("walls.behind_share", "Behind share", "ratio", 0, 5, 0.15,
                         "a candidate with more points than this share behind it is furniture"),
              real_param("walls.min_height", "Min height", "ratio", 0.1, 1, 0.6,
                         "a wall spans at least this share of the floor-to-ceiling height"),
              real_param("walls.edge_min_height", "Min height at the edge", "ratio", 0.1, 1, 0.4,
                         "the same, for candidates on the footprint's edge (walls seen low)"),
              real_param("walls.min_length", "Min length", "m", 0.1, 20, 0.6,
                         "shorter vertical pieces (pillar faces, furniture sides) are not walls"),
          },
          run_walls};
}

}  // namespace holo
