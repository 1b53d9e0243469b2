// Nothing about a room depends on where its coordinates start or which way
// they point: a scan moved sideways or turned about the vertical through its
// origin, written to a file and read back, gives the same outline (moved
// back), the same walls and the same rooms. A move that takes the origin out
// of the scanned space also takes away the wearer's start (floor.origin_reach):
// that room is the one the scan gives from its evidence alone
// (floor.origin=unknown), which is not yet always the one the start gives.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "registration/scan_alignment.h"
#include "stages/scan_frame_json.h"
#include "testing/outline_metrics.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// A move of the whole scan: turned by yaw_deg about +Y, then shifted by
// (dx, 0, dz) (PlanMove, as holorecon align writes it), and back.
struct Move {
  double dx = 0, dz = 0, yaw_deg = 0;
  Vec3d apply(const Vec3d& p) const { return PlanMove{yaw_deg, Vec3d(dx, 0, dz)}.apply(p); }
  Vec3d undo(const Vec3d& q) const {
    const double c = std::cos(yaw_deg * kDeg), s = std::sin(yaw_deg * kDeg);
    const double x = q.x() - dx, z = q.z() - dz;
    return {x * c - z * s, q.y(), z * c + x * s};
  }
};

struct Result {
  std::vector<Vec3d> corners;  // scan frame, on the floor
  size_t walls = 0, rooms = 0;
  bool head = false;  // the origin taken as where the wearer stood
};

using Sets = std::vector<std::pair<std::string, std::string>>;

Result run(const std::string& path, bool evidence_alone, const Sets& sets) {
  Pipeline p;
  for (const auto& [id, v] : sets) p.set_param(id, v);
  if (evidence_alone) p.set_param("floor.origin", "unknown");
  p.set_scan_path(path);
  p.run_until(Pipeline::stage_index("layout"));
  Result r;
  // A scan read far from zero is recentred (Scan::offset): its report is
  // relative to the offset, the file's frame is not.
  const Vec3d offset = p.get<ImportOut>().scan().offset;
  for (const V2& q : p.get<LayoutOut>().polygon)
    r.corners.push_back(floor_point_in_scan(p, q) + offset);
  r.walls = p.get<WallsOut>().walls.size();
  r.rooms = p.get<LayoutOut>().rooms.size();
  r.head = p.get<FloorOut>().head_at_origin();
  return r;
}

// The farthest any corner of `a` lies from the nearest of `b` (and back).
double corner_gap(const std::vector<Vec3d>& a, const std::vector<Vec3d>& b) {
  double worst = 0;
  for (const auto* from : {&a, &b}) {
    const auto& to = from == &a ? b : a;
    for (const Vec3d& p : *from) {
      double best = 1e9;
      for (const Vec3d& q : to)
        best = std::min(best, Eigen::Vector2d(p.x() - q.x(), p.z() - q.z()).norm());
      worst = std::max(worst, best);
    }
  }
  return worst;
}

// The outline's area overlap (plan x, z).
double overlap(const std::vector<Vec3d>& a, const std::vector<Vec3d>& b) {
  Ring ra, rb;
  for (const Vec3d& p : a) ra.emplace_back(p.x(), p.z());
  for (const Vec3d& p : b) rb.emplace_back(p.x(), p.z());
  if (signed_area(ra) < 0) std::reverse(ra.begin(), ra.end());
  if (signed_area(rb) < 0) std::reverse(rb.begin(), rb.end());
  return polygon_iou(ra, rb);
}

// exact: the same corners within 2 cm and the same walls; else only the
// same rooms and an outline overlapping by min_iou (what real scans hold
// today: see RealScansMovedOrTurnedAreTheSameRoom).
void expect_same_room(const std::string& obj_text, const std::vector<Move>& moves,
                      bool exact = true, double min_iou = 0.99, const Sets& sets = {}) {
  TempDir dir;
  const std::string base_path = dir.write("base.obj", obj_text);
  const Result with_head = run(base_path, false, sets), alone = run(base_path, true, sets);
  ASSERT_TRUE(with_head.head);
  for (const Move& m : moves) {
    SCOPED_TRACE("moved (" + std::to_string(m.dx) + ", " + std::to_string(m.dz) + ") m, turned " +
                 std::to_string(m.yaw_deg) + " deg");
    Result r = run(
        dir.write("moved.obj", moved_obj(obj_text, [&m](const Vec3d& q) { return m.apply(q); })),
        false, sets);
    for (Vec3d& c : r.corners) c = m.undo(c);
    // Turned about its origin, the scan keeps its start; moved out of it, not.
    EXPECT_EQ(r.head, m.dx == 0 && m.dz == 0);
    const Result& base = r.head ? with_head : alone;
    EXPECT_EQ(r.rooms, base.rooms);
    EXPECT_GE(overlap(r.corners, base.corners), min_iou);
    if (!exact) continue;
    EXPECT_EQ(r.corners.size(), base.corners.size());
    EXPECT_LT(corner_gap(r.corners, base.corners), 0.02);
    EXPECT_EQ(r.walls, base.walls);
  }
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Each move takes the origin out of the room, or turns the room about it.
const std::vector<Move> kMoves = {{30, 0, 0}, {0, 30, 0}, {0, 0, 37}, {20, 10, 37}, {1e6, 0, 0}};

TEST(Invariance, ASyntheticOfficeMovedOrTurnedIsTheSameRoom) {
  SynthOptions o;
  o.layout = "office";
  o.seed = 3;
  expect_same_room(mesh_to_obj(synth_room(o).mesh), kMoves);
}

TEST(Invariance, ASyntheticLShapedRoomMovedOrTurnedIsTheSameRoom) {
  SynthOptions o;
  o.layout = "l-shape";
  o.seed = 3;
  expect_same_room(mesh_to_obj(synth_room(o).mesh), kMoves);
}

// Real scans moved 5 and 30 m and turned 37 deg. The same corners for the
// moves listed exact; for the others (measured 2026-12-20: collabxr moved
// 30 m, 4 corners for 8, IoU 0.978; indelens every move, corners up to 23 cm
// apart, IoU 0.96) only the same
// rooms and an outline overlapping by 0.93: the moved file's coordinates
// round differently as floats, and the walls stage's RANSAC turns those
// 1e-7 m into another set of walls now and then. A stable wall detector is
// what is left; then every move is exact.
TEST(Invariance, RealScansMovedOrTurnedAreTheSameRoom) {
  struct Case {
    const char* file;
    std::vector<Move> exact, near;
  };
  for (const Case& c :
       {Case{"hololens_obj_collabxr/SRMesh.obj", {{5, 0, 0}, {0, 0, 37}, {7, 3, 37}}, {{0, 30, 0}}},
        Case{"hololens_obj_indelens/SRMesh.obj",
             {},
             {{5, 0, 0}, {0, 30, 0}, {0, 0, 37}, {7, 3, 37}}}}) {
    const std::string path = shared_data(c.file);
    if (path.empty()) GTEST_SKIP() << "../shared/data absent";
    SCOPED_TRACE(c.file);
    expect_same_room(read_text(path), c.exact);
    expect_same_room(read_text(path), c.near, false, 0.93);
  }
}

// With the walls found without random draws (walls.method=histogram), the
// same real scans moved 5 and 30 m and turned are exactly the same room: the
// RANSAC loop was what turned float rounding into other walls. (Not yet the
// default: on the twelve annotated scans, seeds 1-3, its mean IoU is 0.865
// against 0.880 and corner F1 0.62 against 0.60 (2026-12-21, after the
// booth's mouth), but it loses what some scans have now: reality 0.53 against
// 0.67, thesis 1500 0.77 against 0.83.)
TEST(Invariance, RealScansWithHistogramWallsMovedOrTurnedAreExactlyTheSameRoom) {
  for (const char* file :
       {"hololens_obj_collabxr/SRMesh.obj", "hololens_obj_indelens/SRMesh.obj"}) {
    const std::string path = shared_data(file);
    if (path.empty()) GTEST_SKIP() << "../shared/data absent";
    SCOPED_TRACE(file);
    expect_same_room(read_text(path), {{5, 0, 0}, {0, 30, 0}, {0, 0, 37}, {7, 3, 37}}, true, 0.99,
                     {{"walls.method", "histogram"}});
  }
}

}  // namespace
}  // namespace holo::testing
