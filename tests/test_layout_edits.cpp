// The technician's outline edits over the automatic layout: each edit's
// effect on the outline and on the recomputed shell (area, corners, a door
// face), edits that no longer fit skipped with a warning, the JSON file read
// and written, and `run --layout` headless.
#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "error.h"
#include "io/read_file.h"
#include "layout/apply_layout_edits.h"
#include "layout/layout_edits.h"
#include "polygon2d.h"
#include "stages/layout_stage.h"
#include "stages/scan_frame_json.h"
#include "stages/shell_stage.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

using Op = LayoutEdit::Op;

// A rectangular room, fully seen, run through the shell.
struct Room {
  std::unique_ptr<Pipeline> p;
  Ring outline;                          // aligned (x, z), as the layout found it
  double area = 0;                       // the shell's floor area
  std::vector<Eigen::Vector2d> corners;  // the outline's corners in the scan frame (x, z)
};

Room rect_room() {
  SynthOptions o;
  o.layout = "rect";
  o.seed = 3;
  o.furniture = false;
  Room r;
  r.p = std::move(run_synthetic(o).pipeline);
  r.outline = r.p->get<LayoutOut>().polygon;
  r.area = r.p->get<ShellOut>().floor_area;
  for (const V2& q : r.outline) {
    const Vec3d s = floor_point_in_scan(*r.p, q);
    r.corners.emplace_back(s.x(), s.z());
  }
  return r;
}

Eigen::Vector2d mid(const Room& r, size_t i) {
  return (r.corners[i] + r.corners[(i + 1) % r.corners.size()]) / 2;
}

void edit(Room& r, std::vector<LayoutEdit> edits) {
  r.p->set_layout_edits(std::move(edits));
  r.p->run_until(Pipeline::stage_index("shell"));
}

LayoutEdit make(Op op, Eigen::Vector2d at) {
  LayoutEdit e;
  e.op = op;
  e.at = at;
  return e;
}

TEST(LayoutEdits, MovingAWallOutGrowsTheShellByItsLengthTimesTheDistance) {
  Room r = rect_room();
  ASSERT_EQ(r.outline.size(), 4u);
  const double len = (r.outline[1] - r.outline[0]).norm();
  LayoutEdit e = make(Op::kMoveWall, mid(r, 0));
  e.by = 0.5;
  edit(r, {e});
  const LayoutOut& lay = r.p->get<LayoutOut>();
  EXPECT_EQ(lay.polygon.size(), 4u);
  EXPECT_EQ(lay.edit_results, std::vector<std::string>{""});
  EXPECT_NEAR(r.p->get<ShellOut>().floor_area, r.area + 0.5 * len, 0.02 * len);
  EXPECT_TRUE(r.p->get<ShellOut>().watertight);
}

// A typed length: the wall is that long (report.json's length_m), its start
// stays, the next wall moved parallel to itself, the room still a rectangle.
TEST(LayoutEdits, AWallTypedToALengthIsThatLong) {
  Room r = rect_room();
  ASSERT_EQ(r.outline.size(), 4u);
  const double len = (r.outline[1] - r.outline[0]).norm(),
               across = (r.outline[2] - r.outline[1]).norm();
  LayoutEdit e = make(Op::kSetWallLength, mid(r, 0));
  e.by = 4.25;
  edit(r, {e});
  const LayoutOut& lay = r.p->get<LayoutOut>();
  ASSERT_EQ(lay.edit_results, std::vector<std::string>{""});
  ASSERT_EQ(lay.polygon.size(), 4u);
  EXPECT_NEAR(lay.edge_length(0), 4.25, 1e-9);
  EXPECT_NEAR((lay.polygon[0] - r.outline[0]).norm(), 0, 1e-9);
  EXPECT_NEAR(lay.edge_length(1), across, 1e-6);  // moved parallel: as long as it was
  EXPECT_NEAR(lay.edge_length(2), 4.25, 0.02);
  EXPECT_NEAR(r.p->get<ShellOut>().floor_area, r.area * 4.25 / len, 0.02 * r.area);
  // Round trip through the layout file, and nonsense refused naming the key.
  const auto back = parse_layout_edits(layout_edits_json({e}), "l.json");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0], e);
  EXPECT_THROW(parse_layout_edits(R"({"layout_edits": [{"op": "set_wall_length", "at": [0, 0]}]})",
                                  "l.json"),
               InputError);
  EXPECT_THROW(
      parse_layout_edits(
          R"({"layout_edits": [{"op": "set_wall_length", "at": [0, 0], "length": -1}]})", "l.json"),
      InputError);
}

// An edge of an edited outline on a seen wall's line is that wall: both
// halves of a wall a corner was inserted in keep its name (the second was
// "edit-1"); pulled off the line, the new edge is the technician's.
TEST(LayoutEdits, EdgesOnASeenWallsLineAreThatWall) {
  Room r = rect_room();
  const std::string wall = r.p->get<LayoutOut>().edges[0].label;
  edit(r, {make(Op::kInsertCorner, mid(r, 0))});
  const auto& edges = r.p->get<LayoutOut>().edges;
  ASSERT_EQ(edges.size(), 5u);
  EXPECT_EQ(edges[0].label, wall);
  EXPECT_EQ(edges[1].label, wall);
  EXPECT_EQ(edges[1].kind, EdgeKind::kWall);
  LayoutEdit pull = make(Op::kMoveCorner, mid(r, 0));
  const Eigen::Vector2d centre = (r.corners[0] + r.corners[2]) / 2;
  pull.to = mid(r, 0) + (centre - mid(r, 0)).normalized() * 0.6;
  edit(r, {make(Op::kInsertCorner, mid(r, 0)), pull});
  EXPECT_EQ(r.p->get<LayoutOut>().edges[1].kind, EdgeKind::kDrawn);
}

// Found by fuzzing (tests/fuzz/seeds/apply_edits/crash-infinite-corner.json):
// edits that shrink a wall to a point made its neighbours meet at infinity,
// and the outline took an infinite corner. Such an edit is skipped now.
TEST(LayoutEdits, NoEditLeavesACornerAtInfinity) {
  EditableOutline o;
  o.polygon = {{0, 0}, {6, 0}, {6, 3}, {3, 3}, {3, 6}, {0, 6}};
  for (size_t i = 0; i < o.polygon.size(); ++i) {
    o.edges.push_back({"wall-" + std::to_string(i + 1), EdgeKind::kWall, 1});
    o.corner_seen.push_back(true);
  }
  const auto edits =
      load_layout_edits_file(std::string(HOLORECON_SOURCE_DIR) +
                             "/tests/fuzz/seeds/apply_edits/crash-infinite-corner.json");
  std::vector<PlacedEdit> placed;
  for (const auto& e : edits) placed.push_back({e, V2(e.at.x(), e.at.y()), V2(e.to.x(), e.to.y())});
  apply_layout_edits(o, placed);
  for (const V2& q : o.polygon) EXPECT_TRUE(q.allFinite()) << q.transpose();
  EXPECT_GT(signed_area(o.polygon), 0);
}

// A wall dragged out moves parallel to itself: an end whose neighbour is
// square to it slides along that neighbour; an end whose neighbour runs on in
// line (the bottom wall in two parts) keeps the old corner and a step square
// to the wall joins them (it made a kinked, slanted wall). The preview
// (with_moved_wall) is the edit's ring.
TEST(LayoutEdits, AWallDraggedOutMovesParallelWithAStepWhereItsNeighbourIsInLine) {
  EditableOutline o;
  o.polygon = {{0, 0}, {3, 0}, {6, 0}, {6, 4}, {0, 4}};  // the bottom wall split at x = 3
  for (size_t i = 0; i < o.polygon.size(); ++i) {
    o.edges.push_back({"wall-" + std::to_string(i + 1), EdgeKind::kWall, 1});
    o.corner_seen.push_back(true);
  }
  const Ring before = o.polygon;
  LayoutEdit e;
  e.op = LayoutEdit::Op::kMoveWall;
  e.by = 0.5;  // outwards: down, to z = -0.5
  const std::vector<std::string> r = apply_layout_edits(o, {{e, V2(4.5, 0), V2(0, 0)}});
  ASSERT_EQ(r, std::vector<std::string>{""});
  const Ring want = {{0, 0}, {3, 0}, {3, -0.5}, {6, -0.5}, {6, 4}, {0, 4}};
  ASSERT_EQ(o.polygon.size(), want.size());
  for (size_t k = 0; k < want.size(); ++k)
    EXPECT_LT((o.polygon[k] - want[k]).norm(), 1e-9) << k << ": " << o.polygon[k].transpose();
  EXPECT_EQ(o.edges[1].kind, EdgeKind::kDrawn);  // the step
  EXPECT_EQ(o.edges[2].label, "wall-2");         // the moved wall keeps its name
  EXPECT_EQ(o.edges[3].label, "wall-3");
  EXPECT_EQ(o.corner_seen, (std::vector<bool>{true, true, false, false, true, true}));
  const MovedWall m = moved_wall(before, 1, 0.5);
  EXPECT_EQ(with_moved_wall(before, 1, m), o.polygon);
  // The last wall (wrapping round to the first corner), square neighbours: no step.
  EditableOutline sq;
  sq.polygon = {{0, 0}, {6, 0}, {6, 4}, {0, 4}};
  sq.edges.assign(4, {"wall", EdgeKind::kWall, 1});
  sq.corner_seen.assign(4, true);
  e.by = 1;
  ASSERT_EQ(apply_layout_edits(sq, {{e, V2(0, 2), V2(0, 0)}}), std::vector<std::string>{""});
  EXPECT_EQ(sq.polygon, (Ring{{-1, 0}, {6, 0}, {6, 4}, {-1, 4}}));
}

TEST(LayoutEdits, CornersCanBeMovedInsertedAndDeleted) {
  Room r = rect_room();
  // A corner pulled out diagonally by 0.5 m each way: a larger, non-right room.
  const Eigen::Vector2d c = r.corners[2];
  const Eigen::Vector2d away = (c - (r.corners[0] + r.corners[2]) / 2).normalized() * 0.7;
  LayoutEdit move = make(Op::kMoveCorner, c + Eigen::Vector2d(0.1, -0.1));
  move.to = c + away;
  edit(r, {move});
  EXPECT_GT(r.p->get<ShellOut>().floor_area, r.area + 0.5);
  EXPECT_EQ(r.p->get<LayoutOut>().polygon.size(), 4u);
  // A corner inserted in a wall and pulled in: five corners, a smaller room.
  LayoutEdit insert = make(Op::kInsertCorner, mid(r, 1));
  const Eigen::Vector2d centre = (r.corners[0] + r.corners[2]) / 2;
  LayoutEdit pull = make(Op::kMoveCorner, mid(r, 1));
  pull.to = mid(r, 1) + (centre - mid(r, 1)).normalized() * 1.0;
  edit(r, {insert, pull});
  const LayoutOut& lay = r.p->get<LayoutOut>();
  EXPECT_EQ(lay.polygon.size(), 5u);
  EXPECT_LT(r.p->get<ShellOut>().floor_area, r.area - 0.5);
  EXPECT_TRUE(r.p->get<ShellOut>().watertight);
  // Deleting a corner of the rectangle leaves a triangle of half its area.
  edit(r, {make(Op::kDeleteCorner, r.corners[1])});
  EXPECT_EQ(r.p->get<LayoutOut>().polygon.size(), 3u);
  EXPECT_NEAR(r.p->get<ShellOut>().floor_area, r.area / 2, 0.03 * r.area);
}

// How near an edit must come is a layout parameter (layout.edit_reach): a
// corner named 0.4 m off moves at the default half metre, not at 0.3 m.
TEST(LayoutEdits, HowNearAnEditMustComeIsAParameter) {
  Room r = rect_room();
  const Eigen::Vector2d c = r.corners[2];
  const Eigen::Vector2d out = (c - (r.corners[0] + r.corners[2]) / 2).normalized();
  LayoutEdit move = make(Op::kMoveCorner, c + out * 0.4);
  move.to = c + out * 0.7;
  edit(r, {move});
  EXPECT_EQ(r.p->get<LayoutOut>().edit_results[0], "");
  EXPECT_GT(r.p->get<ShellOut>().floor_area, r.area + 0.5);
  r.p->set_param("layout.edit_reach", "0.3");
  edit(r, {move});
  EXPECT_NE(r.p->get<LayoutOut>().edit_results[0].find("no corner within 0.3 m"), std::string::npos)
      << r.p->get<LayoutOut>().edit_results[0];
  EXPECT_NEAR(r.p->get<ShellOut>().floor_area, r.area, 1e-6);
}

TEST(LayoutEdits, AnAddedDoorIsAFaceOfTheShellAndEditsThatDoNotFitAreSkipped) {
  Room r = rect_room();
  LayoutEdit door = make(Op::kAddOpening, mid(r, 2));
  door.width = 0.9;
  door.head = 2.0;
  LayoutEdit nowhere = make(Op::kMoveCorner, Eigen::Vector2d(40, 40));
  LayoutEdit cross = make(Op::kMoveCorner, r.corners[0]);
  cross.to = r.corners[2] + (r.corners[2] - r.corners[0]);  // past the opposite corner
  LayoutEdit gone;
  gone.op = Op::kRemoveOpening;
  gone.id = "window-7";
  edit(r, {door, nowhere, cross, gone});
  const LayoutOut& lay = r.p->get<LayoutOut>();
  ASSERT_EQ(lay.edit_results.size(), 4u);
  EXPECT_EQ(lay.edit_results[0], "");
  EXPECT_NE(lay.edit_results[1].find("no corner within"), std::string::npos);
  EXPECT_NE(lay.edit_results[2].find("cross itself"), std::string::npos);
  EXPECT_NE(lay.edit_results[3].find("no opening window-7"), std::string::npos);
  ASSERT_EQ(lay.openings.size(), 1u);
  EXPECT_EQ(lay.openings[0].id, "door-1");
  EXPECT_NEAR(lay.openings[0].width, 0.9, 1e-9);
  const auto& groups = r.p->get<ShellOut>().mesh.group_names;
  EXPECT_NE(std::find(groups.begin(), groups.end(), "door-1"), groups.end());
  EXPECT_NEAR(r.p->get<ShellOut>().floor_area, r.area, 1e-6);  // nothing else changed
  size_t skipped = 0;
  for (const auto& w : r.p->data().warnings.at("layout"))
    skipped += w.find("skipped") != std::string::npos;
  EXPECT_EQ(skipped, 3u);
  // Removing it again.
  LayoutEdit remove;
  remove.op = Op::kRemoveOpening;
  remove.id = "door-1";
  edit(r, {door, remove});
  EXPECT_TRUE(r.p->get<LayoutOut>().openings.empty());
  // And by where it is, as the plan view removes it (a new run may renumber
  // doors; it does not move them); nothing within reach elsewhere.
  LayoutEdit there = make(Op::kRemoveOpening, mid(r, 2) + Eigen::Vector2d(0.05, 0));
  LayoutEdit nowhere_near = make(Op::kRemoveOpening, r.corners[0]);
  edit(r, {door, nowhere_near, there});
  EXPECT_TRUE(r.p->get<LayoutOut>().openings.empty());
  EXPECT_NE(r.p->get<LayoutOut>().edit_results[1].find("no opening within"), std::string::npos);
}

TEST(LayoutEdits, DeletingAWallJoinsItsNeighbours) {
  Room r = rect_room();
  // An inserted corner pulled out makes a five-corner room; deleting one of the
  // two new short walls extends its neighbours until they meet.
  LayoutEdit insert = make(Op::kInsertCorner, mid(r, 0));
  LayoutEdit pull = make(Op::kMoveCorner, mid(r, 0));
  const Eigen::Vector2d centre = (r.corners[0] + r.corners[2]) / 2;
  pull.to = mid(r, 0) + (mid(r, 0) - centre).normalized() * 0.4;
  edit(r, {insert, pull, make(Op::kDeleteWall, (r.corners[0] + pull.to) / 2)});
  const LayoutOut& lay = r.p->get<LayoutOut>();
  EXPECT_EQ(lay.edit_results, (std::vector<std::string>{"", "", ""}));
  EXPECT_EQ(lay.polygon.size(), 4u);
  EXPECT_TRUE(r.p->get<ShellOut>().watertight);
}

// A short stroke across the room, a third of the way along it: carried on to
// the walls both ways, it cuts the room, and the larger part stays.
TEST(LayoutEdits, AWallDrawnAcrossTheRoomCutsItAndTheLargerPartStays) {
  Room r = rect_room();
  const Eigen::Vector2d c0 = r.corners[0], c1 = r.corners[1], c3 = r.corners[3];
  const Eigen::Vector2d along = c1 - c0, across = c3 - c0;
  LayoutEdit wall = make(Op::kDrawWall, c0 + along / 3 + across * 0.4);
  wall.to = c0 + along / 3 + across * 0.6;  // 20 % of the room's depth, inside it
  LayoutEdit outside = make(Op::kDrawWall, c0 - across * 3);
  outside.to = c0 - across * 3 + along;  // parallel to a wall, far outside
  edit(r, {wall, outside});
  const LayoutOut& lay = r.p->get<LayoutOut>();
  ASSERT_EQ(lay.edit_results.size(), 2u);
  EXPECT_EQ(lay.edit_results[0], "");
  EXPECT_NE(lay.edit_results[1].find("crosses no part"), std::string::npos);
  EXPECT_EQ(lay.polygon.size(), 4u);
  EXPECT_NEAR(r.p->get<ShellOut>().floor_area, r.area * 2 / 3, 0.01 * r.area);
  EXPECT_TRUE(r.p->get<ShellOut>().watertight);
  EXPECT_EQ(std::count_if(lay.edges.begin(), lay.edges.end(),
                          [](const OutlineEdge& e) { return e.label == "edit-1"; }),
            1);
}

// A door added, then moved along its wall and widened, then its head lowered.
TEST(LayoutEdits, AnOpeningMovesAndResizes) {
  Room r = rect_room();
  const Eigen::Vector2d a = r.corners[2], b = r.corners[3], dir = (b - a).normalized();
  LayoutEdit door = make(Op::kAddOpening, mid(r, 2));
  LayoutEdit move = make(Op::kEditOpening, mid(r, 2) + dir * 0.1);  // near, not on, its centre
  move.to = mid(r, 2) + dir * 0.6;
  move.width = 1.2;
  move.head = 1.9;
  LayoutEdit nothing = make(Op::kEditOpening, a);  // no opening near a corner
  nothing.to = a;
  edit(r, {door, move, nothing});
  const LayoutOut& lay = r.p->get<LayoutOut>();
  ASSERT_EQ(lay.edit_results.size(), 3u);
  EXPECT_EQ(lay.edit_results[0], "");
  EXPECT_EQ(lay.edit_results[1], "");
  EXPECT_NE(lay.edit_results[2].find("no opening within"), std::string::npos);
  ASSERT_EQ(lay.openings.size(), 1u);
  const Opening& o = lay.openings[0];
  EXPECT_EQ(o.id, "door-1");
  EXPECT_NEAR(o.width, 1.2, 1e-9);
  EXPECT_NEAR(o.head, 1.9, 1e-9);
  const double len = (b - a).norm();
  EXPECT_NEAR(o.offset + o.width / 2, len / 2 + 0.6, 0.02);  // its centre went 0.6 m along
}

TEST(LayoutEdits, TheFileRoundTripsAndBadEntriesNameTheFileAndEntry) {
  LayoutEdit a = make(Op::kMoveWall, Eigen::Vector2d(1.5, -2));
  a.by = 0.25;
  LayoutEdit b = make(Op::kAddOpening, Eigen::Vector2d(0, 3));
  b.door = false;
  b.width = 1.4;
  b.sill = 0.8;
  b.head = 2.0;
  LayoutEdit c;
  c.op = Op::kRemoveOpening;
  c.id = "door-2";
  LayoutEdit d = make(Op::kMoveCorner, Eigen::Vector2d(1, 1));
  d.to = Eigen::Vector2d(1.5, 1.25);
  LayoutEdit w = make(Op::kDrawWall, Eigen::Vector2d(0, 0));
  w.to = Eigen::Vector2d(2, 0.5);
  LayoutEdit o = make(Op::kEditOpening, Eigen::Vector2d(0.5, 3));
  o.to = Eigen::Vector2d(1, 3);
  o.width = 1.1;
  o.head = 2.2;
  LayoutEdit at = make(Op::kRemoveOpening, Eigen::Vector2d(2, 3));
  const std::vector<LayoutEdit> edits{a, b, c, d, w, o, at};
  EXPECT_EQ(parse_layout_edits(layout_edits_json(edits), "x.json"), edits);
  for (const char* bad :
       {R"({"layout_edits": [{"op": "fly"}]})",
        R"({"layout_edits": [{"op": "move_wall", "at": [1]}]})",
        R"({"layout_edits": [{"op": "move_corner", "at": [1, 2]}]})",
        R"({"layout_edits": [{"op": "draw_wall", "at": [1, 2]}]})",
        R"({"layout_edits": [{"op": "remove_opening"}]})",
        R"({"layout_edits": [{"op": "edit_opening", "at": [1, 2], "to": [1, 2], "width": 0}]})",
        R"({"layout_edits": [{"op": "add_opening", "at": [1, 2], "kind": "arch"}]})",
        R"({"layout_edits": [{"op": "move_wall", "at": [1, 2], "by": 1e9}]})",
        R"({"layout_edits": [{"op": "add_opening", "at": [1, 2], "kind": 3}]})",
        R"({"layout_edits": 3})", "[1, 2]", "{", "1e999"}) {
    try {
      parse_layout_edits(bad, "edits.json");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("edits.json"), std::string::npos) << e.what();
    }
  }
}

TEST(LayoutEdits, RunLayoutAppliesTheEditsHeadless) {
  TempDir tmp;
  Room r = rect_room();
  SynthOptions o;
  o.layout = "rect";
  o.seed = 3;
  o.furniture = false;
  const std::string scan = tmp.write("room.obj", mesh_to_obj(synth_room(o).mesh));
  LayoutEdit e = make(Op::kMoveWall, mid(r, 0));
  e.by = 0.5;
  const std::string file = tmp.write("edits.json", layout_edits_json({e}));
  const std::string cmd = std::string(HOLORECON_BINARY) + " run " + scan + " --out " +
                          tmp.path("out") + " -q --until shell --layout " + file;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto j = nlohmann::json::parse(read_file_bytes(tmp.path("out/report.json")));
  EXPECT_EQ(j["layout"]["edits"][0]["applied"], true) << j["layout"]["edits"].dump();
  edit(r, {e});
  EXPECT_NEAR(j["layout"]["area_m2"].get<double>(), signed_area(r.p->get<LayoutOut>().polygon),
              1e-3);
  const std::string bad = tmp.write("bad.json", R"({"layout_edits": [{"op": "fly"}]})");
  const std::string cmd2 = std::string(HOLORECON_BINARY) + " run " + scan + " --out " +
                           tmp.path("out2") + " -q --layout " + bad + " 2>/dev/null";
  EXPECT_EQ(WEXITSTATUS(std::system(cmd2.c_str())), 2);
}

}  // namespace
}  // namespace holo::testing
