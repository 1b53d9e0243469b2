// The stage framework: kept outputs, invalidation, progress, cancellation,
// timings, stable segment ids and exclusions.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <atomic>

#include "display.h"
#include "error.h"
#include "export/export.h"
#include "mesh/mesh_ops.h"
#include "report.h"
#include "stages/stage.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

Scan synthetic_scan(uint32_t seed = 1, const std::string& layout = "rect") {
  SynthOptions o;
  o.seed = seed;
  o.layout = layout;
  Scan s;
  s.format = "obj";
  s.mesh = synth_room(o).mesh;
  return s;
}

TEST(Pipeline, StagesAreInTheDesignedOrder) {
  std::vector<std::string> ids;
  for (const auto& s : Pipeline::stages()) ids.push_back(s.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"import", "clean", "sample", "align", "downsample",
                                           "outline", "floor", "walls", "patches", "layout",
                                           "shell", "interior", "objects", "meshes", "final"}));
  EXPECT_THROW(Pipeline::stage_index("shell-of-the-future"), Error);
}

// What each stage shows, as a count of non-empty layers.
class CountingDisplay : public Display {
 public:
  int layers = 0;
  void cloud(const CloudLayer& l) override { layers += l.cloud && !l.cloud->empty(); }
  void mesh(const MeshLayer& l) override { layers += l.mesh && !l.mesh->empty(); }
  void lines(const LineLayer& l) override { layers += !l.loop.empty(); }
};

TEST(Pipeline, EveryStageHasADisplayAndAReportSection) {
  SynthOptions o;
  o.layout = "pillars";
  auto r = run_synthetic(o);
  const Pipeline& p = *r.pipeline;
  nlohmann::json report = nlohmann::json::object();
  for (const StageDef& s : Pipeline::stages()) {
    ASSERT_TRUE(s.display) << s.id;
    ASSERT_TRUE(s.report) << s.id;
    EXPECT_GT(s.about.size(), 20u) << s.id << " says nothing of what it does (editor tooltip)";
    CountingDisplay d;
    s.display(p, d);
    EXPECT_GE(d.layers, 1) << s.id << " shows nothing";
    const std::string before = report.dump();
    s.report(p, report);
    EXPECT_NE(report.dump(), before) << s.id << " reports nothing";
  }
  // The parameters each stage declares are its own.
  for (const StageDef& s : Pipeline::stages())
    for (const ParamDecl& d : s.params) EXPECT_EQ(d.stage(), s.id) << d.id;
}

TEST(Pipeline, InputsInvalidateFromTheFirstStageThatReadsThem) {
  EXPECT_EQ(Pipeline::first_reader(kReadsScan), 0);
  EXPECT_EQ(Pipeline::first_reader(kReadsExclusions), Pipeline::stage_index("layout"));
  EXPECT_EQ(Pipeline::first_reader(kReadsObjectHints), Pipeline::stage_index("objects"));
  EXPECT_EQ(Pipeline::first_reader(kReadsDecisions), Pipeline::stage_index("final"));
}

TEST(Pipeline, AStageWritesOnlyItsOwnOutput) {
  Pipeline p;
  p.set_scan(synthetic_scan());
  p.run_until(Pipeline::stage_index("walls"));
  const FloorOut* floor = &p.get<FloorOut>();
  const size_t floor_inliers = floor->floor->inliers.size();
  p.set_param("walls.distance", 0.04);
  p.run_until(Pipeline::stage_index("walls"));
  EXPECT_EQ(&p.get<FloorOut>(), floor);  // the floor's output is the same object, untouched
  EXPECT_EQ(p.get<FloorOut>().floor->inliers.size(), floor_inliers);
  // A stale stage's output is not handed out.
  p.set_param("floor.distance", 0.04);
  EXPECT_EQ(p.find<FloorOut>(), nullptr);
  EXPECT_EQ(p.find<WallsOut>(), nullptr);
  EXPECT_THROW(p.get<WallsOut>(), Error);
  EXPECT_NE(p.find<DownsampleOut>(), nullptr);
}

TEST(Pipeline, ParameterChangeRecomputesThatStageAndLaterOnly) {
  Pipeline p;
  p.set_scan(synthetic_scan());
  p.run_all();
  const int n = int(Pipeline::stages().size());
  EXPECT_EQ(p.valid_count(), n);
  const size_t samples = p.get<SampleOut>().cloud.size();
  const void* mesh_before = p.get<CleanOut>().mesh.vertices.data();

  p.set_param("walls.distance", 0.035);
  EXPECT_EQ(p.valid_count(), Pipeline::stage_index("walls"));
  p.set_param("walls.distance", 0.035);  // same value: nothing more to redo
  EXPECT_EQ(p.valid_count(), Pipeline::stage_index("walls"));
  p.run_all();
  EXPECT_EQ(p.valid_count(), n);
  EXPECT_EQ(p.get<CleanOut>().mesh.vertices.data(), mesh_before);  // clean's output untouched
  EXPECT_EQ(p.get<SampleOut>().cloud.size(), samples);

  p.set_param("downsample.voxel", 0.05);
  EXPECT_EQ(p.valid_count(), Pipeline::stage_index("downsample"));
  p.set_param("clean.weld", 0.001);
  EXPECT_EQ(p.valid_count(), Pipeline::stage_index("clean"));
  p.run_until(Pipeline::stage_index("sample"));
  EXPECT_EQ(p.valid_count(), Pipeline::stage_index("sample") + 1);
}

// In a single pass (holorecon run) clean takes the import's mesh and cleans
// it where it lies: the same results as a pipeline that keeps the import's
// output for a re-run; the import keeps what later stages and the report
// read of it (counts, group names, offset, the content's seed); a change
// before clean reads the file again. A scan handed over in memory stays.
TEST(Pipeline, ASinglePassHandsTheImportsMeshToCleanWithTheSameResults) {
  TempDir dir;
  const std::string path = dir.write("room.obj", obj_text(synthetic_scan(2, "office").mesh, ""));
  Pipeline keep, single;
  keep.set_scan_path(path);
  single.set_scan_path(path);
  single.set_single_pass(true);
  const int walls = Pipeline::stage_index("walls");
  keep.run_until(walls);
  single.run_until(walls);
  const ImportOut &kept = keep.get<ImportOut>(), &handed = single.get<ImportOut>();
  EXPECT_FALSE(kept.handed_on());
  ASSERT_TRUE(handed.handed_on());
  EXPECT_FALSE(kept.scan().mesh.empty());
  EXPECT_TRUE(handed.scan().mesh.empty());
  EXPECT_FALSE(handed.scan().is_point_cloud());
  EXPECT_EQ(handed.triangles, kept.scan().mesh.triangle_count());
  EXPECT_EQ(handed.vertices, kept.scan().mesh.vertex_count());
  EXPECT_EQ(handed.scan().mesh.group_names, kept.scan().mesh.group_names);
  EXPECT_EQ(handed.scan().format, "obj");
  EXPECT_EQ(handed.content_seed(), kept.content_seed());
  const Mesh &a = keep.get<CleanOut>().mesh, &b = single.get<CleanOut>().mesh;
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.triangle_source, b.triangle_source);
  auto results = [](const Pipeline& p) {
    nlohmann::json j = nlohmann::json::parse(report_json(p));
    return nlohmann::json{j["input"], j["clean"], j["walls"], j["floor"]};
  };
  EXPECT_EQ(results(single), results(keep));

  keep.set_param("clean.weld", 0.002);
  single.set_param("clean.weld", 0.002);
  EXPECT_EQ(keep.valid_count(), Pipeline::stage_index("clean"));
  EXPECT_EQ(single.valid_count(), 0);  // the mesh is clean's now: read it again
  keep.run_until(walls);
  single.run_until(walls);
  EXPECT_EQ(results(single), results(keep));

  Pipeline memory;
  memory.set_scan(synthetic_scan(2, "office"));
  memory.set_single_pass(true);
  memory.run_until(Pipeline::stage_index("clean"));
  EXPECT_FALSE(memory.get<ImportOut>().handed_on());
  EXPECT_FALSE(memory.get<ImportOut>().scan().mesh.empty());
}

TEST(Pipeline, ProgressTimingsAndCancellation) {
  Pipeline p;
  p.set_scan(synthetic_scan());
  std::vector<int> seen;
  p.run_until(Pipeline::stage_index("downsample"), [&](int stage, double f) {
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
    if (seen.empty() || seen.back() != stage) seen.push_back(stage);
  });
  EXPECT_EQ(seen, (std::vector<int>{0, 1, 2, 3, 4}));
  for (int i = 1; i <= 4; ++i) EXPECT_GT(p.time_ms(i), 0.0);

  std::atomic<bool> cancel{false};
  int calls = 0;
  EXPECT_THROW(p.run_until(
                   Pipeline::stage_index("walls"),
                   [&](int, double) {
                     if (++calls == 3) cancel = true;
                   },
                   &cancel),
               Cancelled);
  // What was done before the cancel is kept, and the run can be resumed.
  EXPECT_GE(p.valid_count(), Pipeline::stage_index("downsample") + 1);
  EXPECT_LT(p.valid_count(), int(Pipeline::stages().size()));
  cancel = false;
  p.run_all();
  EXPECT_TRUE(p.get<FloorOut>().floor.has_value());
}

// A long wall search (20000 RANSAC iterations per plane, seconds) stops at the
// next chunk of iterations once cancelled, and reports progress on the way.
TEST(Pipeline, ALongWallSearchIsCancelledInsideTheStage) {
  for (const char* method : {"pcl", "cgal"}) {
    Pipeline p;
    p.set_scan(synthetic_scan());
    p.set_param("walls.method", method);
    p.set_param("walls.iterations", 20000.0);
    p.run_until(Pipeline::stage_index("floor"));
    const int walls = Pipeline::stage_index("walls");
    std::atomic<bool> cancel{false};
    std::vector<double> progress;
    EXPECT_THROW(p.run_until(
                     walls,
                     [&](int stage, double f) {
                       if (stage != walls) return;
                       progress.push_back(f);
                       if (f > 0) cancel = true;  // the first report from inside the search
                     },
                     &cancel),
                 Cancelled)
        << method;
    EXPECT_FALSE(p.done(walls)) << method;
    // Cancelled at the next check after the first report inside the search:
    // for PCL's loop, within the first plane's search (of max_planes).
    ASSERT_FALSE(progress.empty()) << method;
    EXPECT_GT(progress.back(), 0.0) << method;
    const double planes = p.params().get("walls.max_planes");
    EXPECT_LT(progress.back(), std::string(method) == "pcl" ? 0.7 / planes : 0.7) << method;
  }
}

TEST(Pipeline, SegmentIdsAreStableAcrossIdenticalRuns) {
  auto ids = [](Pipeline& p) {
    std::vector<std::string> out;
    for (const auto& w : p.get<WallsOut>().walls)
      out.push_back(w.id + ":" + std::to_string(w.inliers.size()));
    return out;
  };
  Pipeline a, b;
  a.set_scan(synthetic_scan(2, "l-shape"));
  b.set_scan(synthetic_scan(2, "l-shape"));
  a.run_all();
  b.run_all();
  EXPECT_EQ(ids(a), ids(b));
  EXPECT_EQ(report_json(a).substr(0, 2000), report_json(b).substr(0, 2000));
  // Re-running after an unrelated change gives the same walls.
  a.set_param("walls.max_planes", 41);
  a.run_all();
  EXPECT_EQ(ids(a), ids(b));
}

// CGAL's Efficient RANSAC draws from a per-thread generator seeded from the
// clock unless the stage seeds it: two runs in one thread (the second one
// drawing on where the first left off) must find the same walls, point for
// point, and their reports must agree.
TEST(Pipeline, CgalWallsAreTheSameRunAfterRun) {
  auto walls = [](const Pipeline& p) {
    std::vector<std::string> out;
    for (const auto& w : p.get<WallsOut>().walls) {
      std::vector<uint32_t> in = w.inliers;
      std::sort(in.begin(), in.end());
      size_t h = in.size();
      for (uint32_t k : in) h = h * 1000003u + k;
      out.push_back(w.id + ":" + std::to_string(in.size()) + ":" + std::to_string(h));
    }
    return out;
  };
  std::vector<std::string> first;
  std::string first_report;
  for (int run = 0; run < 3; ++run) {
    Pipeline p;
    p.set_scan(synthetic_scan(4, "l-shape"));
    p.set_param("walls.method", "cgal");
    p.run_until(Pipeline::stage_index("layout"));
    ASSERT_FALSE(p.get<WallsOut>().walls.empty());
    nlohmann::json j = nlohmann::json::parse(report_json(p));
    j.erase("timings_ms");
    if (run == 0) {
      first = walls(p);
      first_report = j.dump();
      continue;
    }
    EXPECT_EQ(walls(p), first) << "run " << run;
    EXPECT_EQ(j.dump(), first_report) << "run " << run;
  }
}

TEST(Pipeline, ExcludedSegmentsAreMarked) {
  Pipeline p;
  p.set_scan(synthetic_scan());
  p.set_excluded({"wall-2", "ceiling"});
  p.run_all();
  const auto r = nlohmann::json::parse(report_json(p));
  // The excluded wall keeps its id and is marked; the others are not.
  bool found = false;
  for (const auto& w : r.at("walls")) {
    if (w.at("id") == "wall-2") {
      found = true;
      EXPECT_TRUE(w.value("excluded", false));
    } else {
      EXPECT_FALSE(w.value("excluded", false)) << w.at("id");
    }
  }
  EXPECT_TRUE(found);
  EXPECT_TRUE(r.at("ceiling").value("excluded", false));
  // The shell leaves the excluded wall out and closes the room without the ceiling plane.
  for (const auto& e : r.at("shell").at("outline")) EXPECT_NE(e.at("label"), "wall-2");
  EXPECT_EQ(r.at("shell").at("ceiling_from"), "scan top");
}

TEST(Pipeline, EmptyOrTinyScansFailInANamedStage) {
  Pipeline p;
  Scan s;
  s.format = "obj";
  s.mesh.vertices = {{0, 0, 0}, {0.01f, 0, 0}, {0, 0, 0.01f}};
  s.mesh.triangles = {{0, 1, 2}};
  s.mesh.triangle_group = {0};
  s.mesh.group_names = {"g"};
  p.set_scan(s);
  try {
    p.run_all();
    FAIL() << "a 1 cm triangle gave a room";
  } catch (const StageError& e) {
    EXPECT_FALSE(e.stage().empty());
    EXPECT_NE(std::string(e.what()).find("stage '"), std::string::npos);
  }
  EXPECT_GE(p.valid_count(), 1);  // import's output is kept
}

// A small office as HoloLens scans show it: 2.8 m2 of floor seen between the
// furniture, 9 m2 of ceiling, a 1.2 m2 desk top, walls. The floor is the
// plane below the head with the room above it, whatever the areas.
Mesh horizontal_patch(double x0, double z0, double x1, double z1, double y, bool up) {
  Mesh m;
  const double step = 0.05;
  const int nx = int((x1 - x0) / step), nz = int((z1 - z0) / step);
  for (int j = 0; j <= nz; ++j)
    for (int i = 0; i <= nx; ++i)
      m.vertices.emplace_back(float(x0 + i * step), float(y), float(z0 + j * step));
  for (int j = 0; j < nz; ++j)
    for (int i = 0; i < nx; ++i) {
      const uint32_t a = uint32_t(j * (nx + 1) + i), b = a + 1, c = a + uint32_t(nx) + 1, d = c + 1;
      m.triangles.push_back(up ? Tri{a, c, b} : Tri{a, b, c});
      m.triangles.push_back(up ? Tri{b, c, d} : Tri{b, d, c});
    }
  m.group_names = {"patch"};
  m.triangle_group.assign(m.triangles.size(), 0);
  return m;
}

TEST(Floor, ABarelySeenFloorIsStillTheFloor) {
  Mesh m;
  for (const Mesh& part : {horizontal_patch(0, 0, 1.5, 1.9, -1.6, true),        // floor, 2.85 m2
                           horizontal_patch(-0.5, -0.5, 2.5, 2.5, 1.0, false),  // ceiling, 9 m2
                           horizontal_patch(1.6, 0, 2.4, 1.5, -0.85, true)})    // desk top
    append_mesh(m, part);
  Scan s;
  s.format = "obj";  // a HoloLens export: the scan starts at the wearer's head
  s.mesh = m;
  Pipeline p;
  p.set_scan(s);
  p.run_until(Pipeline::stage_index("floor"));
  const FloorOut& fl = p.get<FloorOut>();
  ASSERT_TRUE(fl.floor && fl.ceiling);
  EXPECT_NEAR(fl.floor->level(), -1.6, 0.02);
  EXPECT_NEAR(fl.ceiling->level(), 1.0, 0.02);
  ASSERT_EQ(fl.candidates.size(), 3u);
  EXPECT_NE(fl.candidates[1].why.find("furniture"), std::string::npos) << fl.candidates[1].why;
  // Choosing another candidate by its height: the desk top becomes the floor.
  p.set_param("floor.floor_at", -0.85);
  p.run_until(Pipeline::stage_index("floor"));
  EXPECT_NEAR(p.get<FloorOut>().floor->level(), -0.85, 0.02);
  EXPECT_NE(p.get<FloorOut>().candidates[1].why.find("user"), std::string::npos);
  p.set_param("floor.floor_at", std::string("auto"));
  p.run_until(Pipeline::stage_index("floor"));
  EXPECT_NEAR(p.get<FloorOut>().floor->level(), -1.6, 0.02);
}

TEST(Pipeline, NoFloorIsReportedNotFatal) {
  // A single vertical wall: no horizontal plane at all.
  Pipeline p;
  Scan s;
  s.format = "obj";
  s.mesh.group_names = {"wall"};
  const int n = 40;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) s.mesh.vertices.emplace_back(i * 0.1f, j * 0.07f, 0.0f);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const uint32_t a = uint32_t(j * (n + 1) + i);
      s.mesh.triangles.push_back({a, a + 1, a + uint32_t(n) + 2});
      s.mesh.triangles.push_back({a, a + uint32_t(n) + 2, a + uint32_t(n) + 1});
      s.mesh.triangle_group.insert(s.mesh.triangle_group.end(), 2, 0);
    }
  p.set_scan(s);
  p.run_until(Pipeline::stage_index("walls"));  // no floor is not an error yet...
  EXPECT_FALSE(p.get<FloorOut>().floor.has_value());
  try {  // ...but the room has no outline without one
    p.run_all();
    FAIL();
  } catch (const StageError& e) {
    EXPECT_EQ(e.stage(), "layout");
    EXPECT_NE(std::string(e.what()).find("no floor"), std::string::npos);
  }
  const std::string r = report_json(p);
  EXPECT_NE(r.find("\"floor\": null"), std::string::npos);
  EXPECT_NE(r.find("no floor found"), std::string::npos);
}

}  // namespace
}  // namespace holo::testing
