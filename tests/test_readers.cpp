// The PLY and PCD readers against what PCL writes (the files users bring from
// PCL/Open3D pipelines), hand-made variants, and every input that once
// crashed holorecon (tests/data/bad_inputs).
#include <gtest/gtest.h>
#include <pcl/PolygonMesh.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include "error.h"
#include "import/import.h"
#include "import/lzf.h"
#include "io/json_file.h"
#include "testing/test_support.h"

using namespace holo;
using holo::testing::TempDir;

namespace {

// A cloud with colour and normals, so the readers must skip fields.
pcl::PointCloud<pcl::PointXYZRGBNormal> sample_cloud(size_t n) {
  pcl::PointCloud<pcl::PointXYZRGBNormal> c;
  for (size_t i = 0; i < n; ++i) {
    pcl::PointXYZRGBNormal p;
    p.x = 0.25f * float(i);
    p.y = -1.5f + 0.01f * float(i);
    p.z = 3.0f - 0.125f * float(i % 7);
    p.r = uint8_t(i);
    p.g = 7;
    p.b = 9;
    p.normal_x = 0;
    p.normal_y = 1;
    p.normal_z = 0;
    c.push_back(p);
  }
  return c;
}

void expect_same_points(const Scan& s, const pcl::PointCloud<pcl::PointXYZRGBNormal>& c) {
  ASSERT_TRUE(s.is_point_cloud());
  ASSERT_EQ(s.points.size(), c.size());
  for (size_t i = 0; i < c.size(); ++i) {
    EXPECT_FLOAT_EQ(s.points.positions[i].x(), c[i].x) << i;
    EXPECT_FLOAT_EQ(s.points.positions[i].y(), c[i].y) << i;
    EXPECT_FLOAT_EQ(s.points.positions[i].z(), c[i].z) << i;
  }
}

// The error a bad file must give: an InputError naming the file, with every
// fragment in its message. Anything else (another exception, no error) fails.
void expect_input_error(const std::string& path, const std::vector<std::string>& fragments) {
  try {
    load_scan(path);
    ADD_FAILURE() << path << " loaded without an error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    for (const auto& f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << msg;
  }
}

}  // namespace

TEST(PcdReader, ReadsWhatPclWritesInEveryEncoding) {
  TempDir t;
  const auto cloud = sample_cloud(1000);
  const std::string ascii = t.path("a.pcd"), binary = t.path("b.pcd"), packed = t.path("c.pcd");
  ASSERT_EQ(pcl::io::savePCDFileASCII(ascii, cloud), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinary(binary, cloud), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(packed, cloud), 0);
  for (const auto& f : {ascii, binary, packed}) {
    SCOPED_TRACE(f);
    expect_same_points(load_scan(f), cloud);
  }
}

TEST(PcdReader, OrganisedCloudsDropTheirNaNs) {
  TempDir t;
  pcl::PointCloud<pcl::PointXYZ> c(4, 3);  // organised: 4 x 3
  for (size_t i = 0; i < c.size(); ++i) c[i] = pcl::PointXYZ(float(i), 1, 2);
  c[5].x = c[5].y = c[5].z = std::numeric_limits<float>::quiet_NaN();
  c.is_dense = false;
  for (bool compressed : {false, true}) {
    const std::string f = t.path(compressed ? "c.pcd" : "b.pcd");
    ASSERT_EQ(
        compressed ? pcl::io::savePCDFileBinaryCompressed(f, c) : pcl::io::savePCDFileBinary(f, c),
        0);
    const Scan s = load_scan(f);
    EXPECT_EQ(s.points.size(), 11u);
    EXPECT_EQ(s.dropped_nonfinite_points, 1u);
    EXPECT_FLOAT_EQ(s.points.positions[5].x(), 6.0f);
  }
}

TEST(PlyReader, ReadsWhatPclWritesCloudsAndMeshes) {
  TempDir t;
  const auto cloud = sample_cloud(500);
  ASSERT_EQ(pcl::io::savePLYFileASCII(t.path("a.ply"), cloud), 0);
  ASSERT_EQ(pcl::io::savePLYFileBinary(t.path("b.ply"), cloud), 0);
  expect_same_points(load_scan(t.path("a.ply")), cloud);
  expect_same_points(load_scan(t.path("b.ply")), cloud);

  // A quad and a triangle: polygons are fanned into triangles.
  pcl::PointCloud<pcl::PointXYZ> v;
  for (auto p : {pcl::PointXYZ(0, 0, 0), pcl::PointXYZ(1, 0, 0), pcl::PointXYZ(1, 0, 1),
                 pcl::PointXYZ(0, 0, 1), pcl::PointXYZ(0, 1, 0)})
    v.push_back(p);
  pcl::PolygonMesh pm;
  pcl::toPCLPointCloud2(v, pm.cloud);
  pcl::Vertices quad, tri;
  quad.vertices = {0, 1, 2, 3};
  tri.vertices = {0, 4, 1};
  pm.polygons = {quad, tri};
  ASSERT_EQ(pcl::io::savePLYFile(t.path("m.ply"), pm), 0);
  ASSERT_EQ(pcl::io::savePLYFileBinary(t.path("mb.ply"), pm), 0);
  for (const auto& f : {t.path("m.ply"), t.path("mb.ply")}) {
    SCOPED_TRACE(f);
    const Scan s = load_scan(f);
    ASSERT_FALSE(s.is_point_cloud());
    EXPECT_EQ(s.mesh.vertex_count(), 5u);
    ASSERT_EQ(s.mesh.triangle_count(), 3u);
    EXPECT_EQ(s.mesh.triangles[2], (Tri{0, 4, 1}));
    EXPECT_FLOAT_EQ(s.mesh.vertices[4].y(), 1.0f);
  }
}

TEST(PlyReader, BigEndianDoublesAndOtherElements) {
  TempDir t;
  std::string ply =
      "ply\r\nformat binary_big_endian 1.0\r\ncomment from elsewhere\r\nobj_info x\r\n"
      "element camera 1\r\nproperty float fov\r\nproperty list uchar int tags\r\n"
      "element vertex 3\r\nproperty double x\r\nproperty double y\r\nproperty double z\r\n"
      "property uchar red\r\nelement face 1\r\nproperty list uchar uint vertex_indices\r\n"
      "end_header\r\n";
  auto be = [&](const void* p, size_t n) {
    for (size_t i = n; i-- > 0;) ply.push_back(static_cast<const char*>(p)[i]);
  };
  const float fov = 60;
  be(&fov, 4);
  ply.push_back(2);  // two tags
  const int32_t tags[2] = {5, 6};
  be(&tags[0], 4);
  be(&tags[1], 4);
  const double xyz[3][3] = {{0, 0, 0}, {2.5, 0, 0}, {0, -1, 4}};
  for (const auto& p : xyz) {
    for (double c : p) be(&c, 8);
    ply.push_back('\x7f');
  }
  ply.push_back(3);
  for (uint32_t i : {0u, 1u, 2u}) be(&i, 4);
  const Scan s = load_scan(t.write("be.ply", ply));
  ASSERT_EQ(s.mesh.triangle_count(), 1u);
  EXPECT_FLOAT_EQ(s.mesh.vertices[1].x(), 2.5f);
  EXPECT_FLOAT_EQ(s.mesh.vertices[2].z(), 4.0f);
}

// Claims that a trusting reader would allocate for: refused at once.
TEST(Readers, HugeClaimedCountsAreRefusedBeforeAllocating) {
  TempDir t;
  expect_input_error(t.write("v.ply",
                             "ply\nformat binary_little_endian 1.0\nelement vertex "
                             "1000000000\nproperty float x\nproperty float y\nproperty "
                             "float z\nend_header\n" +
                                 std::string(64, '\0')),
                     {"1000000000 'vertex' elements", "truncated file or bad header"});
  expect_input_error(
      t.write("f.ply",
              "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
              "property float z\nelement face 1\nproperty list uint int vertex_indices\n"
              "end_header\n0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n"),
      {"claims", "more than the file holds"});
  const std::string head = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  expect_input_error(t.write("a.pcd", head + "POINTS 1000000000\nDATA ascii\n1 2 3\n"),
                     {"1000000000 points"});
  std::string packed = head + "WIDTH 1000\nHEIGHT 1000000\nDATA binary_compressed\n";
  const uint32_t sizes[2] = {16, 1000000000u};  // 16 bytes claiming 10^9
  packed.append(reinterpret_cast<const char*>(sizes), 8);
  packed.append(16, '\0');
  expect_input_error(t.write("c.pcd", packed), {"compressed data claims"});
  expect_input_error(t.write("wh.pcd", head + "WIDTH 4294967296\nHEIGHT 4294967296\nDATA ascii\n"),
                     {"overflows"});
  expect_input_error(t.write("count.pcd",
                             "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 "
                             "99999999\nPOINTS 1\nDATA binary\n"),
                     {"COUNT"});
}

TEST(Readers, MalformedHeadersNameTheLine) {
  TempDir t;
  expect_input_error(t.write("kw.ply", "ply\nformat ascii 1.0\nelemnt vertex 3\nend_header\n"),
                     {"line 3", "unknown header keyword 'elemnt'"});
  expect_input_error(t.write("fmt.ply", "ply\nformat binary 1.0\nend_header\n"),
                     {"line 2", "unknown PLY format"});
  expect_input_error(t.write("type.ply",
                             "ply\nformat ascii 1.0\nelement vertex 1\nproperty "
                             "half x\nend_header\n"),
                     {"line 4", "unknown property type 'half'"});
  expect_input_error(t.write("noxyz.ply",
                             "ply\nformat ascii 1.0\nelement vertex 1\nproperty "
                             "float u\nend_header\n1\n"),
                     {"no x, y, z"});
  expect_input_error(t.write("ascii.ply",
                             "ply\nformat ascii 1.0\nelement vertex 2\nproperty "
                             "float x\nproperty float y\nproperty float z\n"
                             "end_header\n1 2 3\n4 five 6\n"),
                     {"line 9", "bad number 'five'"});
  expect_input_error(t.write("fields.pcd",
                             "FIELDS x y z\nSIZE 4 4\nTYPE F F F\nPOINTS 1\nDATA "
                             "ascii\n1 2 3\n"),
                     {"line 5", "different numbers of fields"});
  expect_input_error(t.write("size.pcd",
                             "FIELDS x y z\nSIZE 4 4 3\nTYPE F F F\nPOINTS 1\nDATA "
                             "ascii\n1 2 3\n"),
                     {"line 2", "1, 2, 4 or 8"});
  expect_input_error(t.write("nodata.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\n"),
                     {"no DATA line"});
  expect_input_error(t.write("pts.pcd",
                             "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT "
                             "1\nPOINTS 3\nDATA ascii\n"),
                     {"differs from WIDTH x HEIGHT"});
}

TEST(Lzf, CorruptStreamsAreRejectedNotOverrun) {
  unsigned char out[16];
  // A literal run of 4 bytes, then a back reference of 3 bytes at distance 4.
  const unsigned char good[] = {3, 'a', 'b', 'c', 'd', (1 << 5), 3};
  ASSERT_EQ(lzf_decompress(good, sizeof good, out, sizeof out), 7);
  EXPECT_EQ(std::memcmp(out, "abcdabc", 7), 0);
  const unsigned char before_start[] = {0, 'a', (1 << 5), 9};  // distance 10 > 1 byte written
  EXPECT_EQ(lzf_decompress(before_start, sizeof before_start, out, sizeof out), -1);
  const unsigned char long_literal[] = {31, 'a'};  // 32 bytes promised, 1 given
  EXPECT_EQ(lzf_decompress(long_literal, sizeof long_literal, out, sizeof out), -1);
  const unsigned char overflow[] = {0, 'a', (7 << 5), 200, 0};  // 211 bytes into 16
  EXPECT_EQ(lzf_decompress(overflow, sizeof overflow, out, sizeof out), -1);
  const unsigned char cut[] = {0, 'a', (7 << 5)};  // reference cut off
  EXPECT_EQ(lzf_decompress(cut, sizeof cut, out, sizeof out), -1);
}

// Every input that once crashed holorecon, kept in the repository.
TEST(BadInputs, EveryFileGetsAClearError) {
  const std::filesystem::path dir =
      std::filesystem::path(HOLORECON_SOURCE_DIR) / "tests/data/bad_inputs";
  int checked = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string f = e.path().string();
    const std::string ext = e.path().extension().string();
    if (ext == ".md") continue;
    SCOPED_TRACE(f);
    if (ext == ".json") {
      EXPECT_THROW(read_json_object(f), InputError);
    } else {
      expect_input_error(f, {});
    }
    ++checked;
  }
  EXPECT_GE(checked, 8);
}
