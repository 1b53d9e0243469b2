// The real HoloLens scans in ../shared/data (skipped when it is absent): each
// loads and gives a floor, a ceiling where the scan saw one, and walls.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "error.h"
#include "testing/outline_metrics.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

struct RealCase {
  std::string file;
  bool has_ceiling;
  size_t min_walls;
  double min_floor_area;                                       // m2 seen
  std::vector<std::pair<std::string, std::string>> sets = {};  // what a technician would tune
  double floor_y = 0;  // expected floor height (scan frame) where SOURCE.md states one, or 0
  // The outline against tests/data/annotations/<folder>.json: the IoU it
  // reaches at least (issue 9 asks 0.9 of every scan; see the README's table).
  double min_iou = 0.9;
  double max_corner_ratio = 1.5;  // found corners per annotated corner, at most
  size_t rooms = 1;               // rooms the layout parts the scan into
};

class RealScan : public ::testing::TestWithParam<RealCase> {
 protected:
  // One run per scan, shared by the checks that run in the same process.
  static const Pipeline& run(const RealCase& c) {
    static std::map<std::string, std::unique_ptr<Pipeline>> done;
    auto& p = done[c.file];
    if (!p) {
      p = std::make_unique<Pipeline>();
      for (const auto& [id, v] : c.sets) p->set_param(id, v);
      p->set_scan_path(shared_data(c.file));
      p->run_all();
    }
    return *p;
  }
};

TEST_P(RealScan, FindsFloorCeilingAndWalls) {
  const RealCase& c = GetParam();
  if (shared_data(c.file).empty()) GTEST_SKIP() << "../shared/data/" << c.file << " absent";
  const Pipeline& p = run(c);
  const Pipeline& d = p;
  ASSERT_TRUE(d.get<FloorOut>().floor.has_value()) << c.file;
  EXPECT_GT(d.get<FloorOut>().floor->area, c.min_floor_area);
  if (c.floor_y != 0) {
    EXPECT_NEAR(d.get<AlignOut>().to_scan(d.get<FloorOut>().floor->plane).d, -c.floor_y, 0.1);
  }
  // Gravity: the scans are Y up within a few degrees.
  EXPECT_LT(angle_deg(d.get<AlignOut>().up, Vec3d::UnitY()), 3.0);
  EXPECT_GT(d.get<FloorOut>().floor->plane.normal.y(), 0.99);
  if (c.has_ceiling) {
    ASSERT_TRUE(d.get<FloorOut>().ceiling.has_value()) << c.file;
    const double h =
        -d.get<FloorOut>().ceiling->plane.d / d.get<FloorOut>().ceiling->plane.normal.y() +
        d.get<FloorOut>().floor->plane.d / d.get<FloorOut>().floor->plane.normal.y();
    EXPECT_GT(h, 2.2);
    EXPECT_LT(h, 3.5);
  }
  EXPECT_GE(d.get<WallsOut>().walls.size(), c.min_walls);
  for (const auto& w : d.get<WallsOut>().walls) {
    EXPECT_LT(std::abs(w.plane.normal.y()), 1e-6);  // vertical in the aligned frame
    EXPECT_GT(w.length, 0.5);
  }
}

TEST_P(RealScan, GivesAWatertightShellAndAnObjectList) {
  const RealCase& c = GetParam();
  if (shared_data(c.file).empty()) GTEST_SKIP() << "../shared/data/" << c.file << " absent";
  const Pipeline& p = run(c);
  const Pipeline& d = p;
  const ShellOut& s = d.get<ShellOut>();
  EXPECT_TRUE(s.watertight) << s.check;
  EXPECT_EQ(s.ceiling_from_scan_top, !c.has_ceiling);
  // The shell's floor covers most of the footprint the scan covers (it may
  // reach past it between walls seen facing each other: OutlineMatchesTheAnnotation).
  EXPECT_GT(s.floor_area, 0.6 * d.get<OutlineOut>().footprint_area);
  EXPECT_GT(s.height, 2.0);
  EXPECT_LT(s.height, 3.5);
  // Objects lie inside the room and none is the room itself.
  size_t in_objects = 0;
  for (const auto& o : d.get<ObjectsOut>().objects) {
    in_objects += o.points.size();
    EXPECT_GT(o.box.min.y(), s.floor_y - 0.01) << o.id;
    EXPECT_LT(o.box.max.y(), s.ceiling_y + 0.01) << o.id;
    EXPECT_LT(o.width, 8.0) << o.id;
  }
  EXPECT_LE(in_objects, d.get<InteriorOut>().points.size());
  EXPECT_LT(double(d.get<InteriorOut>().points.size()),
            0.6 * double(d.get<DownsampleOut>().cloud.size()));
}

// The hand-drawn outline (scan frame x, z) in the pipeline's aligned frame.
Ring annotated_outline(const std::string& folder, const Pipeline& p) {
  std::ifstream in(std::string(HOLORECON_SOURCE_DIR) + "/tests/data/annotations/" + folder +
                   ".json");
  if (!in) return {};
  const nlohmann::json doc = nlohmann::json::parse(in);
  const Plane floor = p.get<AlignOut>().to_scan(p.get<FloorOut>().floor->plane);
  const double y = -floor.d / floor.normal.y();
  Ring r;
  for (const auto& c : doc.at("outline")) {
    const Vec3d a =
        p.get<AlignOut>().to_aligned_frame(Vec3d(c[0].get<double>(), y, c[1].get<double>()));
    r.emplace_back(a.x(), a.z());
  }
  return r;
}

TEST_P(RealScan, OutlineMatchesTheAnnotation) {
  const RealCase& c = GetParam();
  if (shared_data(c.file).empty()) GTEST_SKIP() << "../shared/data/" << c.file << " absent";
  const Pipeline& p = run(c);
  const std::string folder = c.file.substr(0, c.file.find('/'));
  const Ring truth = annotated_outline(folder, p);
  ASSERT_GE(truth.size(), 3u) << "no annotation for " << folder;
  const OutlineScore sc = score_outline(p.get<LayoutOut>().polygon, truth);
  std::cout << "  " << folder << ": " << sc.describe() << "\n";
  EXPECT_GE(sc.iou, c.min_iou) << sc.describe();
  EXPECT_LE(double(sc.corners), c.max_corner_ratio * double(sc.true_corners)) << sc.describe();
  EXPECT_EQ(p.get<LayoutOut>().rooms.size(), c.rooms);
}

std::string name(const ::testing::TestParamInfo<RealCase>& i) {
  std::string s = i.param.file.substr(0, i.param.file.find('/'));
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(
    Shared, RealScan,
    ::testing::Values(
        // mrtk: the space right of its right wall, where the wearer went
        // through a door and looked back at the wall, is room-2.
        RealCase{"hololens_mrtk_example_room/ExampleSpatialMesh.room",
                 true,
                 3,
                 20,
                 {},
                 -1.0,
                 0.9,
                 1.5,
                 2},
        RealCase{"hololens_obj_collabxr/SRMesh.obj", true, 2, 2, {}, -0.8},
        RealCase{"hololens_obj_indelens/SRMesh.obj", false, 1, 3, {}, -1.2},
        RealCase{"hololens_obj_labelplace/SpatialMapping.obj", false, 1, 5, {}, -1.1},
        // A partial scan that saw under 1 m2 of floor: found with the defaults.
        RealCase{"hololens_obj_reality/SpatialMapping.obj", false, 0, 0.5, {}, -1.1}),
    name);

// Point clouds from other sensors still load and run without a crash.
TEST(RealClouds, PclScansRunThrough) {
  for (const std::string f : {"pcl_room_scans/room_scan1.pcd", "pcl_office1/office1_finite.ply"}) {
    const std::string path = shared_data(f);
    if (path.empty()) GTEST_SKIP() << "../shared/data absent";
    Pipeline p;
    p.set_scan_path(path);
    // They are not rooms seen from inside: a later stage may refuse, by name.
    try {
      p.run_all();
    } catch (const StageError& e) {
      EXPECT_GE(Pipeline::stage_index(e.stage()), Pipeline::stage_index("shell")) << e.what();
    }
    EXPECT_GT(p.get<DownsampleOut>().cloud.size(), 1000u);
  }
}

}  // namespace
}  // namespace holo::testing
