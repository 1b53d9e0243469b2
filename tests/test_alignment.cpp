// holorecon align: two scans of one room brought into one frame. A scan and
// a moved copy give back the move; the thesis room's three sessions
// (../shared/data, skipped when absent) fit each other and close the loop.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/read_file.h"
#include "registration/scan_alignment.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

std::unique_ptr<Pipeline> run_to_floor(const std::string& path) {
  auto p = std::make_unique<Pipeline>();
  p->set_scan_path(path);
  p->run_until(Pipeline::stage_index("floor"));
  return p;
}

TEST(Alignment, AMovedCopyGivesTheMoveBack) {
  TempDir dir;
  SynthOptions o;
  o.layout = "office";
  o.seed = 3;
  const std::string obj = mesh_to_obj(synth_room(o).mesh);
  const PlanMove truth{37, Vec3d(2, 0.25, -1)};
  const auto a = run_to_floor(dir.write("a.obj", obj));
  const auto b = run_to_floor(
      dir.write("b.obj", moved_obj(obj, [&truth](const Vec3d& q) { return truth.apply(q); })));
  const ScanAlignment s = align_scans(*a, *b);
  EXPECT_NEAR(s.move.yaw_deg, truth.yaw_deg, 0.05);
  EXPECT_LT((s.move.translation - truth.translation).norm(), 0.01);
  EXPECT_GT(s.inlier_share, 0.95);
}

// Each pair of sessions: most of A's walls on B's, and the loop 1500 -> 2500
// -> 4500 lands where 1500 -> 4500 does, within 3 cm across the room.
TEST(Alignment, TheThesisRoomsSessionsFitAndCloseTheLoop) {
  const std::string dir = shared_data("hololens2_uwp_thesisroom");
  if (dir.empty()) GTEST_SKIP() << "../shared/data absent";
  const auto s1 = run_to_floor(dir + "/1500Original.obj");
  const auto s2 = run_to_floor(dir + "/2500Original.obj");
  const auto s3 = run_to_floor(dir + "/4500Original.obj");
  const ScanAlignment a12 = align_scans(*s1, *s2), a23 = align_scans(*s2, *s3),
                      a13 = align_scans(*s1, *s3);
  for (const ScanAlignment* a : {&a12, &a23, &a13}) {
    EXPECT_GT(a->inlier_share, 0.9);
    EXPECT_LT(a->rms, 0.03);
  }
  // Points over the room (about 5 x 4 m round session 1's origin).
  for (const Vec3d& p : {Vec3d(-2, 0, -2), Vec3d(3, 0, -2), Vec3d(3, 0, 2), Vec3d(-2, 0, 2)})
    EXPECT_LT((a23.move.apply(a12.move.apply(p)) - a13.move.apply(p)).norm(), 0.03);
}

// The command writes the move as T.json.
TEST(Alignment, TheCommandWritesTheMove) {
  TempDir dir;
  SynthOptions o;
  o.layout = "rect";
  o.seed = 2;
  const std::string obj = mesh_to_obj(synth_room(o).mesh);
  dir.write("a.obj", obj);
  dir.write("b.obj", moved_obj(obj, [](const Vec3d& q) {
              return PlanMove{-20, Vec3d(0.5, 0, 1.5)}.apply(q);
            }));
  const std::string cmd = std::string("'") + HOLORECON_BINARY + "' align '" + dir.path("a.obj") +
                          "' '" + dir.path("b.obj") + "' --out '" + dir.path("T.json") +
                          "' -q > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const auto j = nlohmann::json::parse(read_file_bytes(dir.path("T.json")));
  EXPECT_NEAR(j["yaw_deg"].get<double>(), -20, 0.05);
  EXPECT_NEAR(j["translation"][0].get<double>(), 0.5, 0.01);
  EXPECT_NEAR(j["translation"][2].get<double>(), 1.5, 0.01);
}

// A scan that cannot be read, or one with no walls, is an error naming it,
// with its exit status, and no T.json.
TEST(Alignment, BadInputIsAnErrorAndWritesNothing) {
  TempDir dir;
  SynthOptions o;
  dir.write("room.obj", mesh_to_obj(synth_room(o).mesh));
  dir.write("flat.obj", "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\n");
  auto align = [&](const std::string& a) {
    const std::string cmd = std::string("'") + HOLORECON_BINARY + "' align '" + dir.path(a) +
                            "' '" + dir.path("room.obj") + "' --out '" + dir.path("T.json") +
                            "' > '" + dir.path("err.txt") + "' 2>&1";
    const int st = std::system(cmd.c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  };
  EXPECT_EQ(align("missing.obj"), 2);
  EXPECT_NE(read_file_bytes(dir.path("err.txt")).find("missing.obj"), std::string::npos);
  EXPECT_EQ(align("flat.obj"), 3);
  EXPECT_NE(read_file_bytes(dir.path("err.txt")).find("too few walls"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir.path("T.json")));
}

// --out naming one of the scans is refused before anything runs; the scan stays.
TEST(Alignment, ItNeverWritesOverAScan) {
  TempDir dir;
  SynthOptions o;
  const std::string obj = mesh_to_obj(synth_room(o).mesh);
  dir.write("a.obj", obj);
  dir.write("b.obj", obj);
  const std::string cmd = std::string("'") + HOLORECON_BINARY + "' align '" + dir.path("a.obj") +
                          "' '" + dir.path("b.obj") + "' --out '" + dir.path("b.obj") + "' > '" +
                          dir.path("err.txt") + "' 2>&1";
  const int st = std::system(cmd.c_str());
  EXPECT_EQ(WIFEXITED(st) ? WEXITSTATUS(st) : -1, 1);
  EXPECT_NE(read_file_bytes(dir.path("err.txt")).find("would be overwritten"), std::string::npos);
  EXPECT_EQ(read_file_bytes(dir.path("b.obj")), obj);
}

}  // namespace
}  // namespace holo::testing
