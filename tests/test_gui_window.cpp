// The editor in a real window under xvfb-run, used as a person would: keys
// and clicks through xdotool, the window's title (the session's name and a
// '*' while unsaved) to know where it stands, its terminal log for what the
// status line said. Each test is one shell driver; scripts make the edits a
// person would make with the panels, the keys do the rest (Ctrl+S, Ctrl+O and
// a typed path, Enter in a dialog, Escape to quit).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "import/import.h"
#include "io/read_file.h"
#include "pipeline.h"
#include "render/png_io.h"
#include "stages/align_stage.h"
#include "stages/objects_stage.h"
#include "testing/image_compare.h"
#include "testing/panel_layout.h"
#include "testing/test_support.h"
#include "testing/window_driver.h"

namespace holo::testing {
namespace {

std::string room(const TempDir& tmp, const std::string& name = "room.obj") {
  SynthOptions o;
  o.layout = "pillars";
  o.seed = 1;
  return tmp.write(name, mesh_to_obj(synth_room(o).mesh));
}

nlohmann::json read_json(const std::string& path) {
  return nlohmann::json::parse(read_file_bytes(path));
}

Vec3d centroid_of(const nlohmann::json& o) {
  return {o["centroid"][0].get<double>(), o["centroid"][1].get<double>(),
          o["centroid"][2].get<double>()};
}

// The script's edits on room.obj saved beside it (Ctrl+S), then quit.
const std::string kSaveBesideAndQuit =
    "title 'room\\.obj \\(unsaved session\\) \\*$'\n"
    "keys ctrl+s\n"
    "title 'room\\.holorecon\\.json$'\n"
    "keys Escape\n"
    "finish\n";

// Save with Ctrl+S, quit with Escape, reopen the session in a fresh process
// (as if its run had numbered the objects the other way round): every
// decision sits on the object at the same centre.
TEST(GuiWindow, AReopenedSessionKeepsEveryDecisionOnItsObject) {
  if (!have_window_tools()) GTEST_SKIP() << "xvfb-run or xdotool not installed";
  TempDir tmp;
  const std::string scan = room(tmp);
  Pipeline p;
  p.set_scan_path(scan);
  p.run_all();
  const auto& objects = p.get<ObjectsOut>().objects;
  ASSERT_GE(objects.size(), 2u);
  const std::string keep = objects[0].id, discard = objects[1].id;
  tmp.write("edit.txt", "wait\nkeep " + keep + "\ndiscard " + discard + "\nwait\n");
  tmp.write("again.txt", "wait\nsave-session " + tmp.path("again.holorecon.json") + "\nquit\n");
  const Driven first = drive(tmp, "start room.obj --script edit.txt\n" + kSaveBesideAndQuit);
  ASSERT_EQ(first.exit_status, 0) << first.log;
  const std::string session = tmp.path("room.holorecon.json");
  nlohmann::json saved = read_json(session);
  // Every object is listed (its id kept on reopening), two with decisions;
  // as a session from elsewhere, only those two are kept.
  ASSERT_EQ(saved["objects"].size(), objects.size()) << saved.dump(1);
  nlohmann::json decided = nlohmann::json::array();
  for (const auto& o : saved["objects"])
    if (o.contains("decision")) decided.push_back(o);
  saved["objects"] = decided;
  ASSERT_EQ(saved["objects"].size(), 2u) << saved.dump(1);
  std::vector<std::pair<Vec3d, std::string>> truth;  // centre, decision
  SynthOptions so;
  so.layout = "pillars";
  so.seed = 1;
  const GroundTruth gt = synth_room(so).truth;
  for (auto& o : saved["objects"]) {
    truth.push_back({centroid_of(o), o["decision"]});
    // The saved centre is the object's, in the scan's frame...
    const RoomObject* ob = p.get<ObjectsOut>().find(o["id"]);
    ASSERT_NE(ob, nullptr);
    EXPECT_LT((centroid_of(o) - p.get<AlignOut>().to_scan(ob->centroid)).norm(), 1e-4) << o.dump();
    // ...and lies in a true object's box (the generator's, scan frame).
    bool in_box = false;
    for (const GtObject& g : gt.objects)
      in_box |= (centroid_of(o).array() > g.bbox_min.array() - 0.1).all() &&
                (centroid_of(o).array() < g.bbox_max.array() + 0.1).all();
    EXPECT_TRUE(in_box) << "saved centre " << centroid_of(o).transpose() << " is in no object";
  }
  // As if that run had numbered them the other way round.
  std::swap(saved["objects"][0]["id"], saved["objects"][1]["id"]);
  tmp.write("room.holorecon.json", saved.dump(1));
  const Driven second = drive(tmp,
                              "start room.holorecon.json --script again.txt\n"
                              "finish\n");
  ASSERT_EQ(second.exit_status, 0) << second.log;
  const nlohmann::json again = read_json(tmp.path("again.holorecon.json"));
  ASSERT_EQ(again["objects"].size(), objects.size()) << again.dump(1);
  size_t decided_again = 0;
  for (const auto& o : again["objects"]) decided_again += o.contains("decision");
  EXPECT_EQ(decided_again, 2u) << again.dump(1);
  for (const auto& [centre, decision] : truth) {
    bool found = false;
    for (const auto& o : again["objects"])
      if ((centroid_of(o) - centre).norm() < 1e-3) {
        found = true;
        EXPECT_EQ(o["decision"], decision) << o.dump();
      }
    EXPECT_TRUE(found) << "no decision at " << centre.transpose() << " in " << again.dump(1);
  }
}

// kill -9 after edits: the next start offers the autosave, Enter recovers
// it (as unsaved edits: a '*' in the title), Ctrl+S saves it.
TEST(GuiWindow, AfterKillDashNineTheNextStartOffersTheEditsBack) {
  if (!have_window_tools()) GTEST_SKIP() << "xvfb-run or xdotool not installed";
  TempDir tmp;
  room(tmp);
  tmp.write("edit.txt", "wait\nset walls.distance 0.042\nexclude wall-3\nwait\n");
  const Driven d =
      drive(tmp,
            "start room.obj --script edit.txt\n"
            // Both edits made (the second waits for the pipeline; an autosave
            // lists wall-3 among the walls found before, so the exclusion
            // list is what tells): then the crash.
            R"(await 'grep -qs "\"exclude\": \[$" "$XDG_STATE_HOME"/holorecon/autosave/*')"
            "\n"
            "kill -9 $app; wait $app\n"
            "start room.obj\n"
            "title 'room\\.obj \\(unsaved session\\)$'\n"
            // Enter, until the recovered edits show (the dialog's first frame may
            // come after the first press).
            "for i in $(seq 20); do\n"
            "  keys Return\n"
            "  xdotool search --name 'unsaved session\\) \\*$' >/dev/null && break\n"
            "done\n"
            "title 'room\\.obj \\(unsaved session\\) \\*$'\n"
            "keys ctrl+s\n"
            "title 'room\\.holorecon\\.json$'\n"
            "keys Escape\n"
            "finish\n");
  ASSERT_EQ(d.exit_status, 0) << d.log;
  const nlohmann::json j = read_json(tmp.path("room.holorecon.json"));
  EXPECT_DOUBLE_EQ(j["params"]["walls.distance"].get<double>(), 0.042) << j.dump(1);
  EXPECT_EQ(j["exclude"], nlohmann::json::array({"wall-3"})) << j.dump(1);
  EXPECT_NE(d.log.find("recovered the unsaved edits"), std::string::npos) << d.log;
}

// Opened again (the command line here; Open and Recent take the same way:
// AppFiles::open), a scan with a saved session is offered it: Escape keeps
// the scan alone, whose Ctrl+S then asks before replacing the session
// (Escape keeps it, byte for byte); at the next start Enter opens it.
TEST(GuiWindow, AScanWithASavedSessionIsOfferedItAndCtrlSAsksBeforeReplacingIt) {
  if (!have_window_tools()) GTEST_SKIP() << "xvfb-run or xdotool not installed";
  TempDir tmp;
  room(tmp);
  tmp.write("edit.txt", "wait\nset walls.distance 0.042\nwait\n");
  const Driven first = drive(tmp, "start room.obj --script edit.txt\n" + kSaveBesideAndQuit);
  ASSERT_EQ(first.exit_status, 0) << first.log;
  const std::string saved = read_file_bytes(tmp.path("room.holorecon.json"));
  tmp.write("again.txt", "wait\nset walls.distance 0.05\nwait\n");
  const Driven d =
      drive(tmp,
            "start room.obj --script again.txt\n"
            "await 'grep -q \"a session of this scan is saved\" app.log'; sleep 0.5\n"
            "keys Escape\n"
            "await 'grep -q \"the scan alone\" app.log'\n"
            "title 'room\\.obj \\(unsaved session\\) \\*$'\n"
            "keys ctrl+s\n"
            "await 'grep -q \"is there already\" app.log'; sleep 0.5\n"
            "keys Escape; sleep 0.5\n"
            "kill -9 $app; wait $app\n"
            "start room.obj\n"
            "await '[ $(grep -c \"a session of this scan is saved\" app.log) -ge 2 ]'; sleep 0.5\n"
            "keys Return\n"
            "title 'room\\.holorecon\\.json$'\n"
            "keys Escape\n"
            "finish\n");
  ASSERT_EQ(d.exit_status, 0) << d.log;
  EXPECT_EQ(read_file_bytes(tmp.path("room.holorecon.json")), saved);
  EXPECT_NE(d.log.find("opened the session of this scan"), std::string::npos) << d.log;
}

// kill -9 of a named session after edits: started again on the session,
// its autosave (beside it) is offered, Enter recovers the edits exactly, and
// Ctrl+S saves them into the session.
TEST(GuiWindow, AfterKillDashNineOfANamedSessionItsEditsAreOfferedBackExactly) {
  if (!have_window_tools()) GTEST_SKIP() << "xvfb-run or xdotool not installed";
  TempDir tmp;
  room(tmp);
  tmp.write("first.txt", "wait\nset walls.distance 0.042\nwait\n");
  tmp.write("edit.txt", "wait\nset walls.distance 0.047\nexclude wall-3\nwait\n");
  const Driven d =
      drive(tmp, "start room.obj --script first.txt\n" + kSaveBesideAndQuit +
                     "start room.holorecon.json --script edit.txt\n"
                     R"(await 'grep -qs "\"exclude\": \[$" room.holorecon.json.autosave')"
                     "\n"
                     "kill -9 $app; wait $app\n"
                     "start room.holorecon.json\n"
                     "title 'room\\.holorecon\\.json$'\n"
                     "for i in $(seq 20); do\n"
                     "  keys Return\n"
                     "  xdotool search --name 'room\\.holorecon\\.json \\*$' >/dev/null && break\n"
                     "done\n"
                     "title 'room\\.holorecon\\.json \\*$'\n"
                     "keys ctrl+s\n"
                     "title 'room\\.holorecon\\.json$'\n"
                     "keys Escape\n"
                     "finish\n");
  ASSERT_EQ(d.exit_status, 0) << d.log;
  const nlohmann::json j = read_json(tmp.path("room.holorecon.json"));
  EXPECT_DOUBLE_EQ(j["params"]["walls.distance"].get<double>(), 0.047) << j.dump(1);
  EXPECT_EQ(j["exclude"], nlohmann::json::array({"wall-3"})) << j.dump(1);
  EXPECT_NE(d.log.find("recovered the unsaved edits"), std::string::npos) << d.log;
  EXPECT_FALSE(std::filesystem::exists(tmp.path("room.holorecon.json.autosave")));
}

// Ctrl+O and a typed path open a second scan: Ctrl+S then saves its own
// session, beside it, and the first scan's session file stays as it was.
TEST(GuiWindow, CtrlSAfterASecondScanLeavesTheFirstSessionAlone) {
  if (!have_window_tools()) GTEST_SKIP() << "xvfb-run or xdotool not installed";
  TempDir tmp;
  const std::string a = room(tmp, "a.obj");
  const std::string b = tmp.write("b.obj", read_file_bytes(a) + "# another scan\n");
  tmp.write("edit.txt", "wait\nset walls.distance 0.04\nwait\n");
  const Driven d = drive(tmp,
                         "start a.obj --script edit.txt\n"
                         "title 'a\\.obj \\(unsaved session\\) \\*$'\n"
                         "keys ctrl+s\n"
                         "title 'a\\.holorecon\\.json$'\n"
                         "cp a.holorecon.json a.saved\n"
                         "keys ctrl+o\n"
                         "await 'grep -q \"type or paste\" app.log'; sleep 0.3\n"
                         "xdotool type --delay 20 \"$D/b.obj\"; keys Return\n"
                         "title 'b\\.obj \\(unsaved session\\)$'\n"
                         // The top view: no unsaved edit, but saved with b's
                         // session (the keys are handled in order).
                         "keys 2\n"
                         "keys ctrl+s\n"
                         "title 'b\\.holorecon\\.json$'\n"
                         "keys Escape\n"
                         "finish\n");
  ASSERT_EQ(d.exit_status, 0) << d.log;
  EXPECT_EQ(read_file_bytes(tmp.path("a.holorecon.json")), read_file_bytes(tmp.path("a.saved")));
  const nlohmann::json jb = read_json(tmp.path("b.holorecon.json"));
  EXPECT_EQ(jb["scan"], b);
  EXPECT_EQ(jb["camera"]["view"], "top");
  EXPECT_EQ(jb["params"].count("walls.distance"), 0u) << jb.dump(1);
  EXPECT_NE(d.log.find("saved " + tmp.path("b.holorecon.json")), std::string::npos) << d.log;
}

// The share of the viewport's middle that is not its background colour.
double drawn_share(const view::Image& img) {
  const uint8_t* bg = &img.rgba[(size_t(8) * size_t(img.width) + size_t(img.width / 2)) * 4];
  size_t drawn = 0, all = 0;
  for (int y = img.height / 4; y < img.height * 3 / 4; ++y)
    for (int x = img.width / 4; x < img.width * 3 / 4; ++x, ++all) {
      const uint8_t* px = &img.rgba[(size_t(y) * size_t(img.width) + size_t(x)) * 4];
      if (std::abs(px[0] - bg[0]) + std::abs(px[1] - bg[1]) + std::abs(px[2] - bg[2]) > 24) ++drawn;
    }
  return double(drawn) / double(all);
}

// An empty .obj opened after a good scan: the view is cleared (the panel's
// Screenshot button writes the viewport), and the status line says why.
TEST(GuiWindow, AnEmptyScanAfterAGoodOneClearsTheViewAndSaysWhy) {
  if (!have_window_tools()) GTEST_SKIP() << "xvfb-run or xdotool not installed";
  TempDir tmp;
  room(tmp);
  const std::string empty = tmp.write("empty.obj", "");
  // The Screenshot button of Stats and export, in the 1280x800 layout.
  const std::string shot =
      "shot() {\n"
      "  rm -f viewport.png\n"
      "  for i in $(seq 40); do\n"
      "    xdotool mousemove 1130 559 click 1; sleep 0.3\n"
      "    [ -s viewport.png ] && break\n"
      "  done\n"
      "  mv viewport.png \"$1\"\n"
      "}\n";
  const Driven d = drive(tmp, shot +
                                  "start room.obj\n"
                                  "title 'room\\.obj'\n"
                                  "await 'grep -q \"up to final\" app.log'\n"
                                  "shot before.png\n"
                                  "keys ctrl+o\n"
                                  "await 'grep -q \"type or paste\" app.log'; sleep 0.3\n"
                                  "xdotool type --delay 20 \"$D/empty.obj\"; "
                                  "keys Return\n"
                                  "title 'empty\\.obj'\n"
                                  "await 'grep -q \"could not open\" app.log'\n"
                                  "shot after.png\n"
                                  "keys Escape\n"
                                  "finish\n");
  ASSERT_EQ(d.exit_status, 0) << d.log;
  EXPECT_NE(d.log.find("could not open " + empty + ": " + empty + ": empty file"),
            std::string::npos)
      << d.log;
  const view::Image before = view::read_png(tmp.path("before.png"));
  const view::Image after = view::read_png(tmp.path("after.png"));
  EXPECT_GT(drawn_share(before), 0.1) << "the good scan was not on screen";
  EXPECT_LT(drawn_share(after), 0.001) << "the good scan's model stayed on screen";
}

// Save As onto a file that is there already asks first, and Escape keeps the
// file as it was; Export onto the scan itself is refused. As a technician
// would: the Save field typed into, the buttons clicked (1280x800 layout).
TEST(GuiWindow, SaveAsOntoAnExistingFileAsksAndEscapeKeepsIt) {
  if (!have_window_tools()) GTEST_SKIP() << "xvfb-run or xdotool not installed";
  TempDir tmp;
  const std::string scan = room(tmp);
  const std::string notes = tmp.write("notes.json", "{\"mine\": true}\n");
  const std::string scan_bytes = read_file_bytes(scan);
  const Driven d = drive(tmp,
                         "start room.obj\n"
                         "title 'room\\.obj'\n"
                         "await 'grep -q \"up to final\" app.log'\n"
                         "xdotool mousemove 1015 582 click 1; sleep 0.3; xdotool key ctrl+a\n"
                         "xdotool type --delay 20 \"$D/notes.json\"\n"
                         "xdotool mousemove 1115 582 click 1\n"
                         "await 'grep -q \"notes.json is there already\" app.log'; sleep 0.5\n"
                         "keys Escape\n"
                         "await 'grep -q \"kept .*notes.json as it was\" app.log'\n"
                         "xdotool mousemove 1015 536 click 1; sleep 0.3; xdotool key ctrl+a\n"
                         "xdotool type --delay 20 \"$D/room.obj\"\n"
                         "xdotool mousemove 1122 536 click 1\n"
                         "await 'grep -q \"is an input of this run\" app.log'\n"
                         "keys Escape\n"
                         "finish\n");
  ASSERT_EQ(d.exit_status, 0) << d.log;
  EXPECT_EQ(read_file_bytes(notes), "{\"mine\": true}\n");
  EXPECT_EQ(read_file_bytes(scan), scan_bytes);
}

// Escape with unsaved edits asks (the question is not cancelled by the press
// that opened it): Enter then saves and quits. Escape on the plan's
// right-click menu closes the menu, not the editor.
TEST(GuiWindow, EscapeAsksAboutUnsavedEditsAndClosesMenusNotTheEditor) {
  if (!have_window_tools()) GTEST_SKIP() << "xvfb-run or xdotool not installed";
  TempDir tmp;
  SynthOptions o;
  o.seed = 2;
  tmp.write("room.obj", mesh_to_obj(synth_room(o).mesh));
  // The plan view, and where its first wall is drawn (plan-geometry).
  tmp.write("edit.txt", "wait\nset walls.distance 0.042\nwait\nplan on\nplan-geometry g.json\n");
  tmp.write("wall.py",
            "import json\n"
            "w = json.load(open('g.json'))['walls'][0]\n"
            "print('WX=%d WY=%d' % (round(w['px']), round(w['py'])))\n");
  const Driven d = drive(tmp,
                         "start room.obj --script edit.txt\n"
                         "title 'room\\.obj \\(unsaved session\\) \\*$'\n"
                         "await '[ -s g.json ]'; eval \"$(python3 wall.py)\"\n"
                         "xdotool mousemove $WX $WY click 3; sleep 1.5\n"
                         "xdotool key Escape; sleep 1.5\n"
                         "xdotool search --name 'unsaved session' >/dev/null || "
                         "{ echo 'Escape on the menu closed the editor' >&2; exit 3; }\n"
                         "if grep -q 'save them before quitting' app.log; then "
                         "echo 'Escape on the menu went on to quit' >&2; kill -9 $app; exit 3; fi\n"
                         "keys Escape\n"
                         "await 'grep -q \"save them before quitting\" app.log'; sleep 0.5\n"
                         "keys Return\n"
                         "await 'test -s room.holorecon.json'\n"
                         "finish\n");
  ASSERT_EQ(d.exit_status, 0) << d.log;
  ASSERT_TRUE(std::filesystem::exists(tmp.path("room.holorecon.json"))) << d.log;
  EXPECT_DOUBLE_EQ(
      read_json(tmp.path("room.holorecon.json"))["params"]["walls.distance"].get<double>(), 0.042);
  // The menu was open and Escape closed it: no edit was made from it.
  EXPECT_TRUE(read_json(tmp.path("room.holorecon.json"))["layout_edits"].empty());
}

// Walls RANSAC at its most iterations on a dense cloud (a run of seconds),
// then reset once it is running: the long run is cancelled, not waited for,
// and the reset's run of the walls stage alone goes through. (How soon it is
// ready is a benchmark's business: bench_editor, a newer value over a long
// walls run.)
TEST(GuiWindow, AResetDuringALongRansacRunShowsWithoutWaitingForIt) {
  if (!have_window_tools()) GTEST_SKIP() << "xvfb-run or xdotool not installed";
  TempDir tmp;
  room(tmp);
  // 575 thousand points, inliers within 5 mm: walls take 0.2 s at 300
  // iterations, 3 s at 20000 (this machine, idle; more under load).
  tmp.write("long.txt",
            "set walls.distance 0.005\nset sample.density 5000\nset downsample.voxel 0.01\n"
            "stage walls\nwait\n"
            "set walls.iterations 20000\nwait-running walls\nreset walls.iterations\nwait\nquit\n");
  const Driven d = drive(tmp, "start room.obj --script long.txt\nfinish\n");
  ASSERT_EQ(d.exit_status, 0) << d.log;
  // The runs that went through: the first wait's, then the reset's. The
  // 20000 iterations' run, reset while it ran, never did.
  struct Run {
    int stages = 0;
    std::string last;
    double compute = 0, ready = 0;
  };
  std::vector<Run> runs;
  std::istringstream lines(d.log);
  for (std::string line; std::getline(lines, line);) {
    Run r;
    char last[64] = {};
    if (std::sscanf(line.c_str(), "holorecon: ran %d stage(s) up to %63s in %lf ms, ready %lf ms",
                    &r.stages, last, &r.compute, &r.ready) == 4) {
      r.last = last;
      runs.push_back(r);
    }
  }
  // The opening run to the final model goes through too where the machine
  // finishes it before the script's first edit (a fast one does, in 0.4 s).
  if (!runs.empty() && runs.front().last == "final") runs.erase(runs.begin());
  ASSERT_EQ(runs.size(), 2u) << d.log;
  EXPECT_GT(runs[0].stages, 1) << d.log;  // the first wait's: sample .. walls
  const Run& reset = runs[1];
  EXPECT_EQ(reset.stages, 1) << d.log;  // walls alone
  EXPECT_EQ(reset.last, "walls") << d.log;
}

// A real window resized through the window system, to the smallest and the
// largest size the panels are made for: none leaves the window or overlaps another.
TEST(GuiWindow, PanelsFitTheWindowAfterAResize) {
  if (!have_window_tools()) GTEST_SKIP() << "xvfb-run or xdotool not installed";
  TempDir tmp;
  room(tmp);
  tmp.write("resize.txt",
            "wait\nstage walls\ncolour height\nsize 1024x700\npanel-rects small.json\n"
            "size 2560x1440\npanel-rects large.json\nquit\n");
  const Driven d = drive(tmp, "start room.obj --script resize.txt\nfinish\n");
  ASSERT_EQ(d.exit_status, 0) << d.log;
  for (const auto& [file, w, h] :
       {std::tuple{"small.json", 1024, 700}, std::tuple{"large.json", 2560, 1440}}) {
    const nlohmann::json j = read_json(tmp.path(file));
    EXPECT_EQ(j["width"], w) << "the window was not resized";
    EXPECT_EQ(j["height"], h) << "the window was not resized";
    std::vector<PanelBox> boxes;
    for (const auto& p : j["panels"]) boxes.push_back({p["title"], p["x"], p["y"], p["w"], p["h"]});
    EXPECT_EQ(boxes.size(), 6u) << j.dump(1);  // five panels and the legend
    EXPECT_EQ(panel_layout_problems(boxes, w, h), std::vector<std::string>{});
  }
}

// The bounding box (left, top, right, bottom) of the room's outline in a
// screenshot of the plan view, between the panels, above the scale bar: its
// blue stroke (plan_view_draw.cpp kOutline). Not the labels: they keep clear
// of the panels and of each other, so they do not move with the room.
std::array<int, 4> drawn_box(const view::Image& img) {
  const auto px = [&](int x, int y) {
    return &img.rgba[(size_t(y) * size_t(img.width) + size_t(x)) * 4];
  };
  const int outline[3] = {30, 80, 200};
  std::array<int, 4> b{img.width, img.height, -1, -1};
  for (int y = 45; y < 700; ++y)
    for (int x = 312; x < 930; ++x) {
      const uint8_t* p = px(x, y);
      if (std::abs(p[0] - outline[0]) + std::abs(p[1] - outline[1]) + std::abs(p[2] - outline[2]) >
          40)
        continue;
      b = {std::min(b[0], x), std::min(b[1], y), std::max(b[2], x), std::max(b[3], y)};
    }
  return b;
}

// Map-like navigation in a real window (xdotool), measured in screenshots:
// a drag moves the room with the mouse, both ways (the horizontal pan was
// inverted); wheel turns zoom about the cursor (it zoomed about the middle).
TEST(GuiWindow, PanFollowsTheMouseAndZoomKeepsWhatIsUnderTheCursor) {
  if (!have_window_tools()) GTEST_SKIP() << "xvfb-run or xdotool not installed";
  if (std::system("command -v xwd >/dev/null && command -v xwdtopnm >/dev/null && "
                  "command -v python3 >/dev/null") != 0)
    GTEST_SKIP() << "xwd, netpbm or python3 not installed";
  TempDir tmp;
  SynthOptions o;
  o.layout = "rect";
  o.seed = 3;
  o.furniture = false;
  tmp.write("room.obj", mesh_to_obj(synth_room(o).mesh));
  tmp.write("plan.txt", "wait\nplan on\nplan-geometry g.json\n");
  // The zoom's cursor: the room's top left corner where the pan took it.
  tmp.write("corner.py",
            "import json\n"
            "c = min(json.load(open('g.json'))['corners'], key=lambda c: c['px'] + c['py'])\n"
            "print('CX=%d CY=%d' % (round(c['px']) - 60, round(c['py']) - 45))\n");
  const Driven d =
      drive(tmp,
            "shot() { sleep 0.8; xwd -root -silent | xwdtopnm 2>/dev/null | pnmtopng > \"$1\"; }\n"
            "start room.obj --script plan.txt\n"
            "title 'room\\.obj'\n"
            "await '[ -s g.json ]'\n"
            "xdotool mousemove 640 420; shot a.png\n"
            "xdotool mousedown 3; sleep 0.2\n"
            "for i in 1 2 3; do xdotool mousemove_relative -- -20 -15; sleep 0.15; done\n"
            "sleep 0.2; xdotool mouseup 3; shot b.png\n"
            "eval \"$(python3 corner.py)\"\n"
            "xdotool mousemove $CX $CY; sleep 0.3\n"
            "xdotool click 4; sleep 0.3; xdotool click 4; shot c.png\n"
            "keys Escape\n"
            "finish\n");
  ASSERT_EQ(d.exit_status, 0) << d.log;
  const auto a = drawn_box(view::read_png(tmp.path("a.png")));
  const auto b = drawn_box(view::read_png(tmp.path("b.png")));
  const auto c = drawn_box(view::read_png(tmp.path("c.png")));
  ASSERT_GT(a[2] - a[0], 200) << "no room drawn";
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(b[k] - a[k], k % 2 ? -45 : -60, 3) << "edge " << k;
  // Zoomed in about the corner: it stays, the room grows.
  EXPECT_NEAR(c[0], b[0], 4);
  EXPECT_NEAR(c[1], b[1], 4);
  EXPECT_GT(c[2] - c[0], (b[2] - b[0]) * 1.1);
}

// The Export field acts on Enter, and a name typed there lands beside the
// scan (as Save's does), not in the folder the editor was started from; the
// status line gives the whole path.
TEST(GuiWindow, EnterInTheExportFieldWritesBesideTheScan) {
  if (!have_window_tools()) GTEST_SKIP() << "xvfb-run or xdotool not installed";
  TempDir tmp;
  room(tmp);
  std::filesystem::create_directories(tmp.path("elsewhere"));
  // The Export field of Stats and export, in the 1280x800 layout.
  const Driven d =
      drive(tmp,
            "cd elsewhere\n"
            "start \"$D/room.obj\"\n"
            "title 'room\\.obj'\n"
            "await 'grep -q \"up to final\" ../app.log'\n"
            "xdotool mousemove 1010 536 click 1; sleep 0.3\n"
            "xdotool key ctrl+a; xdotool type --delay 20 'plan.svg'; xdotool key Return\n"
            "await 'test -s ../plan.svg'\n"
            "keys Escape\n"
            "finish\n");
  ASSERT_EQ(d.exit_status, 0) << d.log;
  EXPECT_TRUE(std::filesystem::exists(tmp.path("plan.svg")));
  EXPECT_FALSE(std::filesystem::exists(tmp.path("elsewhere/plan.svg")));
  EXPECT_NE(d.log.find("exported " + tmp.path("plan.svg")), std::string::npos) << d.log;
}

// The Open field offers the last path selected: what is typed replaces it
// (it was appended to the old path, the cursor at its end).
TEST(GuiWindow, TypingInTheOpenFieldReplacesTheLastPath) {
  if (!have_window_tools()) GTEST_SKIP() << "xvfb-run or xdotool not installed";
  TempDir tmp;
  room(tmp);
  const Driven d = drive(tmp,
                         "start room.obj\n"
                         "title 'room\\.obj'\n"
                         "await 'grep -q \"up to final\" app.log'\n"
                         "keys ctrl+o\n"
                         "await 'grep -q \"type or paste\" app.log'; sleep 0.3\n"
                         "xdotool type --delay 20 \"$D/first.obj\"; keys Return\n"
                         "await 'grep -q \"first.obj: no such file\" app.log'\n"
                         "keys ctrl+o; sleep 0.5\n"
                         "xdotool type --delay 20 \"$D/second.obj\"; keys Return\n"
                         "await 'grep -q \"such file\" app.log && grep -q \"second.obj\" app.log'\n"
                         "keys Escape\n"
                         "finish\n");
  ASSERT_EQ(d.exit_status, 0) << d.log;
  const size_t at = d.log.find("/second.obj: no such file");
  ASSERT_NE(at, std::string::npos) << d.log;
  const size_t line = d.log.rfind('\n', at);
  EXPECT_EQ(d.log.substr(line + 1, at - line).find("first.obj"), std::string::npos) << d.log;
}

}  // namespace
}  // namespace holo::testing
