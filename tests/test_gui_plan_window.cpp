// The plan view in a real window under xvfb-run, used as a technician would
// with the mouse and keys (xdotool): an L-shaped room whose inner corner a
// wardrobe hid, so the automatic outline cut across the corner with an unseen
// gap wall. Deleted, two corners inserted and one dragged to the true inner
// corner, a wall drawn across the far arm, a door added, undone and redone,
// saved, reopened in a fresh process: the session holds the edits, the
// reopened editor's floor plan is byte for byte the headless `run --layout`
// one, and its shell is the room the edits describe.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "io/read_file.h"
#include "pipeline.h"
#include "stages/layout_stage.h"
#include "synth/synth_room.h"
#include "testing/ifc_reading.h"
#include "testing/test_support.h"
#include "testing/window_driver.h"

namespace holo::testing {
namespace {

// Everything within 2 m (along x plus along z) of the L's inner corner gone:
// walls, floor and ceiling there were never seen.
Mesh without_inner_corner(const SynthRoom& room) {
  const GroundTruth& gt = room.truth;
  const Eigen::Vector2d inner = gt.footprint[3];
  Mesh out;
  out.vertices = room.mesh.vertices;
  out.group_names = room.mesh.group_names;
  for (size_t t = 0; t < room.mesh.triangles.size(); ++t) {
    const Tri& f = room.mesh.triangles[t];
    const Vec3d c =
        ((room.mesh.vertices[f[0]] + room.mesh.vertices[f[1]] + room.mesh.vertices[f[2]]) / 3)
            .cast<double>();
    const Vec3d p = gt.rotation.transpose() * c + gt.head;  // room frame
    if (std::abs(p.x() - inner.x()) + std::abs(p.z() - inner.y()) < 2.0) continue;
    out.triangles.push_back(f);
    out.triangle_group.push_back(room.mesh.triangle_group[t]);
  }
  return out;
}

// A room-frame floor point as an edit names it: the scan frame's (x, z).
Eigen::Vector2d scan_xz(const GroundTruth& gt, double x, double z) {
  const Vec3d s = gt.rotation * (Vec3d(x, 0, z) - gt.head);
  return {s.x(), s.z()};
}

nlohmann::json read_json(const std::string& path) {
  return nlohmann::json::parse(read_file_bytes(path));
}

// Reads the plan's geometry (g.json) and the targets (targets.json: scan
// x, z by name) and prints NAME_X=.. NAME_Y=.. pixels for the driver, and
// GAP_X/GAP_Y for the middle of the first unseen wall.
const char* kTargetsPy = R"py(import json
g = json.load(open('g.json'))
m = g['scan_xz_to_pixels']
for name, (x, z) in json.load(open('targets.json')).items():
    print('%s_X=%d %s_Y=%d' % (name, round(m[0][0] * x + m[0][1] * z + m[0][2]), name,
                               round(m[1][0] * x + m[1][1] * z + m[1][2])))
gaps = [w for w in g['walls'] if w['label'].startswith('gap-')]
print('GAP_X=%d GAP_Y=%d' % (round(gaps[0]['px']), round(gaps[0]['py'])))
)py";

// The gestures, each waited for: the run it starts goes through to the final model.
const char* kGestures = R"sh(runs() { grep -c 'up to final' app.log; }
edited() { await "[ \$(grep -c 'up to final' app.log) -gt $1 ]"; }
at() { xdotool mousemove "$1" "$2"; sleep 0.4; }
start cut.obj --script plan.txt
title 'cut\.obj'
await '[ -s g.json ]'
eval "$(python3 targets.py)"
n=$(runs); at $GAP_X $GAP_Y; xdotool key Delete; edited $n
n=$(runs); at $SIDE_X $SIDE_Y; xdotool key i; edited $n
n=$(runs); at $TOP_X $TOP_Y; xdotool key i; edited $n
n=$(runs); at $OUTER_X $OUTER_Y; xdotool mousedown 1; sleep 0.3
xdotool mousemove $(( (OUTER_X + INNER_X) / 2 )) $(( (OUTER_Y + INNER_Y) / 2 )); sleep 0.3
xdotool mousemove $INNER_X $INNER_Y; sleep 0.4; xdotool mouseup 1; edited $n
n=$(runs); at $CUT1_X $CUT1_Y; xdotool key w; sleep 0.3; xdotool click 1; sleep 0.3
at $CUT2_X $CUT2_Y; xdotool click 1; edited $n
n=$(runs); at $DOOR_X $DOOR_Y; xdotool key o; edited $n
n=$(runs); keys ctrl+z; edited $n
n=$(runs); keys ctrl+shift+z; edited $n
keys ctrl+s
title 'cut\.holorecon\.json$'
keys Escape
finish
)sh";

TEST(GuiPlanWindow, OutlineEditsByMouseAndKeysSurviveSaveAndReopen) {
  if (!have_window_tools()) GTEST_SKIP() << "xvfb-run or xdotool not installed";
  if (std::system("command -v python3 >/dev/null 2>&1") != 0) GTEST_SKIP() << "no python3";
  TempDir tmp;
  SynthOptions o;
  o.layout = "l-shape";
  o.seed = 3;
  const SynthRoom room = synth_room(o);
  const GroundTruth& gt = room.truth;
  const std::string scan = tmp.write("cut.obj", mesh_to_obj(without_inner_corner(room)));
  // The premise: the automatic outline closes the hidden corner with a gap
  // wall whose neighbours meet when it goes.
  {
    Pipeline p;
    p.set_param("align.frame", "scan");
    p.set_scan_path(scan);
    p.run_until(Pipeline::stage_index("layout"));
    const auto& edges = p.get<LayoutOut>().edges;
    ASSERT_EQ(std::count_if(edges.begin(), edges.end(),
                            [](const OutlineEdge& e) { return e.kind == EdgeKind::kGap; }),
              1)
        << "the cut corner is no longer closed by one gap wall";
  }
  // The L: (0, 0) (x1, 0) (x1, z1) (x2, z1) (x2, z2) (0, z2); the wall drawn
  // at z = cut across the arm x < x2.
  const double x1 = gt.footprint[1].x(), z1 = gt.footprint[2].y(), x2 = gt.footprint[3].x(),
               z2 = gt.footprint[4].y(), cut = z2 - 0.7;
  nlohmann::json targets;
  auto target = [&](const char* name, double x, double z) {
    const Eigen::Vector2d s = scan_xz(gt, x, z);
    targets[name] = {s.x(), s.y()};
  };
  target("SIDE", x1, z1);          // a corner inserted on the wall x = x1 ...
  target("TOP", x2, z2);           // ... and one on the wall z = z2
  target("OUTER", x1, z2);         // the corner the gap wall's deletion made
  target("INNER", x2, z1);         // where it goes: the true inner corner
  target("CUT1", x2 * 0.25, cut);  // a wall drawn across the arm
  target("CUT2", x2 * 0.75, cut);
  target("DOOR", x1 / 2, 0);  // a door in the long wall
  tmp.write("targets.json", targets.dump());
  tmp.write("targets.py", kTargetsPy);
  // In the file's own frame: in the room's (the default), this cut room's
  // sides are drawn on through the hidden corner, with no gap wall to delete
  // (the gestures are about editing, not about that choice).
  tmp.write("plan.txt", "set align.frame scan\nwait\nplan on\nplan-geometry g.json\n");
  const Driven d = drive(tmp, kGestures);
  ASSERT_EQ(d.exit_status, 0) << d.log;
  for (const char* said : {"deleted gap-1", "inserted a corner on", "moved the corner at",
                           "drew a wall from", "added a door on"})
    EXPECT_NE(d.log.find(said), std::string::npos) << said << "\n" << d.log;

  // The session: the six edits in order, the door back after undo and redo.
  const std::string session = tmp.path("cut.holorecon.json");
  const nlohmann::json s = read_json(session);
  std::vector<std::string> ops;
  for (const auto& e : s["layout_edits"]) ops.push_back(e["op"]);
  EXPECT_EQ(ops, (std::vector<std::string>{"delete_wall", "insert_corner", "insert_corner",
                                           "move_corner", "draw_wall", "add_opening"}))
      << s.dump(1);

  // Reopened in a fresh process, its floor plan; the same edits headless.
  tmp.write("again.txt", "wait\nexport plan.dxf\nexport model.ifc\nquit\n");
  const Driven again = drive(tmp,
                             "export SOURCE_DATE_EPOCH=0\n"
                             "start cut.holorecon.json --script again.txt\nfinish\n");
  ASSERT_EQ(again.exit_status, 0) << again.log;
  const std::string headless = "cd '" + tmp.path("") + "' && SOURCE_DATE_EPOCH=0 '" +
                               HOLORECON_BINARY + "' run cut.obj --set align.frame=scan --layout " +
                               session + " --out out --export headless.dxf >run.log 2>&1";
  ASSERT_EQ(std::system(headless.c_str()), 0) << read_file_bytes(tmp.path("run.log"));
  EXPECT_EQ(read_file_bytes(tmp.path("plan.dxf")), read_file_bytes(tmp.path("headless.dxf")))
      << "the editor's floor plan differs from the headless run's";

  // The shell is the room the edits describe: the L with its arm cut at z = cut.
  const nlohmann::json report = read_json(tmp.path("out/report.json"));
  const double area = x1 * z1 + x2 * (cut - z1);
  EXPECT_NEAR(report["shell"]["floor_area_m2"].get<double>(), area, 0.02 * area);
  EXPECT_TRUE(report["shell"]["watertight"].get<bool>());
  const std::vector<Eigen::Vector2d> expected{scan_xz(gt, 0, 0),    scan_xz(gt, x1, 0),
                                              scan_xz(gt, x1, z1),  scan_xz(gt, x2, z1),
                                              scan_xz(gt, x2, cut), scan_xz(gt, 0, cut)};
  const auto& corners = report["layout"]["corner_list"];
  ASSERT_EQ(corners.size(), expected.size()) << report["layout"].dump(1);
  for (const Eigen::Vector2d& e : expected) {
    double nearest = 1e9;
    for (const auto& c : corners)
      nearest = std::min(nearest, (Eigen::Vector2d(c["at"][0], c["at"][2]) - e).norm());
    EXPECT_LT(nearest, 0.06) << "no corner near (" << e.transpose() << ")";
  }
  const auto& openings = report["layout"]["openings"];
  ASSERT_EQ(openings.size(), 1u) << openings.dump(1);
  EXPECT_EQ(openings[0]["id"], "door-1");
  EXPECT_NEAR(openings[0]["width_m"].get<double>(), 0.9, 1e-6);

  // The editor's building model is the edited room: six walls, the cut L's
  // area, the door added by mouse in its wall.
  const IfcReading ifc = read_ifc(tmp.path("model.ifc"));
  EXPECT_EQ(ifc.count.at("IfcWall"), expected.size());
  EXPECT_EQ(ifc.count.at("IfcSpace"), 1u);
  const std::string room_id = report["layout"]["rooms"][0]["id"];
  EXPECT_NEAR(ifc.quantities.at(room_id).at("Qto_SpaceBaseQuantities.NetFloorArea"),
              report["shell"]["floor_area_m2"].get<double>(), 1e-6);
  EXPECT_EQ(ifc.type_of.at("door-1"), "IfcDoor");
  EXPECT_EQ(ifc.fills.size(), 1u);
}

// A wall's length typed: a right click on the wall opens its menu with the
// length field taking the keys; 4.25 and Enter make the wall 4.25 m long,
// in the editor and in the headless run of the saved session's edits.
// A bare rectangular room and a script that shows the plan and writes where
// it is drawn (g.json): what the typed-numbers tests click on.
void rect_room_in_the_plan(const TempDir& tmp) {
  SynthOptions o;
  o.layout = "rect";
  o.seed = 3;
  o.furniture = false;
  tmp.write("room.obj", mesh_to_obj(synth_room(o).mesh));
  tmp.write("plan.txt", "wait\nplan on\nplan-geometry g.json\n");
}

const char* kTypedLength = R"sh(start room.obj --script plan.txt
title 'room\.obj'
await '[ -s g.json ]'
eval "$(python3 -c "import json; w = json.load(open('g.json'))['walls'][0]; print('WALL=%s WX=%d WY=%d' % (w['label'], round(w['px']), round(w['py'])))")"
echo "$WALL" > wall.txt
n=$(grep -c 'up to final' app.log)
xdotool mousemove $WX $WY; sleep 0.4; xdotool click 3; sleep 0.6
if command -v xwd >/dev/null; then xwd -root -silent > menu.xwd; fi
xdotool type --delay 60 '4.25'; xdotool key Return
await "[ \$(grep -c 'up to final' app.log) -gt $n ]"
keys ctrl+s
title 'room\.holorecon\.json$'
keys Escape
finish
)sh";

TEST(GuiPlanWindow, AWallsLengthTypedInItsMenuIsThatLong) {
  if (!have_window_tools()) GTEST_SKIP() << "xvfb-run or xdotool not installed";
  if (std::system("command -v python3 >/dev/null 2>&1") != 0) GTEST_SKIP() << "no python3";
  TempDir tmp;
  rect_room_in_the_plan(tmp);
  const Driven d = drive(tmp, kTypedLength);
  ASSERT_EQ(d.exit_status, 0) << d.log;
  EXPECT_NE(d.log.find("set_wall_length at"), std::string::npos) << d.log;
  const std::string session = tmp.path("room.holorecon.json");
  const nlohmann::json s = read_json(session);
  ASSERT_EQ(s["layout_edits"].size(), 1u) << s.dump(1);
  EXPECT_EQ(s["layout_edits"][0]["op"], "set_wall_length");
  EXPECT_NEAR(s["layout_edits"][0]["length"].get<double>(), 4.25, 1e-6);
  const std::string headless = "cd '" + tmp.path("") + "' && '" + HOLORECON_BINARY +
                               "' run room.obj --layout " + session + " --out out >run.log 2>&1";
  ASSERT_EQ(std::system(headless.c_str()), 0) << read_file_bytes(tmp.path("run.log"));
  const nlohmann::json report = read_json(tmp.path("out/report.json"));
  std::string wall = read_file_bytes(tmp.path("wall.txt"));
  wall.erase(wall.find_last_not_of("\n") + 1);
  bool found = false;
  for (const auto& w : report["layout"]["walls"])
    if (w["label"] == wall) {
      found = true;
      EXPECT_NEAR(w["length_m"].get<double>(), 4.25, 1e-6) << report["layout"]["walls"].dump(1);
    }
  EXPECT_TRUE(found) << wall << " is not in the report";
}

// A corner's place typed in its right-click menu: x (focused) replaced by a
// value 0.3 m over, Enter; the corner is there in report.json.
const char* kTypedCorner = R"sh(start room.obj --script plan.txt
title 'room\.obj'
await '[ -s g.json ]'
eval "$(python3 -c "import json; c = json.load(open('g.json'))['corners'][0]; print('CX=%d CY=%d TO=%.3f Z=%.3f' % (round(c['px']), round(c['py']), c['x'] + 0.3, c['z']))")"
echo "$TO $Z" > corner.txt
n=$(grep -c 'up to final' app.log)
xdotool mousemove $CX $CY; sleep 0.4; xdotool click 3; sleep 0.6
xdotool type --delay 60 "$TO"; xdotool key Return
await "[ \$(grep -c 'up to final' app.log) -gt $n ]"
keys ctrl+s
title 'room\.holorecon\.json$'
keys Escape
finish
)sh";

TEST(GuiPlanWindow, ACornersPlaceTypedInItsMenuIsWhereItGoes) {
  if (!have_window_tools()) GTEST_SKIP() << "xvfb-run or xdotool not installed";
  if (std::system("command -v python3 >/dev/null 2>&1") != 0) GTEST_SKIP() << "no python3";
  TempDir tmp;
  rect_room_in_the_plan(tmp);
  const Driven d = drive(tmp, kTypedCorner);
  ASSERT_EQ(d.exit_status, 0) << d.log;
  double x = 0, z = 0;
  ASSERT_EQ(std::sscanf(read_file_bytes(tmp.path("corner.txt")).c_str(), "%lf %lf", &x, &z), 2);
  const nlohmann::json s = read_json(tmp.path("room.holorecon.json"));
  ASSERT_EQ(s["layout_edits"].size(), 1u) << s.dump(1);
  EXPECT_EQ(s["layout_edits"][0]["op"], "move_corner");
  const std::string headless =
      "cd '" + tmp.path("") + "' && '" + HOLORECON_BINARY +
      "' run room.obj --layout room.holorecon.json --out out >run.log 2>&1";
  ASSERT_EQ(std::system(headless.c_str()), 0) << read_file_bytes(tmp.path("run.log"));
  const nlohmann::json report = read_json(tmp.path("out/report.json"));
  bool found = false;
  for (const auto& w : report["layout"]["walls"])
    found |= std::hypot(w["start"][0].get<double>() - x, w["start"][2].get<double>() - z) < 2e-3;
  EXPECT_TRUE(found) << x << ", " << z << " is no corner of " << report["layout"]["walls"].dump(1);
}

}  // namespace
}  // namespace holo::testing
