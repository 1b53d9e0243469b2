// A project of many scans (DIR/.holorecon-project.json): `holorecon project
// new` lists a folder's scans in their own frames and keeps a project it
// finds; --place brings sessions of one room into one frame (checked against
// the generator's truth) and leaves a room that overlaps none where it was;
// a bad project file is an error naming it and what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include <nlohmann/json.hpp>

#include "batch/batch_tasks.h"
#include "batch/project_file.h"
#include "batch/project_placement.h"
#include "batch/storey.h"
#include "error.h"
#include "io/read_file.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

SynthRoom room(const std::string& layout, uint32_t seed, uint32_t session) {
  SynthOptions o;
  o.layout = layout;
  o.seed = seed;
  o.session = session;
  o.max_tilt_deg = 0;  // a placement is a turn about +Y and a shift
  return synth_room(o);
}

TEST(Project, NewListsTheFoldersScansInTheirOwnFramesAndKeepsAProjectItFinds) {
  TempDir tmp;
  fs::create_directories(tmp.path("survey/sub"));
  tmp.write("survey/rect.obj", mesh_to_obj(room("rect", 2, 0).mesh));
  tmp.write("survey/sub/office.obj", mesh_to_obj(room("office", 2, 0).mesh));
  const std::string dir = tmp.path("survey"), file = project_file(dir);
  const CommandResult made = run_holorecon("project new '" + dir + "'");
  ASSERT_EQ(made.status, 0) << made.output;
  const Project p = parse_project(file);
  ASSERT_EQ(p.scans.size(), 2u);
  EXPECT_EQ(p.scans[0].path, "rect.obj");
  EXPECT_EQ(p.scans[1].path, "sub/office.obj");
  for (const ProjectScan& s : p.scans) {
    EXPECT_EQ(s.hash, scan_fingerprint(dir + "/" + s.path));
    EXPECT_EQ(s.placement.yaw_deg, 0);
    EXPECT_EQ(s.placement.translation, Vec3d::Zero());
    EXPECT_EQ(s.placed, "recorded");
  }
  EXPECT_EQ(project_json(p), json::parse(read_file_bytes(file)));  // read back as written

  // A project holds a person's placements: a second `new` leaves it.
  const std::string before = read_file_bytes(file);
  const CommandResult again = run_holorecon("project new '" + dir + "'");
  EXPECT_EQ(again.status, 1);
  EXPECT_NE(again.output.find("exists"), std::string::npos) << again.output;
  EXPECT_EQ(read_file_bytes(file), before);
  EXPECT_EQ(run_holorecon("project new --force '" + dir + "'").status, 0);

  fs::create_directories(tmp.path("empty"));
  const CommandResult none = run_holorecon("project new '" + tmp.path("empty") + "'");
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.output.find("holds no scan"), std::string::npos) << none.output;
  EXPECT_FALSE(fs::exists(project_file(tmp.path("empty"))));
}

// Two sessions of an office (another start pose and yaw, coverage, noise)
// and a corridor elsewhere: the second session is placed in the first's
// frame within 5 cm across the room and 0.5 deg of the truth; the corridor,
// which overlaps neither, keeps its own frame and says so.
TEST(Project, PlacingBringsSessionsOfOneRoomIntoOneFrame) {
  TempDir tmp;
  const SynthRoom one = room("office", 3, 1), two = room("office", 3, 2);
  fs::create_directories(tmp.path("rooms"));
  tmp.write("rooms/a-session1.obj", mesh_to_obj(one.mesh));
  tmp.write("rooms/b-session2.obj", mesh_to_obj(two.mesh));
  tmp.write("rooms/c-corridor.obj", mesh_to_obj(room("corridor", 5, 0).mesh));
  Project p = gather_project(tmp.path("rooms"));
  ASSERT_EQ(p.scans.size(), 3u);
  place_scans(p, {}, [](Pipeline& pl, const std::string& path) {
    pl.set_scan_path(path);
    pl.run_until(Pipeline::stage_index("floor"));
  });
  EXPECT_EQ(p.scans[0].placement.translation, Vec3d::Zero());
  const ProjectScan& s2 = p.scans[1];
  EXPECT_EQ(s2.placed, "aligned to a-session1.obj");
  EXPECT_GT(s2.placement_overlap, 0.5);
  // The truth: session 2's scan frame to session 1's (p_scan = R (p_room - head)).
  const GroundTruth &a = two.truth, &b = one.truth;
  const Eigen::Matrix3d r = b.rotation * a.rotation.transpose();
  const double yaw = std::atan2(r(0, 2), r(0, 0)) * 180 / std::numbers::pi;
  EXPECT_NEAR(std::remainder(s2.placement.yaw_deg - yaw, 360.0), 0, 0.5);
  for (const V2& c : one.truth.footprint) {
    const Vec3d in_two = a.rotation * (Vec3d(c.x(), 0, c.y()) - a.head);
    const Vec3d truth = r * in_two + b.rotation * (a.head - b.head);
    EXPECT_LT((s2.placement.apply(in_two) - truth).norm(), 0.05);
  }
  const ProjectScan& corridor = p.scans[2];
  EXPECT_EQ(corridor.placed, "recorded (overlaps no placed scan)");
  EXPECT_EQ(corridor.placement.translation, Vec3d::Zero());
  EXPECT_EQ(corridor.placement.yaw_deg, 0);
}

// `holorecon batch` over a project runs each scan with its session (a
// parameter of it in that run's report only); a second batch skips what is
// unchanged and runs again the scan whose session changed; the storey is
// written after the batch, and after `--summarize` of tasks run one by one.
TEST(Project, ABatchRunsEachScanWithItsSession) {
  TempDir tmp;
  fs::create_directories(tmp.path("survey"));
  tmp.write("survey/a.obj", mesh_to_obj(room("rect", 2, 0).mesh));
  tmp.write("survey/b.obj", mesh_to_obj(room("office", 2, 0).mesh));
  const std::string dir = tmp.path("survey"), out = tmp.path("out");
  Project p = gather_project(dir);
  p.scans[1].session = {{"params", {{"walls.distance", 0.04}}}};
  tmp.write("survey/" + std::string(kProjectFileName), project_json(p).dump());
  auto batch = [&] {
    const CommandResult r = run_holorecon("batch '" + project_file(dir) + "' --out '" + out + "'");
    EXPECT_EQ(r.status, 0) << r.output;
    return r.output;
  };
  auto distance = [&](const std::string& task) {
    const json report = json::parse(read_file_bytes(out + "/" + task + "/report.json"));
    return report["params"]["walls.distance"].get<double>();
  };
  EXPECT_NE(batch().find("the project"), std::string::npos);
  EXPECT_EQ(distance("b.obj"), 0.04);
  EXPECT_NE(distance("a.obj"), 0.04);  // the default
  EXPECT_NE(batch().find("2 unchanged"), std::string::npos);
  p.scans[1].session = {{"params", {{"walls.distance", 0.035}}}};
  tmp.write("survey/" + std::string(kProjectFileName), project_json(p).dump());
  const std::string third = batch();
  EXPECT_NE(third.find("(1 unchanged)"), std::string::npos) << third;
  EXPECT_EQ(third.find("(2 unchanged)"), std::string::npos) << third;
  EXPECT_EQ(distance("b.obj"), 0.035);
  const json storey = json::parse(read_file_bytes(out + "/storey.json"));
  EXPECT_EQ(storey["rooms"].size(), 2u);

  // Task by task (as GNU parallel or Slurm run them), then --summarize: the same storey.
  const std::string by_task = tmp.path("by-task");
  for (int k : {1, 2})
    EXPECT_EQ(run_holorecon("batch '" + dir + "' --task " + std::to_string(k) + " --out '" +
                            by_task + "'")
                  .status,
              0);
  ASSERT_EQ(run_holorecon("batch --summarize '" + by_task + "'").status, 0);
  EXPECT_EQ(json::parse(read_file_bytes(by_task + "/storey.json"))["rooms"], storey["rooms"]);
}

// The storey from the runs' reports: a room scanned from two linked scans
// (one placed on the other) is one room, from the better-seen scan; a room
// drawn over it from a scan nothing placed against them is a warning; a scan
// with no run is named; the plan draws every room with its name and area.
TEST(Storey, RoomsOfLinkedScansOverTheSameSpaceAreOneRoom) {
  TempDir tmp;
  auto report = [&](const std::string& name, const Ring& outline, double seen) {
    json corners = json::array(), walls = json::array();
    for (const V2& q : outline) corners.push_back({q.x(), -1.5, q.y()});
    for (size_t i = 0; i < outline.size(); ++i)
      walls.push_back({{"length_m", (outline[(i + 1) % outline.size()] - outline[i]).norm()},
                       {"seen_share", seen}});
    fs::create_directories(tmp.path("out/" + name));
    tmp.write(
        "out/" + name + "/report.json",
        json{{"layout", {{"walls", walls}, {"rooms", {{{"id", "room-1"}, {"outline", corners}}}}}}}
            .dump());
  };
  const Ring square = {{0, 0}, {4, 0}, {4, 5}, {0, 5}};
  Project p;
  p.dir = tmp.path("scans");
  for (const char* s : {"a.obj", "b.obj", "c.obj", "d.obj"}) {
    ProjectScan scan;
    scan.path = s;
    p.scans.push_back(scan);
  }
  // b's frame is a's turned 90 deg and shifted: its placement takes it back.
  p.scans[1].placement = {90, Vec3d(1, 0, 2)};
  p.scans[1].placed_on = "a.obj";
  Ring in_b;
  const PlanMove back = p.scans[1].placement;
  for (const V2& q : square) {
    // The point of b's frame that the placement takes to q: solve by the inverse turn.
    const double c = std::cos(-90 * std::numbers::pi / 180),
                 s = std::sin(-90 * std::numbers::pi / 180);
    const V2 d = q - V2(back.translation.x(), back.translation.z());
    in_b.push_back(V2(d.x() * c + d.y() * s, d.y() * c - d.x() * s));
  }
  report("a.obj", square, 0.6);
  report("b.obj", in_b, 0.9);
  report("c.obj", {{1, 1}, {5, 1}, {5, 6}, {1, 6}}, 0.8);  // unplaced, over the same floor
  const Storey s = build_storey(p, tmp.path("out"));
  ASSERT_EQ(s.rooms.size(), 2u);
  EXPECT_EQ(s.rooms[0].scan, "b.obj");  // the better seen of the two
  EXPECT_EQ(s.rooms[0].also, std::vector<std::string>{"a.obj room-1"});
  EXPECT_NEAR(s.rooms[0].area, 20, 1e-6);
  for (const V2& q : s.rooms[0].outline) EXPECT_NEAR(distance_to_ring(square, q), 0, 1e-9);
  EXPECT_EQ(s.rooms[1].scan, "c.obj");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("place one by hand"), std::string::npos);
  EXPECT_EQ(s.missing, std::vector<std::string>{"d.obj"});
  const std::string svg = storey_svg(s);
  EXPECT_NE(svg.find("b.obj room-1"), std::string::npos);
  EXPECT_NE(svg.find("20.0 m&#178; (2 scans)"), std::string::npos);
  EXPECT_NEAR(overlap_share({{0, 0}, {2, 0}, {2, 2}, {0, 2}}, square), 1.0, 1e-9);
  EXPECT_NEAR(overlap_share(square, {{0, 0}, {2, 0}, {2, 5}, {0, 5}}), 0.5, 0.01);
}

// The thesis room's three sessions (../shared/data; skipped when absent),
// a project placed and run as a batch: one room in the storey.
TEST(Storey, TheThesisRoomsThreeSessionsAreOneRoom) {
  const std::string data = shared_data("hololens2_uwp_thesisroom");
  if (data.empty()) GTEST_SKIP() << "../shared/data absent";
  TempDir tmp;
  fs::create_directories(tmp.path("thesis"));
  for (const char* f : {"1500Original.obj", "2500Original.obj", "4500Original.obj"})
    fs::create_symlink(data + "/" + f, tmp.path(std::string("thesis/") + f));
  ASSERT_EQ(run_holorecon("project new --place -q '" + tmp.path("thesis") + "'").status, 0);
  const CommandResult b =
      run_holorecon("batch '" + tmp.path("thesis") + "' --out '" + tmp.path("out") + "' -j 2");
  ASSERT_EQ(b.status, 0) << b.output;
  const json storey = json::parse(read_file_bytes(tmp.path("out/storey.json")));
  ASSERT_EQ(storey["rooms"].size(), 1u) << storey.dump(1);
  EXPECT_EQ(storey["rooms"][0]["also_scanned_by"].size(), 2u);
  EXPECT_NEAR(storey["rooms"][0]["area_m2"].get<double>(), 20.2, 20.2 * 0.08);
  EXPECT_TRUE(storey["warnings"].empty());
}

// Composed moves: first, then: as applying one after the other.
TEST(Project, PlacementsCompose) {
  const PlanMove a{30, Vec3d(1, 0.2, -2)}, b{-75, Vec3d(-0.5, 0, 3)};
  const PlanMove ab = compose(a, b);
  for (const Vec3d& p : {Vec3d(0, 0, 0), Vec3d(2, 1, -1), Vec3d(-3, 0, 4)})
    EXPECT_LT((ab.apply(p) - b.apply(a.apply(p))).norm(), 1e-12);
}

// A scan's path absolute or leaving the folder, a placement that is not a
// number, no scans list, not JSON: each an error naming the file and where.
TEST(Project, ABadProjectFileIsAnErrorNamingItAndWhere) {
  TempDir tmp;
  auto error_of = [&](const std::string& text) {
    const std::string file = tmp.write(kProjectFileName, text);
    try {
      parse_project(file);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), file);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto with_scan = [](const json& scan) {
    return json{{"holorecon_project", 1}, {"scans", {scan}}}.dump();
  };
  EXPECT_NE(error_of(with_scan({{"path", "/etc/passwd"}})).find("scans[0].path"),
            std::string::npos);
  EXPECT_NE(error_of(with_scan({{"path", "../elsewhere/a.obj"}})).find("leaves the project"),
            std::string::npos);
  EXPECT_NE(error_of(with_scan({{"path", "a.obj"}, {"placement", {{"yaw_deg", "north"}}}}))
                .find("scans[0].placement.yaw_deg"),
            std::string::npos);
  EXPECT_NE(error_of(with_scan({{"path", "a.obj"}, {"placement", {{"translation", {1, 2}}}}}))
                .find("not three numbers"),
            std::string::npos);
  EXPECT_NE(error_of(json{{"holorecon_project", 1}}.dump()).find("scans"), std::string::npos);
  EXPECT_NE(error_of("{\"holorecon_project\": 1, ").find("not JSON"), std::string::npos);
  EXPECT_NE(error_of("{\"scans\": []}").find("not a holorecon project"), std::string::npos);
  // A good one reads.
  EXPECT_EQ(error_of(with_scan({{"path", "sub/a.obj"}})), "no error");
}

}  // namespace
}  // namespace holo::testing
