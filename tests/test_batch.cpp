// holorecon batch: every scan of a folder in its own run, at most --jobs at
// once; a summary (failed first) in summary.json and summary.html; a second
// batch runs only what changed; --list and --task give the same under GNU
// parallel (scripts/batch-parallel.sh).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "io/read_file.h"
#include "synth/synth_room.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

namespace fs = std::filesystem;

// A folder as a technician leaves it: two rooms (one in a subfolder), a
// truncated scan, and an earlier run's output folder, whose clouds are no scans.
struct Scans {
  TempDir tmp;
  std::map<std::string, double> area;  // task name -> true floor area
  Scans() {
    fs::create_directories(tmp.path("scans/sub"));
    for (const auto& [layout, file] :
         {std::pair<std::string, std::string>{"rect", "rect.obj"}, {"office", "sub/office.obj"}}) {
      SynthOptions o;
      o.layout = layout;
      o.seed = 2;
      const SynthRoom r = synth_room(o);
      tmp.write("scans/" + file, mesh_to_obj(r.mesh));
      std::string name = file;
      if (const size_t slash = name.find('/'); slash != std::string::npos)
        name.replace(slash, 1, "__");
      area[name] = r.truth.floor_area;
    }
    tmp.write("scans/broken.obj", "v 0 0 0\nv 1 0\n");
    fs::create_directories(tmp.path("scans/old-run"));
    tmp.write("scans/old-run/report.json", "{}");
    tmp.write("scans/old-run/patches.ply", "ply\n");
  }
  int batch(const std::string& args, const std::string& log = "batch.log") const {
    const std::string cmd = "cd '" + tmp.path("") + "' && '" + HOLORECON_BINARY + "' batch " +
                            args + " >" + log + " 2>&1";
    return WEXITSTATUS(std::system(cmd.c_str()));
  }
  nlohmann::json summary(const std::string& out = "out") const {
    return nlohmann::json::parse(read_file_bytes(tmp.path(out + "/summary.json")));
  }
  std::string log(const std::string& name = "batch.log") const {
    return read_file_bytes(tmp.path(name));
  }
};

TEST(Batch, EveryScanRunsAndTheSummaryPutsTheFailedFirst) {
  const Scans s;
  ASSERT_EQ(s.batch("scans --list", "list.txt"), 0) << s.log("list.txt");
  EXPECT_EQ(s.log("list.txt"), "1\tscans/broken.obj\n2\tscans/rect.obj\n3\tscans/sub/office.obj\n");
  ASSERT_EQ(s.batch("scans --out out --jobs 2"), 0) << s.log();
  const nlohmann::json j = s.summary();
  ASSERT_EQ(j["tasks"].size(), 3u) << j.dump(1);
  EXPECT_EQ(j["counts"]["failed"], 1);
  EXPECT_EQ(j["tasks"][0]["name"], "broken.obj") << "the failed scan is not first";
  EXPECT_NE(j["tasks"][0]["error"].get<std::string>().find("line 2"), std::string::npos);
  for (const auto& t : j["tasks"]) {
    if (t["status"] == "failed") continue;
    const std::string name = t["name"];
    const double truth = s.area.at(name);
    EXPECT_NEAR(t["area_m2"].get<double>(), truth, 0.1 * truth) << name;
    EXPECT_GE(t["walls"].get<size_t>(), 4u) << name;
    EXPECT_TRUE(fs::exists(s.tmp.path("out/" + name + "/plan.svg"))) << name;
    EXPECT_TRUE(fs::exists(s.tmp.path("out/" + name + "/report.json"))) << name;
  }
  const std::string html = read_file_bytes(s.tmp.path("out/summary.html"));
  for (const char* part :
       {"broken.obj", "rect.obj", "sub__office.obj", "rect.obj/plan.svg", "1 failed", "line 2"})
    EXPECT_NE(html.find(part), std::string::npos) << part;
  EXPECT_LT(html.find("broken.obj"), html.find("rect.obj")) << "failed rows come first";
}

TEST(Batch, ASecondBatchRunsOnlyWhatChanged) {
  const Scans s;
  ASSERT_EQ(s.batch("scans --out out"), 0) << s.log();
  const auto stamp = [&](const std::string& name) {
    return fs::last_write_time(s.tmp.path("out/" + name + "/task.json"));
  };
  const auto rect = stamp("rect.obj"), office = stamp("sub__office.obj");
  ASSERT_EQ(s.batch("scans --out out"), 0) << s.log();
  EXPECT_NE(s.log().find("3 of 3 done (3 unchanged)"), std::string::npos) << s.log();
  EXPECT_EQ(stamp("rect.obj"), rect);
  // Another scan in rect.obj's place: it alone runs again.
  SynthOptions o;
  o.layout = "rect";
  o.seed = 5;
  s.tmp.write("scans/rect.obj", mesh_to_obj(synth_room(o).mesh));
  ASSERT_EQ(s.batch("scans --out out"), 0) << s.log();
  EXPECT_NE(stamp("rect.obj"), rect);
  EXPECT_EQ(stamp("sub__office.obj"), office);
  // Other settings: every scan again.
  ASSERT_EQ(s.batch("scans --out out --set walls.method=cgal"), 0) << s.log();
  EXPECT_NE(stamp("sub__office.obj"), office);
  EXPECT_EQ(s.summary()["tasks"].size(), 3u);
  EXPECT_EQ(s.batch("scans --out out --task 9"), 1) << "a task that is not there";
  EXPECT_EQ(s.batch("nowhere --out out2"), 2);
  EXPECT_NE(s.log().find("nowhere: no such folder or scan"), std::string::npos) << s.log();
}

// A link planted where a scan's folder goes is not written through.
TEST(Batch, ALinkInPlaceOfAScansFolderIsRefused) {
  const Scans s;
  fs::create_directories(s.tmp.path("out"));
  fs::create_directories(s.tmp.path("elsewhere"));
  fs::create_directory_symlink(s.tmp.path("elsewhere"), s.tmp.path("out/rect.obj"));
  EXPECT_EQ(s.batch("scans --out out"), 5) << s.log();
  EXPECT_NE(s.log().find("is a link"), std::string::npos) << s.log();
  EXPECT_TRUE(fs::is_empty(s.tmp.path("elsewhere")));
}

TEST(Batch, GnuParallelOverTheTasksGivesTheSameSummary) {
  if (std::system("command -v parallel >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "GNU parallel not installed";
  const Scans s;
  ASSERT_EQ(s.batch("scans --out own --jobs 2"), 0) << s.log();
  const std::string script = std::string(HOLORECON_SOURCE_DIR) + "/scripts/batch-parallel.sh";
  const std::string cmd = "cd '" + s.tmp.path("") + "' && HOLORECON='" + HOLORECON_BINARY + "' '" +
                          script + "' scans by-parallel -j 2 >parallel.log 2>&1";
  ASSERT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0) << s.log("parallel.log");
  const nlohmann::json a = s.summary("own"), b = s.summary("by-parallel");
  ASSERT_EQ(a["tasks"].size(), b["tasks"].size());
  EXPECT_EQ(a["counts"], b["counts"]);
  for (size_t k = 0; k < a["tasks"].size(); ++k) {
    const auto &x = a["tasks"][k], &y = b["tasks"][k];
    EXPECT_EQ(x["name"], y["name"]);
    EXPECT_EQ(x["status"], y["status"]);
    EXPECT_EQ(x.value("area_m2", 0.0), y.value("area_m2", 0.0)) << x["name"];
    EXPECT_EQ(x["scan_hash"], y["scan_hash"]);
  }
}

}  // namespace
}  // namespace holo::testing
