// The holorecon program end to end: synth, run, report.json, exit statuses,
// --help, and that a failed run never clobbers earlier outputs.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "import/import.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

using Result = CommandResult;
Result holorecon(const std::string& args, const std::string& env = "") {
  return run_holorecon(args, env);
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(Cli, SynthThenRunWritesReportAndStageOutputs) {
  TempDir t;
  const std::string scan = t.path("room.obj");
  Result s = holorecon("synth --layout angled --seed 5 --out " + scan);
  ASSERT_EQ(s.status, 0) << s.output;
  EXPECT_TRUE(std::filesystem::exists(t.path("room.gt.json")));
  Result r = holorecon("run " + scan + " --out " + t.path("out") + " --exclude wall-1");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("walls"), std::string::npos);
  const auto rep = read_json(t.path("out/report.json"));
  EXPECT_EQ(rep["input"]["path"], scan);
  const Scan written = load_scan(scan);
  EXPECT_EQ(rep["input"]["triangles"].get<size_t>(), written.mesh.triangle_count());
  EXPECT_EQ(rep["input"]["vertices"].get<size_t>(), written.mesh.vertex_count());
  EXPECT_EQ(rep["input"]["groups"].get<size_t>(), written.mesh.group_names.size());
  EXPECT_GT(written.mesh.group_names.size(), 1u);  // HoloLens-like chunks
  EXPECT_EQ(rep["up"].size(), 3u);
  EXPECT_EQ(rep["floor"]["plane"].size(), 4u);
  EXPECT_EQ(rep["ceiling"]["plane"].size(), 4u);
  ASSERT_EQ(rep["walls"].size(), 4u);
  EXPECT_EQ(rep["walls"][0]["id"], "wall-1");
  EXPECT_TRUE(rep["walls"][0]["excluded"].get<bool>());
  for (const auto& w : rep["walls"]) {
    EXPECT_GT(w["length_m"].get<double>(), 1.0);
    EXPECT_GT(w["height_m"].get<double>(), 2.0);
    EXPECT_GT(w["inliers"].get<int>(), 100);
  }
  for (const char* stage :
       {"import", "clean", "sample", "align", "downsample", "outline", "floor", "walls"})
    EXPECT_TRUE(rep["timings_ms"].contains(stage)) << stage;
  // By default the model and the small files; the intermediates only with --outputs all.
  const char* intermediates[] = {"clean.ply",    "sample.ply", "downsample.ply",
                                 "segments.ply", "floor.ply",  "outline_hull.ply"};
  for (const char* f : {"shell.obj", "final.obj", "decisions.json", "objects.ply", "patches.ply",
                        "outline_footprint.ply"})
    EXPECT_TRUE(std::filesystem::exists(t.path("out/") + f)) << f;
  for (const char* f : intermediates)
    EXPECT_FALSE(std::filesystem::exists(t.path("out/") + f)) << f;
  EXPECT_FALSE(rep["outline"].contains("hull_triangles"));  // the 3D hull was never made
  ASSERT_EQ(
      holorecon("run " + t.path("room.obj") + " --out " + t.path("all") + " --outputs all").status,
      0);
  for (const char* f : intermediates) EXPECT_TRUE(std::filesystem::exists(t.path("all/") + f)) << f;
  EXPECT_GT(read_json(t.path("all/report.json"))["outline"]["hull_triangles"].get<int>(), 10);
}

TEST(Cli, ParamsFileSetAndUntil) {
  TempDir t;
  const std::string scan = t.path("room.obj");
  ASSERT_EQ(holorecon("synth --seed 2 --out " + scan).status, 0);
  t.write("p.json", R"({"params": {"walls.method": "cgal", "downsample.voxel": 0.05}})");
  Result r = holorecon("run " + scan + " --out " + t.path("o") + " --params " + t.path("p.json") +
                       " --set walls.distance=0.04 --until floor -q");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto rep = read_json(t.path("o/report.json"));
  EXPECT_EQ(rep["params"]["walls.method"], "cgal");
  EXPECT_DOUBLE_EQ(rep["params"]["walls.distance"].get<double>(), 0.04);
  EXPECT_DOUBLE_EQ(rep["params"]["downsample.voxel"].get<double>(), 0.05);
  EXPECT_FALSE(rep.contains("walls"));  // stopped after floor
  EXPECT_TRUE(rep.contains("floor"));
}

TEST(Cli, ExitStatusesAndMessages) {
  TempDir t;
  Result bad = holorecon("run " + t.write("bad.obj", "v 0 0 0\nv 1 0\n") + " --out " + t.path("o"));
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.output.find("bad.obj:line 2"), std::string::npos) << bad.output;
  Result range = holorecon("run x.obj --out " + t.path("o") + " --set walls.distance=7");
  EXPECT_EQ(range.status, 1);
  EXPECT_NE(range.output.find("walls.distance"), std::string::npos);
  Result stage = holorecon("run x.obj --out o --until nowhere");
  EXPECT_EQ(stage.status, 1);
  EXPECT_NE(stage.output.find("unknown stage"), std::string::npos);
  // A stage failure (1 cm scan) writes what was done and exits 3.
  Result tiny =
      holorecon("run " + t.write("tiny.obj", "v 0 0 0\nv 0.01 0 0\nv 0 0 0.01\nf 1 2 3\n") +
                " --out " + t.path("tiny"));
  EXPECT_EQ(tiny.status, 3) << tiny.output;
  EXPECT_NE(tiny.output.find("stage '"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(t.path("tiny/report.json")));
}

// The bad-input classes of issue 13, each with its exit status and message.
TEST(Cli, BadInputClassesGetTheirStatusAndMessage) {
  TempDir t;
  const std::string scan = t.path("room.obj");
  ASSERT_EQ(holorecon("synth --seed 2 --out " + scan).status, 0);
  auto expect = [](const Result& r, int status, const std::string& fragment) {
    EXPECT_EQ(r.status, status) << r.output;
    EXPECT_NE(r.output.find(fragment), std::string::npos) << r.output;
  };
  // JSON numbers beyond a double: a clear error, not an abort.
  const std::string huge = t.write("huge.json", R"({"params": {"walls.distance": 1e400}})");
  expect(holorecon("run " + scan + " --out " + t.path("o") + " --params " + huge), 2,
         "huge.json: not usable JSON");
  expect(holorecon("run " + scan + " --out " + t.path("o") + " --decisions " + huge), 2,
         "number overflow");
  // Only decimal numbers in --set.
  expect(holorecon("run " + scan + " --out " + t.path("o") + " --set walls.distance=0x1p-4"), 1,
         "'0x1p-4' is not a decimal number");
  expect(holorecon("run " + scan + " --out " + t.path("o") + " --set walls.distance=' 0.05'"), 1,
         "not a decimal number");
  // --out naming a file, or under one: status 5 before any work.
  const std::string file = t.write("afile", "x");
  expect(holorecon("run " + scan + " --out " + file + " -q"), 5, "cannot create the output folder");
  expect(holorecon("run " + scan + " --out " + file + "/sub -q"), 5, "afile/sub");
  // Ids that name nothing: errors naming the id.
  expect(holorecon("run " + scan + " --out " + t.path("o") + " --exclude wall-99 -q"), 1,
         "excluded segment 'wall-99' names nothing");
  const std::string dec = t.write("d.json", R"({"objects": {"object-99": "keep"}})");
  expect(holorecon("run " + scan + " --out " + t.path("o") + " --decisions " + dec + " -q"), 1,
         "object decision 'object-99' names nothing");
}

// A run killed mid-write leaves `.NAME.holorecon-tmp-PID-RANDOM`; the next run into the folder
// removes it. Two runs cannot write into one folder at once.
TEST(Cli, OutputFolderIsLockedAndCleaned) {
  TempDir t;
  const std::string scan = t.path("room.obj");
  ASSERT_EQ(holorecon("synth --seed 2 --out " + scan).status, 0);
  std::filesystem::create_directories(t.path("o"));
  const std::string stale = t.write("o/.report.json.holorecon-tmp-999999999-ab12", "half");
  const Result r = holorecon("run " + scan + " --out " + t.path("o") + " --until floor -q");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(std::filesystem::exists(stale));
  // Hold the lock as a running holorecon would.
  const std::string lock = t.path("o/.holorecon.lock");
  const int fd = ::open(lock.c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const Result busy = holorecon("run " + scan + " --out " + t.path("o") + " --until floor -q");
  EXPECT_EQ(busy.status, 5) << busy.output;
  EXPECT_NE(busy.output.find("another holorecon run is writing into this folder"),
            std::string::npos)
      << busy.output;
  ::close(fd);
}

TEST(Cli, HelpListsStagesAndParameters) {
  Result h = holorecon("--help");
  EXPECT_EQ(h.status, 0);
  for (const char* s :
       {"run", "synth", "walls.distance", "floor.min_area", "downsample.voxel", "[0.005 .. 0.2]"})
    EXPECT_NE(h.output.find(s), std::string::npos) << s;
  Result r = holorecon("run --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("--until"), std::string::npos);
  EXPECT_NE(r.output.find("walls.method"), std::string::npos);
}

// `holorecon params` says which parameters the editor folds away as advanced.
TEST(Cli, ParamsMarksTheAdvancedOnes) {
  const Result p = holorecon("params");
  ASSERT_EQ(p.status, 0);
  auto line_of = [&](const std::string& id) {
    const size_t at = p.output.find("      " + id + " ");
    return at == std::string::npos ? std::string()
                                   : p.output.substr(at, p.output.find('\n', at) - at);
  };
  EXPECT_NE(line_of("layout.kink_offset").find("(advanced)"), std::string::npos);
  EXPECT_NE(line_of("layout.extent_trim").find("(advanced)"), std::string::npos);
  const std::string corner = line_of("layout.corner_cost");
  ASSERT_FALSE(corner.empty());
  EXPECT_EQ(corner.find("(advanced)"), std::string::npos);
}

// `synth --session K` scans the same room again: another scan, the same
// footprint, the session in the ground truth.
TEST(Cli, SynthSessionScansTheSameRoomAgain) {
  TempDir t;
  ASSERT_EQ(holorecon("synth --layout rect --seed 5 --out " + t.path("a/room.obj")).status, 0);
  const Result s =
      holorecon("synth --layout rect --seed 5 --session 2 --out " + t.path("b/room.obj"));
  ASSERT_EQ(s.status, 0) << s.output;
  const auto a = read_json(t.path("a/room.gt.json")), b = read_json(t.path("b/room.gt.json"));
  EXPECT_EQ(a["session"], 0);
  EXPECT_EQ(b["session"], 2);
  EXPECT_EQ(a["floor_area_m2"], b["floor_area_m2"]);
  EXPECT_EQ(a["ceiling_height_m"], b["ceiling_height_m"]);
  EXPECT_NE(a["head_in_room_frame"], b["head_in_room_frame"]);
  EXPECT_NE(load_scan(t.path("a/room.obj")).mesh.vertices,
            load_scan(t.path("b/room.obj")).mesh.vertices);
}

}  // namespace
}  // namespace holo::testing

namespace holo::testing {
namespace {

// Issue 12: a headless command loads no GL, window, UI or VTK library and none
// of Debian's big PCL builds (each cost tens of ms of relocations at start).
TEST(Cli, HeadlessCommandsLoadNoDrawingOrVtkLibrary) {
  const Result libs = holorecon("--help", "LD_DEBUG=libs ");
  ASSERT_EQ(libs.status, 0);
  ASSERT_NE(libs.output.find("libpcl_common"), std::string::npos) << "LD_DEBUG gave nothing";
  for (const char* lib : {"libOSMesa", "libGL", "libglfw", "libLLVM", "libvtk", "libpcl_features",
                          "libpcl_segmentation", "libpcl_surface", "libpcl_filters"})
    EXPECT_EQ(libs.output.find(lib), std::string::npos) << lib << " is loaded by --help";
}

// The drawing commands go to holorecon-view; without it they say what is missing.
TEST(Cli, DrawingCommandsNameTheMissingViewProgram) {
  TempDir t;
  const Result r = holorecon("snapshot nosuch.obj --out " + t.path("s.png"));
  EXPECT_EQ(r.status, 2) << r.output;  // holorecon-view ran and found no scan
  EXPECT_NE(r.output.find("nosuch.obj"), std::string::npos) << r.output;
  const Result missing = holorecon("snapshot nosuch.obj --out " + t.path("s.png"),
                                   "HOLORECON_VIEW=" + t.path("no-such-program") + " ");
  EXPECT_EQ(missing.status, 6) << missing.output;
  EXPECT_NE(missing.output.find("no-such-program"), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("holorecon-view"), std::string::npos) << missing.output;
}

}  // namespace
}  // namespace holo::testing
