// What holorecon writes can hurt no one: outputs stay in the output folder or
// at the export path named, never through a planted link, never over an
// input or a user's file; what a file from elsewhere gives cannot crash or
// hang it. Each test plants the danger and checks the victim is untouched.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "editor/edit_journal.h"
#include "error.h"
#include "io/append_file.h"
#include "io/atomic_file.h"
#include "io/output_guard.h"
#include "io/read_file.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

namespace fs = std::filesystem;

struct Room {
  TempDir t;
  std::string scan = t.path("room.obj");
  Room() { EXPECT_EQ(run_holorecon("synth --seed 2 --out " + scan).status, 0); }
};

// A link planted as the folder's lock (dangling: it would create its
// target) is refused, and nothing is made where it points.
TEST(OutputSafety, APlantedLockLinkIsNotFollowed) {
  Room r;
  fs::create_directories(r.t.path("o"));
  const std::string victim = r.t.path("victim.txt");
  fs::create_symlink(victim, r.t.path("o/.holorecon.lock"));
  const CommandResult c = run_holorecon("run " + r.scan + " --out " + r.t.path("o") + " -q");
  EXPECT_EQ(c.status, 5) << c.output;
  EXPECT_NE(c.output.find("is a link"), std::string::npos) << c.output;
  EXPECT_FALSE(fs::exists(victim));
}

// Temporary files are made new: a file or link already under the name a
// write would use is never written through (the run's names carry a random
// part, so a planted name is tried and passed over).
TEST(OutputSafety, WritesNeverGoThroughALinkUnderATemporaryName) {
  TempDir t;
  const std::string victim = t.write("victim.txt", "mine");
  // Every name the next write could pick cannot be planted; the old,
  // predictable name can, and is no longer used.
  fs::create_symlink(victim, t.path(".report.json.tmp-" + std::to_string(::getpid())));
  write_file_atomic(t.path("report.json"), "{}");
  EXPECT_EQ(read_file_bytes(victim), "mine");
  EXPECT_EQ(read_file_bytes(t.path("report.json")), "{}");
  // A link standing at the target itself is replaced, not written through.
  fs::create_symlink(victim, t.path("final.obj"));
  write_file_atomic(t.path("final.obj"), "o");
  EXPECT_EQ(read_file_bytes(victim), "mine");
  EXPECT_FALSE(fs::is_symlink(t.path("final.obj")));
}

// The editor's journal of outline edits (beside the autosave) is made new
// and renamed into place, then appended to only as the regular file it is:
// a link planted under its name is replaced, never written through, and a
// link put there after it was opened is refused at the next open.
TEST(OutputSafety, TheEditJournalWritesThroughNoPlantedLink) {
  TempDir t;
  const std::string victim = t.write("victim.txt", "mine");
  const std::string journal = t.path("room.holorecon.json.autosave.edits");
  fs::create_symlink(victim, journal);
  panels::EditList edits;
  LayoutEdit e;
  e.op = LayoutEdit::Op::kMoveWall;
  edits.push_back(e);
  panels::EditJournal j;
  j.sync(journal, edits);
  edits.push_back(e);
  j.sync(journal, edits);  // an append
  EXPECT_EQ(read_file_bytes(victim), "mine");
  EXPECT_FALSE(fs::is_symlink(journal));
  EXPECT_EQ(panels::read_edit_journal(journal, 2).size(), 2u);
  fs::remove(journal);
  fs::create_symlink(victim, journal);
  AppendFile f;
  EXPECT_THROW(f.open(journal), Error);
  EXPECT_EQ(read_file_bytes(victim), "mine");
}

// The start-up sweep removes only what holorecon left: its own temporaries
// of dead processes; a user's look-alike and links under our names stay.
TEST(OutputSafety, TheSweepRemovesOnlyHoloreconsOwnLeftovers) {
  Room r;
  fs::create_directories(r.t.path("o"));
  const CommandResult first =
      run_holorecon("run " + r.scan + " --out " + r.t.path("o") + " --until floor -q");
  ASSERT_EQ(first.status, 0) << first.output;
  const std::string ours = r.t.write("o/.report.json.holorecon-tmp-999999999-1f2e", "half");
  const std::string users = r.t.write("o/.draft.tmp-999999", "a user's draft");
  const std::string victim = r.t.write("victim.txt", "mine");
  const std::string link = r.t.path("o/.x.holorecon-tmp-999999998-ab");
  fs::create_symlink(victim, link);
  const CommandResult c =
      run_holorecon("run " + r.scan + " --out " + r.t.path("o") + " --until floor -q");
  ASSERT_EQ(c.status, 0) << c.output;
  EXPECT_FALSE(fs::exists(ours));
  EXPECT_EQ(read_file_bytes(users), "a user's draft");
  EXPECT_EQ(read_file_bytes(victim), "mine");
  EXPECT_TRUE(fs::is_symlink(link));
}

// A temporary an export killed mid-write left beside its target (outside any
// output folder) is removed by the next write of that file.
TEST(OutputSafety, AnExportsLeftoverTemporaryGoesWithTheNextExport) {
  TempDir t;
  const std::string stale = t.write(".plan.svg.holorecon-tmp-999999999-77", "half");
  write_file_atomic(t.path("plan.svg"), "<svg/>");
  EXPECT_FALSE(fs::exists(stale));
}

TEST(OutputSafety, AnExportOntoAnInputIsRefusedAndTheInputKept) {
  Room r;
  const std::string before = read_file_bytes(r.scan);
  const CommandResult c =
      run_holorecon("run " + r.scan + " --out " + r.t.path("o") + " --export " + r.scan + " -q");
  EXPECT_EQ(c.status, 5) << c.output;
  EXPECT_NE(c.output.find("is an input of this run"), std::string::npos) << c.output;
  EXPECT_EQ(read_file_bytes(r.scan), before);
  // The same file by another name.
  fs::create_symlink(r.scan, r.t.path("alias.obj"));
  EXPECT_EQ(run_holorecon("run " + r.scan + " --out " + r.t.path("o") + " --export " +
                          r.t.path("alias.obj") + " -q")
                .status,
            5);
  EXPECT_EQ(read_file_bytes(r.scan), before);
}

// A scan named final.obj in the folder given as --out: its outputs would
// replace it. Refused before any work, the scan as it was.
TEST(OutputSafety, AFolderHoldingTheScanIsRefused) {
  TempDir t;
  fs::create_directories(t.path("o"));
  const std::string scan = t.path("o/final.obj");
  ASSERT_EQ(run_holorecon("synth --seed 2 --out " + scan).status, 0);
  const std::string before = read_file_bytes(scan);
  const CommandResult c = run_holorecon("run " + scan + " --out " + t.path("o") + " -q --force");
  EXPECT_EQ(c.status, 5) << c.output;
  EXPECT_NE(c.output.find("holds the input"), std::string::npos) << c.output;
  EXPECT_EQ(read_file_bytes(scan), before);
}

TEST(OutputSafety, TheRootAndHomeFoldersAreRefused) {
  Room r;
  const CommandResult root = run_holorecon("run " + r.scan + " --out / -q --force");
  EXPECT_EQ(root.status, 5) << root.output;
  EXPECT_NE(root.output.find("root folder"), std::string::npos) << root.output;
  fs::create_directories(r.t.path("home"));
  const CommandResult home =
      run_holorecon("run " + r.scan + " --out " + r.t.path("home") + " -q --force",
                    "HOME=" + r.t.path("home") + " ");
  EXPECT_EQ(home.status, 5) << home.output;
  EXPECT_NE(home.output.find("home folder"), std::string::npos) << home.output;
}

// A folder with a user's files is refused, naming them, and left as it was;
// --force writes among them; an earlier run's folder is written again and
// the run says what it replaced.
TEST(OutputSafety, AFolderOfSomeoneElsesFilesIsRefusedUnlessForced) {
  Room r;
  fs::create_directories(r.t.path("o"));
  const std::string mine = r.t.write("o/notes.txt", "mine");
  const CommandResult c = run_holorecon("run " + r.scan + " --out " + r.t.path("o") + " -q");
  EXPECT_EQ(c.status, 5) << c.output;
  EXPECT_NE(c.output.find("notes.txt"), std::string::npos) << c.output;
  EXPECT_NE(c.output.find("--force"), std::string::npos) << c.output;
  EXPECT_FALSE(fs::exists(r.t.path("o/report.json")));
  const CommandResult forced =
      run_holorecon("run " + r.scan + " --out " + r.t.path("o") + " --until floor -q --force");
  EXPECT_EQ(forced.status, 0) << forced.output;
  EXPECT_EQ(read_file_bytes(mine), "mine");
  const CommandResult again =
      run_holorecon("run " + r.scan + " --out " + r.t.path("o") + " --until floor");
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("replaced   "), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("report.json"), std::string::npos) << again.output;
}

// An export path with an unknown extension is a bad command line, found
// before the run (no folder made, no work done).
TEST(OutputSafety, ABadExportExtensionIsRefusedBeforeTheRun) {
  Room r;
  const CommandResult c = run_holorecon("run " + r.scan + " --out " + r.t.path("o") + " --export " +
                                        r.t.path("m.foo") + " -q");
  EXPECT_EQ(c.status, 1) << c.output;
  EXPECT_NE(c.output.find("unknown export format"), std::string::npos) << c.output;
  EXPECT_FALSE(fs::exists(r.t.path("o")));
}

// A FIFO as the scan (or as a file a session names) would block the open
// forever: refused at once.
TEST(OutputSafety, AFifoGivenAsTheScanIsRefusedAtOnce) {
  TempDir t;
  const std::string fifo = t.path("scan.obj");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // `timeout`: a run that waits on the FIFO (as it did) ends with 124, not a
  // hung test; the refusal itself takes milliseconds (not timed here).
  const CommandResult c =
      run_holorecon("run " + fifo + " --out " + t.path("o") + " -q", "timeout 60 ");
  EXPECT_EQ(c.status, 2) << c.output;
  EXPECT_NE(c.output.find("not a regular file"), std::string::npos) << c.output;
}

// Nesting 100 000 deep in each JSON file a run reads: a clear error (exit
// status 2), not a stack overflow.
TEST(OutputSafety, DeeplyNestedJsonIsRefusedInEveryReader) {
  Room r;
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const std::string deep_objects = [] {
    std::string s;
    for (int i = 0; i < 100000; ++i) s += "{\"a\":";
    s += "1";
    return s + std::string(100000, '}');
  }();
  for (const char* flag : {"--params", "--decisions", "--layout"})
    for (const std::string& body : {deep, deep_objects}) {
      const std::string f = r.t.write("deep.json", "{\"layout_edits\": " + body + "}");
      const CommandResult c =
          run_holorecon("run " + r.scan + " --out " + r.t.path("o") + " " + flag + " " + f + " -q");
      EXPECT_EQ(c.status, 2) << flag << ": " << c.output;
      EXPECT_NE(c.output.find("nested deeper than"), std::string::npos) << flag << c.output;
    }
}

// A parameter value out of range in a params file is a bad parameter value
// (exit status 1), as with --set; a file that is not JSON is bad input (2).
TEST(OutputSafety, ExitStatusesOfParamsFilesAsDocumented) {
  Room r;
  const std::string range = r.t.write("range.json", R"({"params": {"walls.distance": 99}})");
  EXPECT_EQ(
      run_holorecon("run " + r.scan + " --out " + r.t.path("o") + " --params " + range + " -q")
          .status,
      1);
  const std::string broken = r.t.write("broken.json", "{\"params\": {");
  EXPECT_EQ(
      run_holorecon("run " + r.scan + " --out " + r.t.path("o") + " --params " + broken + " -q")
          .status,
      2);
}

// Layout edits from a file of elsewhere whose points or lengths lie far
// beyond the scan (1e239 crashed the DXF export; 1e308 gave an infinite room
// and NaN in every model): a clear error naming the edit, exit status 2.
TEST(OutputSafety, EditsFarBeyondTheScanAreRefused) {
  Room r;
  for (const char* v : {"1e239", "1e308", "1e30"}) {
    const std::string f = r.t.write(
        "e.json", std::string(R"({"layout_edits": [{"op": "move_corner", "at": [0, 0], "to": [)") +
                      v + ", 0]}]}");
    const CommandResult c =
        run_holorecon("run " + r.scan + " --out " + r.t.path("o") + " --layout " + f +
                      " --export " + r.t.path("p.dxf") + " -q");
    EXPECT_EQ(c.status, 2) << v << ": " << c.output;
    EXPECT_NE(c.output.find("layout edit 1 (move_corner): a point lies more than"),
              std::string::npos)
        << c.output;
    EXPECT_FALSE(fs::exists(r.t.path("p.dxf")));
  }
  const std::string wall =
      r.t.write("w.json", R"({"layout_edits": [{"op": "move_wall", "at": [0, 0], "by": 1e300}]})");
  const CommandResult c =
      run_holorecon("run " + r.scan + " --out " + r.t.path("o") + " --layout " + wall + " -q");
  EXPECT_EQ(c.status, 2) << c.output;
  EXPECT_NE(c.output.find("'by' must be within"), std::string::npos) << c.output;
}

// A decided object's centre or box from a decisions file (or a session)
// far beyond the scan is refused naming the object, as layout edits are.
TEST(OutputSafety, DecisionsFarBeyondTheScanAreRefused) {
  Room r;
  for (const char* v : {"1e308", "1e30", "5000"}) {
    const std::string f = r.t.write(
        "d.json",
        std::string(R"({"objects": [{"id": "object-1", "decision": "keep", "centroid": [)") + v +
            R"(, 0, 0], "bbox_min": [0, 0, 0], "bbox_max": [1, 1, 1]}]})");
    const CommandResult c = run_holorecon("run " + r.scan + " --out " + r.t.path("o") +
                                          " --decisions " + f + " -q --force");
    EXPECT_EQ(c.status, 2) << v << ": " << c.output;
    EXPECT_NE(c.output.find("object decision 'object-1': its centre or box lies more than"),
              std::string::npos)
        << c.output;
  }
}

// A link planted where the DXF writer (which opens by name) would put its
// temporary file is never written through.
TEST(OutputSafety, TheDxfExportWritesThroughNoPlantedLink) {
  Room r;
  const std::string victim = r.t.write("victim.txt", "mine");
  fs::create_symlink(victim, r.t.path("p.dxf.partial"));
  const CommandResult c = run_holorecon("run " + r.scan + " --out " + r.t.path("o") + " --export " +
                                        r.t.path("p.dxf") + " -q");
  EXPECT_EQ(c.status, 0) << c.output;
  EXPECT_EQ(read_file_bytes(victim), "mine");
  EXPECT_GT(fs::file_size(r.t.path("p.dxf")), 1000u);
  for (const auto& e : fs::directory_iterator(r.t.path("")))
    EXPECT_EQ(e.path().filename().string().find("holorecon-tmp"), std::string::npos)
        << e.path() << " left behind";
}

// A script replaces no existing file unless its line ends in --overwrite,
// and writes nowhere but its own folder and the editor's working folder: a
// script from someone else cannot turn ~/.bashrc into panel JSON.
TEST(OutputSafety, ScriptsReplaceNothingUnaskedAndWriteOnlyWhereTheyLie) {
  Room r;
  TempDir elsewhere;
  const std::string bashrc = elsewhere.write(".bashrc", "alias ll='ls -l'\n");
  const std::string mine = r.t.write("shot.png", "a user's picture");
  auto script = [&](const std::string& line) {
    const std::string f = r.t.write("s.txt", "wait\n" + line + "\n");
    return run_holorecon(r.scan + " --offscreen --size 320x240 --script " + f);
  };
  const CommandResult out = script("panel-rects " + bashrc + " --overwrite");
  EXPECT_NE(out.status, 0) << out.output;
  EXPECT_NE(out.output.find("a script writes only inside its own folder"), std::string::npos)
      << out.output;
  EXPECT_EQ(read_file_bytes(bashrc), "alias ll='ls -l'\n");
  const CommandResult over = script("screenshot " + mine);
  EXPECT_NE(over.status, 0) << over.output;
  EXPECT_NE(over.output.find("exists: end the line with --overwrite"), std::string::npos)
      << over.output;
  EXPECT_EQ(read_file_bytes(mine), "a user's picture");
  const CommandResult asked = script("screenshot " + mine + " --overwrite");
  EXPECT_EQ(asked.status, 0) << asked.output;
  EXPECT_NE(read_file_bytes(mine), "a user's picture");
  // What the script wrote itself it may write again.
  const CommandResult twice =
      script("export " + r.t.path("m.glb") + "\nexport " + r.t.path("m.glb"));
  EXPECT_EQ(twice.status, 0) << twice.output;
}

// The peak memory (MB) of holorecon run with `args` (exec'd directly: wait4
// gives its own maximum resident set); its exit status into `status`.
double peak_mb(const std::vector<std::string>& args, int& status) {
  std::vector<char*> argv{const_cast<char*>(HOLORECON_BINARY)};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execv(HOLORECON_BINARY, argv.data());
    _exit(127);
  }
  int st = 0;
  rusage ru{};
  if (pid < 0 || wait4(pid, &st, 0, &ru) != pid) return -1;
  status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return double(ru.ru_maxrss) / 1024;
}

// Memory follows the triangles, not the extent: the same room a thousand
// times larger (a file in millimetres) takes the memory the room in metres
// takes, within 20 % (it took 2.6 GB against 28 MB).
TEST(OutputSafety, TheSameScanAThousandTimesLargerTakesTheSameMemory) {
  Room r;
  const std::string big =
      r.t.write("big.obj",
                moved_obj(read_file_bytes(r.scan), [](const Vec3d& p) { return Vec3d(1000 * p); }));
  int s1 = -1, s2 = -1;
  const double plain = peak_mb({"run", r.scan, "--out", r.t.path("o1"), "-q"}, s1);
  const double large = peak_mb({"run", big, "--out", r.t.path("o2"), "-q"}, s2);
  ASSERT_EQ(s1, 0);
  ASSERT_EQ(s2, 0);
  EXPECT_NEAR(large, plain, 0.2 * plain)
      << plain << " MB for the room, " << large << " MB for it x1000";
}

// Out of memory inside a stage: exit status 6 naming the stage (the README's
// table), the earlier stages' outputs kept. The address space is capped at
// 1 GB and the room, 30 times larger, sampled at the densest: 50 million
// points do not fit. (AddressSanitizer reserves terabytes of address space:
// no cap can be set under it.)
TEST(OutputSafety, OutOfMemoryInAStageExitsSixNamingTheStage) {
  // The binary is the sanitizer build's when scripts/sanitize.sh runs the tests (it sets
  // ASAN_OPTIONS); this file itself may be built without the flag.
  if (std::getenv("ASAN_OPTIONS")) GTEST_SKIP() << "no address-space cap under AddressSanitizer";
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "no address-space cap under AddressSanitizer";
#endif
  Room r;
  const std::string hall = r.t.write(
      "hall.obj", moved_obj(read_file_bytes(r.scan), [](const Vec3d& p) { return Vec3d(30 * p); }));
  const CommandResult c = run_holorecon(
      "run " + hall + " --out " + r.t.path("o") +
          " -q --set import.scale=1 --set sample.density=40000 --set sample.max_points=50000000",
      "ulimit -v 1000000; ");
  EXPECT_EQ(c.status, 6) << c.output;
  EXPECT_NE(c.output.find("stage 'sample': out of memory"), std::string::npos) << c.output;
  EXPECT_TRUE(fs::exists(r.t.path("o/report.json")));
}

}  // namespace
}  // namespace holo::testing
