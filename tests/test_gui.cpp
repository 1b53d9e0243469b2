// The editor end to end through its scripted mode: offscreen (OSMesa, with
// golden images of the whole UI) and in a real window under xvfb-run. The
// script changes a parameter, hides a segment, discards objects, undoes and
// redoes, saves a session, exports and takes window screenshots.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>

#include "decisions.h"
#include "import/import.h"
#include "io/read_file.h"
#include "label_layout.h"
#include "render/png_io.h"
#include "report.h"
#include "testing/image_compare.h"
#include "testing/test_support.h"
#include "testing/window_driver.h"
#include "union_find.h"

namespace holo::testing {
namespace {

struct ScriptRun {
  TempDir tmp;
  std::string scan, script;
  SynthOptions options;
};

// The bounding boxes of a mesh's connected parts (faces sharing vertices).
std::vector<Box3> part_boxes(const Mesh& m) {
  UnionFind parts(m.vertices.size());
  for (const Tri& t : m.triangles) parts.unite(t[0], t[1]), parts.unite(t[1], t[2]);
  std::map<uint32_t, Box3> boxes;
  for (const Tri& t : m.triangles) boxes[parts.find(t[0])].extend(m.vertices[t[0]]);
  for (uint32_t v = 0; v < m.vertices.size(); ++v)
    if (const auto it = boxes.find(parts.find(v)); it != boxes.end())
      it->second.extend(m.vertices[v]);
  std::vector<Box3> out;
  for (const auto& [root, box] : boxes) out.push_back(box);
  return out;
}

void write_script(ScriptRun& r) {
  SynthOptions& o = r.options;
  o.layout = "pillars";
  o.seed = 1;
  r.scan = r.tmp.write("room.obj", mesh_to_obj(synth_room(o).mesh));
  const std::string d = r.tmp.path("");
  r.script = r.tmp.write("script.txt",
                         "wait\n"
                         "stage walls\n"
                         "set walls.distance 0.035\n"
                         "wait\n"
                         "screenshot " +
                             d +
                             "walls.png\n"
                             "hide wall-1\n"
                             "wait\n"
                             "screenshot " +
                             d +
                             "walls-hidden.png\n"
                             "stage final\n"
                             "discard-all pillar\n"
                             "keep object-2\n"
                             "undo\n"
                             "redo\n"
                             "wait\n"
                             "screenshot " +
                             d +
                             "final.png\n"
                             // The same at the smallest size the panels are made for.
                             "size 1024x700\n"
                             "screenshot " +
                             d +
                             "final-1024x700.png\n"
                             // The plan view, at the usual size.
                             "size 1280x800\n"
                             "plan on\n"
                             "screenshot " +
                             d +
                             "plan.png\n"
                             "plan off\n"
                             "save-session " +
                             d +
                             "room.holorecon.json\n"
                             "export " +
                             d +
                             "room.obj.export.ply\n"
                             "quit\n");
}

// The editor's state directory (autosaves, recent files) of this run alone:
// another test's autosave of the same room would be offered back here.
std::string state_env(const ScriptRun& r) {
  return "XDG_STATE_HOME=" + r.tmp.path("state") + " ";
}

void check_outputs(const ScriptRun& r, const std::string& label) {
  const std::string d = r.tmp.path("");
  // The saved session holds the edits, after the undo and redo.
  const auto j = nlohmann::json::parse(read_file_bytes(d + "room.holorecon.json"));
  EXPECT_DOUBLE_EQ(j["params"]["walls.distance"].get<double>(), 0.035) << label;
  EXPECT_EQ(j["hidden"], nlohmann::json::array({"wall-1"})) << label;
  std::map<std::string, std::string> dec;
  for (const auto& o : j["objects"])
    if (o.contains("decision")) dec[o["id"]] = o["decision"];
  EXPECT_EQ(dec["object-2"], "keep") << label;
  // The exported model: the shell (one closed part round the room) plus one
  // object's mesh, lying in one of the generator's objects; no other object.
  const Scan model = load_scan(d + "room.obj.export.ply");
  const std::vector<Box3> parts = part_boxes(model.mesh);
  ASSERT_EQ(parts.size(), 2u) << label << ": the shell and object-2, nothing else";
  const bool first = parts[0].size().norm() > parts[1].size().norm();
  const Box3 shell = first ? parts[0] : parts[1], object = first ? parts[1] : parts[0];
  const GroundTruth gt = synth_room(r.options).truth;
  Box3 room;  // the true footprint's extent on the floor (scan frame)
  for (const Vec3d& q : gt.footprint_in_scan()) room.extend(q.cast<float>());
  for (int k : {0, 2}) {  // across the floor (up is y, give or take the scan's tilt)
    EXPECT_NEAR(shell.min[k], room.min[k], 0.25) << label << " axis " << k;
    EXPECT_NEAR(shell.max[k], room.max[k], 0.25) << label << " axis " << k;
  }
  bool in_object = false;
  for (const GtObject& g : gt.objects)
    in_object |= (object.min.cast<double>().array() > g.bbox_min.array() - 0.1).all() &&
                 (object.max.cast<double>().array() < g.bbox_max.array() + 0.1).all();
  EXPECT_TRUE(in_object) << label << ": the kept object's mesh lies in no true object";
  // The screenshots: not blank, panels present, the hidden wall gone.
  const view::Image walls = view::read_png(d + "walls.png");
  const view::Image hidden = view::read_png(d + "walls-hidden.png");
  EXPECT_GT(non_background_share(walls), 0.2) << label;
  // The pipeline panel sits at the top left: its title bar is not the viewport's background.
  const size_t px = (size_t(12) * size_t(walls.width) + 100) * 4;
  EXPECT_NE(
      walls.rgba[px],
      walls.rgba[(size_t(walls.height / 2) * size_t(walls.width) + size_t(walls.width / 2)) * 4 +
                 100])
      << label;
  const ImageDiff diff = compare_images(walls, hidden, 30);
  EXPECT_GT(diff.share, 0.005) << label << ": hiding wall-1 changed nothing";
}

TEST(Gui, OffscreenScriptMatchesGoldens) {
  ScriptRun r;
  write_script(r);
  const std::string cmd = state_env(r) + HOLORECON_BINARY + " " + r.scan +
                          " --offscreen --size 1280x800 --script " + r.script;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  check_outputs(r, "offscreen");
  for (const char* shot : {"walls", "final", "final-1024x700", "plan"}) {
    const view::Image img = view::read_png(r.tmp.path(std::string(shot) + ".png"));
    const std::string problem = check_golden(img, std::string("editor-") + shot, 40, 0.03);
    EXPECT_TRUE(problem.empty()) << problem;
    EXPECT_EQ(check_golden_ink(img, std::string("editor-") + shot), "");
  }
}

// The boxes of an SVG's text as cairo draws it: each group of glyphs one
// text, its box the glyphs' outlines (their symbols' path extents) at their
// positions, page points.
std::vector<LabelBox> svg_text_boxes(const std::string& svg) {
  std::map<std::string, LabelBox> glyph;  // a symbol's extent about its origin
  const std::regex symbol(
      R"re(<symbol overflow="visible" id="([^"]+)">\s*<path style="[^"]*" d="([^"]*)")re");
  for (std::sregex_iterator it(svg.begin(), svg.end(), symbol), end; it != end; ++it) {
    const std::string d = (*it)[2];
    std::vector<double> v;
    const std::regex number(R"(-?[0-9]+(\.[0-9]+)?)");
    for (std::sregex_iterator n(d.begin(), d.end(), number), e; n != e; ++n)
      v.push_back(std::stod(n->str()));
    LabelBox b{1e9, 1e9, -1e9, -1e9};
    for (size_t k = 0; k + 1 < v.size(); k += 2)
      b = {std::min(b.x0, v[k]), std::min(b.y0, v[k + 1]), std::max(b.x1, v[k]),
           std::max(b.y1, v[k + 1])};
    if (b.x0 <= b.x1) glyph[(*it)[1]] = b;
  }
  std::vector<LabelBox> out;
  const std::regex group(R"re(<g style="fill:[^"]*">\s*((<use [^>]*/>\s*)+)</g>)re");
  const std::regex use(R"re(<use xlink:href="#([^"]+)" x="([-0-9.]+)" y="([-0-9.]+)"/>)re");
  for (std::sregex_iterator g(svg.begin(), svg.end(), group), end; g != end; ++g) {
    const std::string uses = (*g)[1];
    LabelBox b{1e9, 1e9, -1e9, -1e9};
    for (std::sregex_iterator u(uses.begin(), uses.end(), use), e; u != e; ++u) {
      const auto it = glyph.find((*u)[1]);
      if (it == glyph.end()) continue;  // a space
      const double x = std::stod((*u)[2]), y = std::stod((*u)[3]);
      b = {std::min(b.x0, x + it->second.x0), std::min(b.y0, y + it->second.y0),
           std::max(b.x1, x + it->second.x1), std::max(b.y1, y + it->second.y1)};
    }
    if (b.x0 <= b.x1) out.push_back(b);
  }
  return out;
}

// A hall (9-10 x 14-16 m, with a pilaster's three short walls) in the plan
// view and its floor plan: no wall under 10 cm (layout.min_wall), no label
// over another or over a corner's handle, no text of the SVG over another.
TEST(Gui, TheHallShowsNoShortWallAndNoLabelOverAnother) {
  ScriptRun r;
  r.options.layout = "hall";
  r.options.seed = 3;
  r.scan = r.tmp.write("hall.obj", mesh_to_obj(synth_room(r.options).mesh));
  r.script = r.tmp.write("hall.txt", "wait\nplan on\nsize 1024x700\nwait\nplan-geometry " +
                                         r.tmp.path("geo.json") + "\nexport " +
                                         r.tmp.path("plan.svg") + "\nquit\n");
  const std::string cmd = state_env(r) + HOLORECON_BINARY + " " + r.scan +
                          " --offscreen --size 1024x700 --script " + r.script;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto geo = nlohmann::json::parse(read_file_bytes(r.tmp.path("geo.json")));
  const auto& corners = geo["corners"];
  ASSERT_GE(corners.size(), 8u) << "the pilaster's walls are the point of this room";
  std::vector<LabelBox> handles;
  for (size_t i = 0; i < corners.size(); ++i) {
    const auto &a = corners[i], &b = corners[(i + 1) % corners.size()];
    EXPECT_GE(std::hypot(double(a["x"]) - double(b["x"]), double(a["z"]) - double(b["z"])), 0.1)
        << "wall " << i;
    handles.push_back(box_at({double(a["px"]), double(a["py"])}, {11, 11}));  // a 5.5 px handle
  }
  std::vector<LabelBox> labels;
  for (const auto& l : geo["labels"])
    labels.push_back(
        {double(l["box"][0]), double(l["box"][1]), double(l["box"][2]), double(l["box"][3])});
  EXPECT_GE(labels.size(), 6u) << geo["labels"].dump();  // the long walls' and one short one
  for (size_t i = 0; i < labels.size(); ++i) {
    for (size_t j = i + 1; j < labels.size(); ++j)
      EXPECT_FALSE(labels[i].overlaps(labels[j])) << geo["labels"][i] << geo["labels"][j];
    for (const LabelBox& h : handles) EXPECT_FALSE(labels[i].overlaps(h)) << geo["labels"][i];
  }
  const std::vector<LabelBox> texts = svg_text_boxes(read_file_bytes(r.tmp.path("plan.svg")));
  EXPECT_GE(texts.size(), 12u);  // lengths, names, the room's figures, the title block
  for (size_t i = 0; i < texts.size(); ++i)
    for (size_t j = i + 1; j < texts.size(); ++j)
      EXPECT_FALSE(texts[i].overlaps(texts[j]))
          << "SVG texts " << i << " and " << j << " at " << texts[i].x0 << ", " << texts[i].y0;
}

// A real HoloLens room in the plan view: the evidence under the outline
// (walls seen dark, floor seen blue, furniture fronts), wall labels, the
// room's figures and the scale bar.
TEST(Gui, ARealScanInThePlanViewMatchesItsGolden) {
  const std::string scan = shared_data("hololens_obj_indelens/SRMesh.obj");
  if (scan.empty()) GTEST_SKIP() << "../shared/data absent";
  ScriptRun r;
  r.script =
      r.tmp.write("plan.txt", "wait\nplan on\nscreenshot " + r.tmp.path("plan.png") + "\nquit\n");
  const std::string cmd = state_env(r) + HOLORECON_BINARY + " " + scan +
                          " --offscreen --size 1280x800 --script " + r.script;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const view::Image img = view::read_png(r.tmp.path("plan.png"));
  const std::string problem = check_golden(img, "editor-plan-real-indelens", 40, 0.03);
  EXPECT_TRUE(problem.empty()) << problem;
  EXPECT_EQ(check_golden_ink(img, "editor-plan-real-indelens"), "");
}

TEST(Gui, WindowUnderXvfb) {
  if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "xvfb-run not installed";
  ScriptRun r;
  write_script(r);
  // Under scripts/sanitize.sh the window process runs without LeakSanitizer:
  // Mesa's GLX/DRI driver (uninstrumented) allocates from llvmpipe's
  // JIT-compiled code, which no suppression can name ("<unknown module>").
  // ASan's other checks stay on; the editor's own code is leak-checked in
  // the offscreen tests, in process.
  const char* asan = std::getenv("ASAN_OPTIONS");
  const std::string no_leaks = asan ? "ASAN_OPTIONS=" + std::string(asan) + ":detect_leaks=0 " : "";
  const std::string cmd = state_env(r) + no_leaks + xvfb_run() +
                          "-s '-screen 0 1280x800x24 -noreset' " + HOLORECON_BINARY + " " + r.scan +
                          " --size 1280x800 --script " + r.script;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  check_outputs(r, "window");
}

// Typing as a person (or xdotool) does, faster than the frames: every key
// reaches the text field, BackSpaces included, and a held key repeats. The
// session field is at a fixed place in the 1280x800 layout (Stats and export,
// bottom right); the test types a file name there and presses Save, again
// until that file appears (a Save pressed before the typing is through writes
// another name, which is not counted).
TEST(Gui, EveryKeyReachesATextFieldAndAHeldKeyRepeats) {
  if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0 ||
      std::system("command -v xdotool >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "xvfb-run or xdotool not installed";
  ScriptRun r;
  write_script(r);
  const std::string d = r.tmp.path("");
  const std::string typed = d + "typed-";
  const std::string driver = r.tmp.write(
      "drive.sh",
      "set -u\n"
      "\"$1\" \"$2\" --size 1280x800 2> " +
          d +
          "editor.log & app=$!\n"
          // The title names the scan from the first frame on: the panels are
          // there; the log says when the opening run is through (the Save
          // field then names the session it will keep).
          "xdotool search --sync --name 'room.obj' >/dev/null\n"
          "for i in $(seq 1200); do grep -q 'holorecon: ran' " +
          d +
          "editor.log && break; sleep 0.05; done\n"
          "xdotool mousemove 1010 582 click 1; sleep 0.3; xdotool key ctrl+a\n"
          // 10 X to rub out, then 40 letters of which a held BackSpace takes some
          // (X's key repeat: after 0.66 s, 25 a second).
          "xdotool type --delay 3 '" +
          typed +
          "aaXXXXXXXXXX'\n"
          "xdotool key --delay 3 --repeat 10 BackSpace\n"
          "xdotool type --delay 3 'bcdefghijklmnopqrstuvwxyzbcdefghijklmnop'\n"
          "sleep 1; xdotool keydown BackSpace; sleep 1; xdotool keyup BackSpace; sleep 0.5\n"
          "xdotool type --delay 3 '.holorecon.json'\n"
          "for i in $(seq 40); do\n"
          "  sleep 0.5; xdotool mousemove 1115 582 click 1\n"
          "  ls " +
          d +
          "typed-aa*.holorecon.json >/dev/null 2>&1 && break\n"
          "done\n"
          "kill $app; wait $app 2>/dev/null; exit 0\n");
  const std::string cmd = state_env(r) + xvfb_run() + "-s '-screen 0 1280x800x24 -noreset' sh " +
                          driver + " " + HOLORECON_BINARY + " " + r.scan;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(d))
    if (e.path().filename().string().rfind("typed-aa", 0) == 0 &&
        e.path().filename().string().ends_with(".holorecon.json"))
      names.push_back(e.path().filename().string());
  std::string listing;
  for (const auto& e : std::filesystem::recursive_directory_iterator(d))
    listing += " " + e.path().filename().string();
  ASSERT_FALSE(names.empty()) << "no session saved under the typed name; saved:" << listing;
  // Every X went, every letter came; the held BackSpace repeated (took more
  // than one letter) and was let go (the name kept its start).
  std::string name;
  for (const auto& n : names)
    if (n.find('X') == std::string::npos) name = n;
  ASSERT_FALSE(name.empty()) << names[0];
  const std::string letters = name.substr(
      std::string("typed-aa").size(), name.size() - std::string("typed-aa.holorecon.json").size());
  EXPECT_EQ(std::string("bcdefghijklmnopqrstuvwxyzbcdefghijklmnop").rfind(letters, 0), 0u) << name;
  EXPECT_LT(letters.size(), 38u) << name << ": the held BackSpace did not repeat";
  EXPECT_GT(letters.size(), 0u) << name << ": the held BackSpace went on after it was let go";
}

// Recent files list what opened: a scan that fails to import stays out.
TEST(Gui, AScanThatFailsToImportStaysOutOfRecent) {
  ScriptRun r;
  write_script(r);
  const std::string empty = r.tmp.write("empty.obj", "");
  const std::string quit = r.tmp.write("quit.txt", "wait\nquit\n");
  for (const std::string& scan : {empty, r.scan}) {
    const std::string cmd = state_env(r) + HOLORECON_BINARY + " " + scan +
                            " --offscreen --size 640x480 --script " + quit + " 2>/dev/null";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  const std::string recent = read_file_bytes(r.tmp.path("state") + "/holorecon/recent.txt");
  EXPECT_NE(recent.find(std::filesystem::absolute(r.scan).string()), std::string::npos) << recent;
  EXPECT_EQ(recent.find("empty.obj"), std::string::npos) << recent;
}

TEST(Gui, NoDisplaySaysSoAndPointsAtTheHeadlessCommands) {
  TempDir tmp;
  const std::string cmd = "env -u DISPLAY -u WAYLAND_DISPLAY " + std::string(HOLORECON_BINARY) +
                          " 2>" + tmp.path("err.txt");
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 4);
  const std::string err = read_file_bytes(tmp.path("err.txt"));
  EXPECT_NE(err.find("no display"), std::string::npos) << err;
  EXPECT_NE(err.find("holorecon run"), std::string::npos) << err;
  EXPECT_NE(err.find("xvfb-run"), std::string::npos) << err;
}

}  // namespace
}  // namespace holo::testing
