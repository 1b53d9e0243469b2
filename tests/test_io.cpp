// Atomic writes and the PLY writer.
#include <gtest/gtest.h>

#include <set>

#include <fstream>
#include <sstream>

#include "colours.h"
#include "error.h"
#include "import/import.h"
#include "io/atomic_file.h"
#include "io/ply_writer.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

size_t entries(const std::string& dir) {
  size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, ReplacesContentsAndLeavesNoTemporaryFile) {
  TempDir t;
  const std::string p = t.path("report.json");
  write_file_atomic(p, "first");
  write_file_atomic(p, "second");
  EXPECT_EQ(slurp(p), "second");
  EXPECT_EQ(entries(t.path("")), 1u);
}

TEST(AtomicFile, AFailedWriteKeepsWhatWasThere) {
  TempDir t;
  // The target is a non-empty folder: the final rename fails, the folder and
  // its contents survive, and the temporary file is removed.
  std::filesystem::create_directories(t.path("taken"));
  write_file_atomic(t.path("taken/keep.txt"), "precious");
  try {
    write_file_atomic(t.path("taken"), "new");
    FAIL() << "writing over a folder succeeded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(t.path("taken")), std::string::npos);
  }
  EXPECT_EQ(slurp(t.path("taken/keep.txt")), "precious");
  EXPECT_EQ(entries(t.path("")), 1u);
  EXPECT_THROW(write_file_atomic(t.path("no/such/dir/f.txt"), "x"), Error);
}

TEST(PlyWriter, PointsAndMeshesReadBack) {
  TempDir t;
  PointCloud pc;
  pc.push_back({1, 2, 3}, {0, 1, 0});
  pc.push_back({4, 5, 6}, {1, 0, 0});
  write_file_atomic(t.path("p.ply"), ply_points(pc, {id_colour("floor"), id_colour("wall-1")}));
  const Scan s = load_scan(t.path("p.ply"));
  ASSERT_EQ(s.points.size(), 2u);
  EXPECT_FLOAT_EQ(s.points.positions[1].z(), 6.0f);
  EXPECT_NE(id_colour("wall-1"), id_colour("wall-2"));
  EXPECT_EQ(id_colour("chair"), kNoSegmentColour);
  // Objects: twelve colours before one repeats, and the thirteenth is a new shade.
  std::set<Rgb> seen;
  for (int i = 1; i <= 12; ++i) seen.insert(id_colour("object-" + std::to_string(i)));
  EXPECT_EQ(seen.size(), 12u);
  EXPECT_NE(id_colour("object-13"), id_colour("object-1"));
}

}  // namespace
}  // namespace holo::testing
