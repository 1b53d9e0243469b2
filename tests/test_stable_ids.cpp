// Walls and objects keep their ids across runs: matched by geometry
// (core/stages/wall_ids.h, the objects stage), on tiny inputs and through an
// editor session of parameter changes, outline edits and undo/redo on a real
// scan.
#include <gtest/gtest.h>

#include <map>

#include <nlohmann/json.hpp>

#include "editor/editor.h"
#include "editor/script.h"
#include "ids.h"
#include "io/read_file.h"
#include "stages/align_stage.h"
#include "stages/layout_stage.h"
#include "stages/objects_stage.h"
#include "stages/wall_ids.h"
#include "stages/walls_stage.h"
#include "synth/synth_room.h"
#include "testing/test_support.h"

namespace holo {
namespace {

using testing::shared_data;
using V2 = Eigen::Vector2d;

// A wall from a to b (aligned x, z) facing n.
Segment wall(V2 a, V2 b, V2 n) {
  Segment s;
  s.plane.normal = Vec3d(n.x(), 0, n.y()).normalized();
  s.start = a;
  s.end = b;
  return s;
}

std::vector<std::string> ids(const std::vector<Segment>& walls) {
  std::vector<std::string> out;
  for (const Segment& w : walls) out.push_back(w.id);
  return out;
}

// A 4 x 3 m room's walls, and a 10 cm partition's two faces at x = 2.
std::vector<Segment> room_walls() {
  return {wall({0, 0}, {4, 0}, {0, 1}),        wall({4, 0}, {4, 3}, {-1, 0}),
          wall({4, 3}, {0, 3}, {0, -1}),       wall({0, 3}, {0, 0}, {1, 0}),
          wall({1.95, 0}, {1.95, 2}, {-1, 0}), wall({2.05, 2}, {2.05, 0}, {1, 0})};
}

TEST(WallIds, FreshWallsAreNumberedInTheOrderGiven) {
  std::vector<Segment> w = room_walls();
  const auto known = assign_wall_ids(w, {}, AlignOut{}, {});
  EXPECT_EQ(ids(w),
            (std::vector<std::string>{"wall-1", "wall-2", "wall-3", "wall-4", "wall-5", "wall-6"}));
  EXPECT_EQ(known.size(), 6u);
}

// One wall more found first (another parameter): the others keep their ids,
// and the partition's two faces, 10 cm apart, each keep their own.
TEST(WallIds, AWallMoreLeavesEveryOtherItsId) {
  std::vector<Segment> first = room_walls();
  const auto known = assign_wall_ids(first, {}, AlignOut{}, {});
  std::vector<Segment> second = room_walls();
  std::reverse(second.begin(), second.end());
  second.insert(second.begin(), wall({0.5, 1.5}, {1.5, 1.5}, {0, 1}));
  for (Segment& s : second) s.start.x() += 0.04;  // found 4 cm off
  assign_wall_ids(second, known, AlignOut{}, {});
  EXPECT_EQ(ids(second), (std::vector<std::string>{"wall-7", "wall-6", "wall-5", "wall-4", "wall-3",
                                                   "wall-2", "wall-1"}));
}

// A wall that a parameter takes away and the next gives back gets its id back;
// the id of a wall gone is not given to another.
TEST(WallIds, AWallThatGoesAndComesBackGetsItsIdBack) {
  std::vector<Segment> w = room_walls();
  auto known = assign_wall_ids(w, {}, AlignOut{}, {});
  std::vector<Segment> fewer = room_walls();
  fewer.erase(fewer.begin() + 1);
  fewer.push_back(wall({1, 1}, {3, 1}, {0, -1}));  // a new one where none was
  known = assign_wall_ids(fewer, known, AlignOut{}, {});
  EXPECT_EQ(ids(fewer),
            (std::vector<std::string>{"wall-1", "wall-3", "wall-4", "wall-5", "wall-6", "wall-7"}));
  std::vector<Segment> back = room_walls();
  assign_wall_ids(back, known, AlignOut{}, {});
  EXPECT_EQ(ids(back)[1], "wall-2");
}

// Beyond the match distance, turned past the angle, or beside it along the
// line: another wall, a fresh id.
TEST(WallIds, AWallElsewhereIsAnotherWall) {
  std::vector<Segment> w = {wall({0, 0}, {4, 0}, {0, 1})};
  const auto known = assign_wall_ids(w, {}, AlignOut{}, {});
  for (const Segment& other : {wall({0, 0.5}, {4, 0.5}, {0, 1}), wall({0, 0}, {4, 1.5}, {0, 1}),
                               wall({5, 0}, {9, 0}, {0, 1}), wall({4, 0}, {0, 0}, {0, -1})}) {
    std::vector<Segment> again = {other};
    assign_wall_ids(again, known, AlignOut{}, {});
    EXPECT_EQ(again[0].id, "wall-2") << other.start.transpose() << " " << other.end.transpose();
  }
}

// Where each wall and object is, by id, after a step of the session.
struct Found {
  std::map<std::string, WallHint> walls;
  std::map<std::string, ObjectHint> objects;
};

Found found(panels::Editor& e) {
  Found f;
  e.worker().wait_idle();
  e.worker().with([&](const Pipeline& p) {
    for (const Segment& w : p.get<WallsOut>().walls)
      f.walls[w.id] = wall_hint(w, p.get<AlignOut>());
    for (const RoomObject& o : p.get<ObjectsOut>().objects)
      f.objects[o.id] = object_in_scan_frame(p, o);
  });
  return f;
}

bool same_place(const WallHint& a, const WallHint& b) {
  return (a.start - b.start).norm() < 0.02 && (a.end - b.end).norm() < 0.02;
}

bool same_place(const ObjectHint& a, const ObjectHint& b) {
  return (a.centroid - b.centroid).norm() < 0.01 && (a.bbox_min - b.bbox_min).norm() < 0.02 &&
         (a.bbox_max - b.bbox_max).norm() < 0.02;
}

Vec3d hint_centre(const WallHint& h) {
  return (h.start + h.end) / 2;
}
Vec3d hint_centre(const ObjectHint& h) {
  return h.centroid;
}

// Every wall and object found where one was found at an earlier step has that
// one's id; every id names one thing (its place within a metre of before).
template <class Hint>
void expect_kept(const std::map<std::string, Hint>& now,
                 const std::vector<std::map<std::string, Hint>>& before, const std::string& step) {
  for (const auto& [id, h] : now)
    for (const auto& earlier : before)
      for (const auto& [then_id, then] : earlier) {
        if (same_place(h, then)) {
          EXPECT_EQ(id, then_id) << "after " << step;
        }
        if (id == then_id) {
          EXPECT_LT((hint_centre(h) - hint_centre(then)).norm(), 1.0) << id << " after " << step;
        }
      }
}

// 20 steps on a real furnished room: parameters of the walls and objects
// stages and of the stages before them, outline edits, undo and redo. What did
// not change keeps its id at every step, and undoing everything gives back the
// first run's ids exactly.
TEST(StableIds, ParameterChangesEditsAndUndoKeepEveryIdOnARealScan) {
  const std::string scan = shared_data("hololens_obj_indelens/SRMesh.obj");
  if (scan.empty()) GTEST_SKIP() << "../shared/data absent";
  testing::TempDir tmp;
  setenv("XDG_STATE_HOME", tmp.path("state").c_str(), 1);
  panels::Editor e;
  e.open_scan(scan);
  const Found first = found(e);
  ASSERT_GE(first.walls.size(), 3u);
  ASSERT_GE(first.objects.size(), 3u);
  // A wall's middle in the scan frame, for the outline edits.
  const Vec3d mid = hint_centre(first.walls.begin()->second);
  const std::string at = std::to_string(mid.x()) + " " + std::to_string(mid.z());
  const std::vector<std::string> steps = {"set walls.distance 0.035",
                                          "set walls.min_points 200",
                                          "undo",
                                          "set walls.min_length 2.5",
                                          "undo",
                                          "redo",
                                          "undo",
                                          "set objects.tolerance 0.06",
                                          "set objects.min_points 80",
                                          "undo",
                                          "undo",
                                          "move-wall " + at + " 0.1",
                                          "insert-corner " + at,
                                          "undo",
                                          "redo",
                                          "set walls.method cgal",
                                          "set walls.merge_gap 0.4",
                                          "set sample.seed 7",
                                          "set walls.angle 5",
                                          "set walls.method histogram"};
  ASSERT_EQ(steps.size(), 20u);
  std::vector<std::map<std::string, WallHint>> walls_before = {first.walls};
  std::vector<std::map<std::string, ObjectHint>> objects_before = {first.objects};
  panels::ScriptHost host;
  size_t changes = 0;
  for (const std::string& step : steps) {
    const auto lines = panels::parse_script(step + "\n", tmp.path("steps.txt"));
    panels::run_script_line(e, lines.at(0), host, tmp.path("steps.txt"));
    const Found now = found(e);
    expect_kept(now.walls, walls_before, step);
    expect_kept(now.objects, objects_before, step);
    changes += now.walls.size() != walls_before.back().size() ||
               now.objects.size() != objects_before.back().size();
    walls_before.push_back(now.walls);
    objects_before.push_back(now.objects);
  }
  EXPECT_GE(changes, 3u) << "the steps changed too little to test the ids";
  while (e.can_undo()) e.undo();
  const Found last = found(e);
  ASSERT_EQ(last.walls.size(), first.walls.size());
  for (const auto& [id, h] : first.walls) {
    ASSERT_TRUE(last.walls.count(id)) << id;
    EXPECT_TRUE(same_place(last.walls.at(id), h)) << id;
  }
  ASSERT_EQ(last.objects.size(), first.objects.size());
  for (const auto& [id, h] : first.objects) {
    ASSERT_TRUE(last.objects.count(id)) << id;
    EXPECT_TRUE(same_place(last.objects.at(id), h)) << id;
  }
}

// A session says where each wall id was: reopened, the walls found there get
// those ids (here renumbered from 11, as another run might have named them),
// and an exclusion stays on its wall.
TEST(StableIds, AReopenedSessionGivesEachWallItsSavedId) {
  testing::TempDir tmp;
  setenv("XDG_STATE_HOME", tmp.path("state").c_str(), 1);
  SynthOptions so;
  so.layout = "pillars";
  so.seed = 1;
  const std::string scan = tmp.write("room.obj", mesh_to_obj(synth_room(so).mesh));
  panels::Editor e;
  e.open_scan(scan);
  const Found first = found(e);
  ASSERT_GE(first.walls.size(), 4u);
  const std::string session = tmp.path("room.holorecon.json");
  e.save_session(session);
  nlohmann::json j = nlohmann::json::parse(read_file_bytes(session));
  ASSERT_EQ(j["walls"].size(), first.walls.size()) << j["walls"].dump();
  auto renamed = [](const std::string& id) { return make_id(IdKind::kWall, id_number(id) + 10); };
  for (auto& w : j["walls"]) w["id"] = renamed(w["id"]);
  j["exclude"] = {renamed("wall-3")};
  tmp.write("room.holorecon.json", j.dump(1));
  panels::Editor g;
  g.open_session(session);
  const Found again = found(g);
  ASSERT_EQ(again.walls.size(), first.walls.size());
  for (const auto& [id, h] : first.walls) {
    ASSERT_TRUE(again.walls.count(renamed(id))) << renamed(id);
    EXPECT_TRUE(same_place(again.walls.at(renamed(id)), h)) << id;
  }
  g.worker().with([&](const Pipeline& p) {
    EXPECT_EQ(p.excluded(), std::set<std::string>{renamed("wall-3")});
    for (const OutlineEdge& edge : p.get<LayoutOut>().edges)
      EXPECT_NE(edge.label, renamed("wall-3"));
  });
}

}  // namespace
}  // namespace holo
