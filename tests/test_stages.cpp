// Every stage on synthetic rooms of every layout over several seeds, checked
// against the generator's ground truth.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "stages/stage.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

struct Case {
  std::string layout;
  uint32_t seed;
  std::string method;  // walls.method
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.layout << " seed " << c.seed << " " << c.method;
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string s =
      info.param.layout + "_" + std::to_string(info.param.seed) + "_" + info.param.method;
  for (char& c : s)
    if (c == '-') c = '_';
  return s;
}

class RoomTest : public ::testing::TestWithParam<Case> {
 protected:
  static std::map<std::string, std::shared_ptr<RunResult>>& cache() {
    static std::map<std::string, std::shared_ptr<RunResult>> c;
    return c;
  }
  // One pipeline run per case, shared by the checks below.
  const RunResult& result() {
    const Case& c = GetParam();
    const std::string key = c.layout + std::to_string(c.seed) + c.method;
    auto& slot = cache()[key];
    if (!slot) {
      SynthOptions o;
      o.layout = c.layout;
      o.seed = c.seed;
      slot = std::make_shared<RunResult>(run_synthetic(o, {{"walls.method", c.method}}));
    }
    return *slot;
  }
  // A point on the true floor below the head (the scan origin).
  static Vec3d on_plane(const Plane& p, const Vec3d& q) {
    return q - p.signed_distance(q) * p.normal;
  }
};

TEST_P(RoomTest, CleanRemovesHallucinationsAndKeepsTheRoom) {
  const auto& r = result();
  const Pipeline& d = *r.pipeline;
  EXPECT_GE(d.get<CleanOut>().stats.isolated_pieces, r.room.truth.hallucinations.size());
  // No triangle is left near a fragment centre.
  for (const Vec3d& h : r.room.truth.hallucinations)
    for (const Vec3& v : d.get<CleanOut>().mesh.vertices)
      ASSERT_GT((v.cast<double>() - h).norm(), 0.1) << "fragment kept";
  // Welding joined the chunk seams and almost every real triangle survived.
  EXPECT_LT(d.get<CleanOut>().stats.vertices_out, d.get<CleanOut>().stats.vertices_in);
  EXPECT_GT(double(d.get<CleanOut>().stats.triangles_out),
            0.98 * double(d.get<CleanOut>().stats.triangles_in));
}

TEST_P(RoomTest, AlignFindsUp) {
  const auto& r = result();
  EXPECT_LT(angle_deg(r.pipeline->get<AlignOut>().up, r.room.truth.up), 0.5);
}

TEST_P(RoomTest, DownsampleKeepsOnePointPerVoxel) {
  const Pipeline& d = *result().pipeline;
  EXPECT_LT(d.get<DownsampleOut>().cloud.size(), d.get<AlignOut>().cloud.size());
  EXPECT_GT(d.get<DownsampleOut>().cloud.size(), d.get<AlignOut>().cloud.size() / 20);
  EXPECT_EQ(d.get<DownsampleOut>().cloud.normals.size(), d.get<DownsampleOut>().cloud.size());
}

TEST_P(RoomTest, OutlineFootprintMatchesFloorArea) {
  const auto& r = result();
  const double truth = r.room.truth.floor_area;
  // The hull runs through cell centres along the walls: within 10 %.
  EXPECT_NEAR(r.pipeline->get<OutlineOut>().footprint_area, truth, 0.1 * truth);
  EXPECT_GT(r.pipeline->get<OutlineOut>().hull.get().triangle_count(), 10u);
}

TEST_P(RoomTest, FloorAndCeilingWithin1DegAnd2Cm) {
  const auto& r = result();
  const Pipeline& d = *r.pipeline;
  const GroundTruth& gt = r.room.truth;
  ASSERT_TRUE(d.get<FloorOut>().floor.has_value());
  ASSERT_TRUE(d.get<FloorOut>().ceiling.has_value());
  for (const auto& [seg, truth] : {std::pair{&*d.get<FloorOut>().floor, gt.floor},
                                   std::pair{&*d.get<FloorOut>().ceiling, gt.ceiling}}) {
    const PlaneError e =
        plane_error(d.get<AlignOut>().to_scan(seg->plane), truth, on_plane(truth, Vec3d::Zero()));
    EXPECT_LT(e.angle_deg, 1.0) << seg->id;
    EXPECT_LT(e.distance_m, 0.02) << seg->id;
  }
}

TEST_P(RoomTest, EveryWallFoundWithin2DegAnd3CmAndNothingElse) {
  const auto& r = result();
  const Pipeline& d = *r.pipeline;
  const GroundTruth& gt = r.room.truth;
  const double mid_h = gt.ceiling_height / 2;
  auto wall_point = [&](const GtWall& w) { return Vec3d((w.a + w.b) / 2 + mid_h * gt.up); };
  for (const GtWall& w : gt.walls) {
    double best_angle = 180, best_dist = 1e9;
    for (const Segment& s : d.get<WallsOut>().walls) {
      const PlaneError e = plane_error(d.get<AlignOut>().to_scan(s.plane), w.plane, wall_point(w));
      if (e.angle_deg < 10 && e.distance_m < best_dist) {
        best_dist = e.distance_m;
        best_angle = e.angle_deg;
      }
    }
    EXPECT_LT(best_angle, 2.0) << w.id << " (length " << w.length << " m)";
    EXPECT_LT(best_dist, 0.03) << w.id << " (length " << w.length << " m)";
  }
  // Every reported wall is a true wall: no furniture side, no pillar face.
  for (const Segment& s : d.get<WallsOut>().walls) {
    const Plane p = d.get<AlignOut>().to_scan(s.plane);
    bool matched = false;
    for (const GtWall& w : gt.walls) {
      const PlaneError e = plane_error(p, w.plane, wall_point(w));
      if (e.angle_deg < 5 && e.distance_m < 0.1) matched = true;
    }
    EXPECT_TRUE(matched) << s.id << " is not a wall: length " << s.length << ", height "
                         << s.height;
  }
  EXPECT_EQ(d.get<WallsOut>().walls.size(), gt.walls.size());
}

TEST_P(RoomTest, WallNormalsPointIntoTheRoom) {
  const auto& r = result();
  const Pipeline& d = *r.pipeline;
  for (const Segment& s : d.get<WallsOut>().walls) {
    const Plane p = d.get<AlignOut>().to_scan(s.plane);
    double best = 1e9;
    const GtWall* match = nullptr;
    for (const GtWall& w : r.room.truth.walls) {
      const double dist = std::abs(p.signed_distance((w.a + w.b) / 2));
      if (std::abs(p.normal.dot(w.plane.normal)) > 0.99 && dist < best) {
        best = dist;
        match = &w;
      }
    }
    ASSERT_NE(match, nullptr) << s.id;
    EXPECT_GT(p.normal.dot(match->plane.normal), 0.99) << s.id << " faces out of the room";
  }
}

std::vector<Case> all_cases() {
  std::vector<Case> cs;
  for (const auto& l : synth_layouts())
    for (uint32_t seed : {1u, 2u, 3u}) cs.push_back({l, seed, "pcl"});
  for (const auto& l : synth_layouts()) cs.push_back({l, 4u, "cgal"});
  for (const auto& l : synth_layouts()) cs.push_back({l, 5u, "histogram"});
  return cs;
}

INSTANTIATE_TEST_SUITE_P(Synthetic, RoomTest, ::testing::ValuesIn(all_cases()), case_name);

}  // namespace
}  // namespace holo::testing
