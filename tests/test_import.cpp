// Import: every format, the Device Portal OBJ dialect, and every bad-input case
// (each must name the file and the line or byte offset).
#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <thread>

#include "error.h"
#include "import/import.h"
#include "io/ply_writer.h"
#include "testing/test_support.h"
#include "worker_threads.h"

namespace holo::testing {
namespace {

// Expects load_scan to throw an InputError whose message contains every part.
void expect_error(const std::string& path, const std::vector<std::string>& parts) {
  try {
    load_scan(path);
    FAIL() << "no error for " << path;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    for (const auto& p : parts)
      EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  }
}

TEST(ObjImport, DevicePortalDialect) {
  TempDir t;
  const std::string obj =
      "# Device Portal export\r\n"
      "o Object.1\r\n"
      "v 0.0 0.0 0.0\r\nv 1.0 0.0 0.0\r\nv 0.0 0.0 1.0\r\n"
      "vn 0 0 0\r\nvn 0 0 0\r\nvn 0 0 0\r\n"
      "f 1//1 2//2 3//3\r\n"
      "\r\n"
      "o Object.2\r\n"
      "v 0.0 1.0 0.0\r\nv 1.0 1.0 0.0\r\nv 0.0 1.0 1.0\r\n"
      "\r\n"
      "f 4//4 5//5 6//6\r\n";
  const Scan s = load_scan(t.write("a.obj", obj));
  EXPECT_EQ(s.format, "obj");
  ASSERT_EQ(s.mesh.vertex_count(), 6u);
  ASSERT_EQ(s.mesh.triangle_count(), 2u);
  ASSERT_EQ(s.mesh.group_names.size(), 2u);
  EXPECT_EQ(s.mesh.group_names[1], "Object.2");
  EXPECT_EQ(s.mesh.triangle_group[0], 0u);
  EXPECT_EQ(s.mesh.triangle_group[1], 1u);
  EXPECT_EQ(s.mesh.triangles[1], (Tri{3, 4, 5}));
}

TEST(ObjImport, PolygonsNegativeIndicesAndFullCorners) {
  TempDir t;
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
      "g quad\nf 1/1/1 2/1/1 3/1/1 4/1/1\n"
      "g neg\nf -4 -3 -2\n"
      "usemtl wall\ns off\n";
  const Scan s = load_scan(t.write("b.obj", obj));
  ASSERT_EQ(s.mesh.triangle_count(), 3u);  // quad fan-triangulated + one
  EXPECT_EQ(s.mesh.triangles[0], (Tri{0, 1, 2}));
  EXPECT_EQ(s.mesh.triangles[1], (Tri{0, 2, 3}));
  EXPECT_EQ(s.mesh.triangles[2], (Tri{0, 1, 2}));
  EXPECT_EQ(s.mesh.group_names, (std::vector<std::string>{"quad", "neg"}));
  EXPECT_EQ(s.mesh.triangle_group[2], 1u);
}

TEST(ObjImport, FacesBeforeAnyGroupGetADefaultGroup) {
  TempDir t;
  const Scan s = load_scan(t.write("c.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  ASSERT_EQ(s.mesh.group_names.size(), 1u);
  EXPECT_EQ(s.mesh.group_names[0], "default");
}

TEST(ObjImport, BadInputNamesFileAndLine) {
  TempDir t;
  expect_error(t.write("empty.obj", ""), {"empty file"});
  expect_error(t.write("short_v.obj", "v 0 0 0\nv 1 0\n"), {"line 2", "fewer than 3"});
  expect_error(t.write("short_f.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2"), {"line 4", "needs 3"});
  expect_error(t.write("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"), {"line 2", "NaN"});
  expect_error(t.write("inf.obj", "v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n"),
               {"line 2", "infinite"});
  expect_error(t.write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), {"line 4", "index 0"});
  expect_error(t.write("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"),
               {"line 4", "out of range"});
  expect_error(t.write("neg.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -7\n"),
               {"line 4", "out of range"});
  expect_error(t.write("nofaces.obj", "v 0 0 0\nv 1 0 0\n"), {"no faces"});
  expect_error(t.write("novertices.obj", "# nothing\n"), {"no vertices"});
  expect_error(t.write("badnum.obj", "v 0 0 0\nv 1 zz 0\n"), {"line 2", "bad vertex coordinate"});
  std::string garbage = "v 0 0 0\n";
  for (int i = 0; i < 64; ++i) garbage += char((i * 37) % 256);
  expect_error(t.write("garbage.obj", garbage), {"line 2", "binary"});
  expect_error(t.path("missing.obj"), {"cannot open"});
  expect_error(t.write("scan.xyz", "1 2 3\n"), {"unknown scan format"});
  // A bare "f" or "v" (a line cut short) is an error, not skipped.
  expect_error(t.write("bare_f.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf\n"),
               {"line 5", "face has 0 vertices"});
  expect_error(t.write("bare_v.obj", "v 0 0 0\nv\n"), {"line 2", "fewer than 3"});
  // What the file holds, visibly: no raw control bytes in a message.
  expect_error(t.write("ctrl.obj", "v 0 0 0\n\x01\x02x\n"), {"line 2"});
}

// The OBJ cut into pieces parsed on several threads gives what one pass
// gives: the same vertices, triangles, groups and offset, and the same error
// with the same line number wherever in the file it is (the pieces here a
// few hundred bytes, so every statement kind crosses a cut).
std::string mixed_obj(size_t rows, bool crlf) {
  const std::string nl = crlf ? "\r\n" : "\n";
  std::string s = "# a test file" + nl + "mtllib x.mtl" + nl;
  for (size_t r = 0; r < rows; ++r) {
    if (r % 7 == 3) s += "g part-" + std::to_string(r) + nl;
    if (r % 11 == 5)
      s += "o object-" + std::to_string(r) + nl + "g renamed-" + std::to_string(r) + nl;
    for (int k = 0; k < 4; ++k)
      s += "v " + std::to_string(1000.25 + r * 0.5 + k) + " " + std::to_string(k * 0.125) + " " +
           std::to_string(r % 13) + nl;
    s += "vn 0 1 0" + nl;
    if (r % 6 == 1) {
      s += "f\t-4  -3 \t-2   -1 " + nl;  // separators run together, one trailing
    } else if (r % 2) {
      s += "f -4 -3 -2 -1" + nl;  // a quad, negative indices
    } else {
      const size_t b = r * 4 + 1;
      s += "f " + std::to_string(b) + "/1/1 " + std::to_string(b + 1) + "//2 " +
           std::to_string(b + 2) + nl + "f " + std::to_string(b) + " " + std::to_string(b + 2) +
           " " + std::to_string(b + 3) + nl;
    }
  }
  return s;
}

void expect_same_mesh(const Mesh& a, const Mesh& b, const std::string& what) {
  EXPECT_EQ(a.vertices, b.vertices) << what;
  EXPECT_EQ(a.triangles, b.triangles) << what;
  EXPECT_EQ(a.triangle_group, b.triangle_group) << what;
  EXPECT_EQ(a.group_names, b.group_names) << what;
}

std::string error_of(const std::string& text, const ObjThreads& how) {
  try {
    parse_obj(text, "x.obj", nullptr, how);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ObjImport, PiecesOnThreadsGiveWhatOnePassGives) {
  for (bool crlf : {false, true}) {
    const std::string text = "\xEF\xBB\xBF" + mixed_obj(400, crlf);
    Vec3d one_offset, offset;
    const Mesh one = parse_obj(text, "x.obj", &one_offset, {.threads = 1});
    ASSERT_GT(one.group_names.size(), 10u);
    EXPECT_EQ(one.triangles.size(), 800u);        // two a row, however its corners are spaced
    EXPECT_EQ(one.triangles[2], (Tri{4, 5, 6}));  // row 1's quad, fanned: -4 -3 -2 of 8
    for (unsigned threads : {2u, 3u, 7u, 64u}) {
      const Mesh many = parse_obj(text, "x.obj", &offset, {.threads = threads, .piece_bytes = 300});
      expect_same_mesh(one, many, std::to_string(threads) + " threads");
      EXPECT_EQ(offset, one_offset);
    }
  }
  // Far coordinates: the offset the first vertex decides, in every piece.
  std::string far = mixed_obj(200, false);
  far.replace(far.find("v 1000.25"), 9, "v 5000000.25");
  Vec3d one_offset, offset;
  const Mesh one = parse_obj(far, "x.obj", &one_offset, {.threads = 1});
  const Mesh many = parse_obj(far, "x.obj", &offset, {.threads = 5, .piece_bytes = 200});
  EXPECT_EQ(one_offset, Vec3d(5000000, 0, 0));
  EXPECT_EQ(offset, one_offset);
  expect_same_mesh(one, many, "far");
  // Errors late in the file, as one pass names them.
  const std::string good = mixed_obj(300, false);
  for (const std::string& bad : {std::string("v 1 zz 0\n"), std::string("f 1 2 999999\n"),
                                 std::string("f -5000 1 2\n"), std::string("\x01\x02x\n")}) {
    for (double at : {0.3, 0.77, 0.999}) {
      std::string text = good;
      const size_t cut = text.find('\n', size_t(double(text.size()) * at)) + 1;
      text.insert(cut, bad);
      const std::string want = error_of(text, {.threads = 1});
      ASSERT_FALSE(want.empty()) << bad;
      EXPECT_EQ(error_of(text, {.threads = 4, .piece_bytes = 250}), want);
      // An error in two places: the first is named.
      text.insert(text.find('\n', text.size() / 10) + 1, "v 0 0\n");
      EXPECT_EQ(error_of(text, {.threads = 4, .piece_bytes = 250}), error_of(text, {.threads = 1}));
    }
  }
  EXPECT_EQ(error_of("\xEF\xBB\xBF", {.threads = 4, .piece_bytes = 1}),
            error_of("\xEF\xBB\xBF", {.threads = 1}));
  EXPECT_EQ(error_of("# only\n# comments\n", {.threads = 2, .piece_bytes = 4}),
            error_of("# only\n# comments\n", {.threads = 1}));
}

// A file is read in blocks of whole lines (never held whole): whatever the
// block, the mesh and the errors are the ones the whole text gives, a line
// longer than a block included.
TEST(ObjImport, ReadingTheFileInBlocksGivesWhatTheWholeTextGives) {
  TempDir dir;
  const std::string path = dir.path("blocks.obj");
  auto write = [&](const std::string& text) { std::ofstream(path, std::ios::binary) << text; };
  std::string text = "\xEF\xBB\xBF" + mixed_obj(300, true);
  text.insert(text.find("g part-"), "g " + std::string(500, 'n') + "\r\n");  // longer than a block
  write(text);
  Vec3d whole_offset, offset;
  const Mesh whole = parse_obj(text, "x.obj", &whole_offset, {.threads = 1});
  for (size_t block : {size_t(64), size_t(1000), size_t(1) << 20})
    for (unsigned threads : {1u, 3u}) {
      const Mesh m = read_obj(
          path, &offset,
          {.threads = threads, .piece_bytes = 100, .block_bytes = block, .whole_bytes = 0});
      expect_same_mesh(whole, m, std::to_string(block) + " byte blocks");
      EXPECT_EQ(offset, whole_offset);
    }
  const std::string good = mixed_obj(300, false);
  for (const std::string& bad : {std::string("f 1 2 999999\n"), std::string("v 1 zz 0\n")}) {
    std::string t = good;
    t.insert(t.find('\n', t.size() * 2 / 3) + 1, bad);
    write(t);
    std::string want = error_of(t, {.threads = 1});
    want.replace(0, want.find(':'), path);  // the message names the file read
    for (size_t block : {size_t(64), size_t(777)}) {
      try {
        read_obj(path, nullptr,
                 {.threads = 2, .piece_bytes = 50, .block_bytes = block, .whole_bytes = 0});
        ADD_FAILURE() << "no error for " << bad;
      } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), want);
      }
    }
  }
  write("");
  EXPECT_THROW(read_obj(path), InputError);
}

// HOLORECON_THREADS caps the parallel parts (a batch gives each run its share).
TEST(ObjImport, TheThreadsEnvironmentVariableCapsTheThreads) {
  const char* before = std::getenv("HOLORECON_THREADS");
  const std::string saved = before ? before : "";
  setenv("HOLORECON_THREADS", "3", 1);
  EXPECT_EQ(worker_threads(), 3u);
  setenv("HOLORECON_THREADS", "0", 1);  // not a count: every core
  EXPECT_EQ(worker_threads(), std::max(1u, std::thread::hardware_concurrency()));
  if (before)
    setenv("HOLORECON_THREADS", saved.c_str(), 1);
  else
    unsetenv("HOLORECON_THREADS");
}

// A huge file of zeros named .obj is refused from its first bytes: a sparse
// gigabyte, never read whole (the refusal names line 1).
TEST(ObjImport, BinaryDataIsRefusedBeforeTheWholeFileIsRead) {
  TempDir t;
  const std::string path = t.path("zeros.obj");
  { std::ofstream(path) << ""; }
  std::filesystem::resize_file(path, std::uintmax_t(1) << 30);
  expect_error(path, {"line 1", "binary data"});
}

// A UTF-8 byte order mark before the first statement (Windows exporters).
TEST(ObjImport, AByteOrderMarkIsNoStatement) {
  const Mesh m = parse_obj("\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "bom.obj");
  EXPECT_EQ(m.vertices.size(), 3u);
  EXPECT_EQ(m.triangles.size(), 1u);
}

std::string room_record(const std::vector<float>& xyz, const std::vector<int32_t>& idx,
                        int32_t nv_override = INT32_MIN, int32_t ni_override = INT32_MIN) {
  std::string b;
  const int32_t nv = nv_override != INT32_MIN ? nv_override : int32_t(xyz.size() / 3);
  const int32_t ni = ni_override != INT32_MIN ? ni_override : int32_t(idx.size());
  b.append(reinterpret_cast<const char*>(&nv), 4);
  b.append(reinterpret_cast<const char*>(&ni), 4);
  b.append(reinterpret_cast<const char*>(xyz.data()), xyz.size() * 4);
  b.append(reinterpret_cast<const char*>(idx.data()), idx.size() * 4);
  return b;
}

TEST(RoomImport, RecordsBecomeGroupsInARightHandedFrame) {
  TempDir t;
  const std::string bytes = room_record({0, 0, 0, 1, 0, 0, 0, 0, 1}, {0, 1, 2}) +
                            room_record({0, 2, 0, 1, 2, 0, 0, 2, 1}, {0, 2, 1}) +
                            "xyz";  // 3 trailing bytes
  const Scan s = load_scan(t.write("a.room", bytes));
  EXPECT_EQ(s.format, "room");
  ASSERT_EQ(s.mesh.vertex_count(), 6u);
  ASSERT_EQ(s.mesh.triangle_count(), 2u);
  EXPECT_EQ(s.mesh.group_names.size(), 2u);
  EXPECT_FLOAT_EQ(s.mesh.vertices[2].z(), -1.0f);  // Unity's left-handed z is mirrored
  EXPECT_EQ(s.mesh.triangles[1][0], 3u);           // indices are local to each record
  // The mirror flips orientation; swapping two corners restores it, so the
  // sign of (v1 - v0) x (v2 - v0) along up is what it was in the file.
  EXPECT_LT(s.mesh.face_cross(0).y(), 0.0f);  // raw: (1,0,0) x (0,0,1) = -y
  EXPECT_GT(s.mesh.face_cross(1).y(), 0.0f);  // raw: (0,0,1) x (1,0,0) = +y
}

TEST(RoomImport, BadRecordsNameTheByteOffset) {
  TempDir t;
  const std::string good = room_record({0, 0, 0, 1, 0, 0, 0, 0, 1}, {0, 1, 2});
  expect_error(t.write("empty.room", ""), {"empty file"});
  expect_error(t.write("tiny.room", "abc"), {"byte 0", "too short"});
  expect_error(t.write("trunc.room", good.substr(0, good.size() - 5)), {"byte 0", "truncated"});
  expect_error(t.write("huge.room", good + room_record({}, {}, 1000000, 3)),
               {"byte " + std::to_string(good.size()), "mesh record 2", "truncated"});
  expect_error(t.write("neg.room", room_record({}, {}, -5, 0)), {"byte 0", "negative"});
  expect_error(t.write("mod3.room", room_record({0, 0, 0, 1, 0, 0, 0, 0, 1}, {0, 1})),
               {"byte 0", "multiple of 3"});
  expect_error(t.write("range.room", room_record({0, 0, 0, 1, 0, 0, 0, 0, 1}, {0, 1, 7})),
               {"byte 52", "out of range"});
  const float nan = std::numeric_limits<float>::quiet_NaN();
  expect_error(t.write("nan.room", room_record({0, 0, 0, nan, 0, 0, 0, 0, 1}, {0, 1, 2})),
               {"byte 20", "NaN"});
  expect_error(t.write("nofaces.room", room_record({0, 0, 0}, {})), {"no triangles"});
}

TEST(PlyImport, MeshAndCloud) {
  TempDir t;
  Mesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {1, 0, 1}};
  m.triangles = {{0, 1, 2}, {1, 3, 2}};
  m.triangle_group = {0, 0};
  const Scan s = load_scan(t.write("m.ply", ply_mesh(m)));
  EXPECT_FALSE(s.is_point_cloud());
  EXPECT_EQ(s.mesh.triangle_count(), 2u);
  EXPECT_EQ(s.mesh.vertex_count(), 4u);

  PointCloud pc;
  pc.positions = {{0, 0, 0}, {1, 2, 3}, {4, 5, 6}};
  const Scan c = load_scan(t.write("c.ply", ply_points(pc, {})));
  ASSERT_TRUE(c.is_point_cloud());
  EXPECT_EQ(c.points.size(), 3u);
  EXPECT_FLOAT_EQ(c.points.positions[2].y(), 5.0f);
}

TEST(PlyImport, BadInput) {
  TempDir t;
  expect_error(t.write("empty.ply", ""), {"empty file"});
  Mesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}};
  m.triangles = {{0, 1, 2}};
  m.triangle_group = {0};
  const std::string bytes = ply_mesh(m);
  expect_error(t.write("trunc.ply", bytes.substr(0, bytes.size() - 20)), {"ply"});
  expect_error(t.write("garbage.ply", std::string(200, '\x07')), {"ply"});
  m.vertices[1].x() = std::numeric_limits<float>::quiet_NaN();
  expect_error(t.write("nan.ply", ply_mesh(m)), {"NaN"});
  m.vertices[1].x() = 1;
  m.triangles[0][2] = 9;
  expect_error(t.write("range.ply", ply_mesh(m)), {"out of range"});
}

TEST(PcdImport, AsciiCloudSkipsNaNsOfOrganisedClouds) {
  TempDir t;
  const std::string pcd =
      "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
      "WIDTH 2\nHEIGHT 2\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA ascii\n"
      "0 0 0\n1 1 1\nnan nan nan\n2 2 2\n";
  const Scan s = load_scan(t.write("c.pcd", pcd));
  ASSERT_TRUE(s.is_point_cloud());
  EXPECT_EQ(s.points.size(), 3u);
  EXPECT_EQ(s.dropped_nonfinite_points, 1u);
}

TEST(PcdImport, BadInput) {
  TempDir t;
  expect_error(t.write("empty.pcd", ""), {"empty file"});
  expect_error(t.write("garbage.pcd", "hello world\n\x01\x02\x03"), {"pcd"});
  const std::string header =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1000\nHEIGHT 1\n"
      "POINTS 1000\nDATA binary\n";
  expect_error(t.write("trunc.pcd", header + std::string(100, '\0')), {"pcd"});
  expect_error(t.write("allnan.pcd",
                       "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\n"
                       "HEIGHT 1\nPOINTS 1\nDATA ascii\nnan nan nan\n"),
               {"NaN"});
}

TEST(RealScans, DevicePortalObjAndMrtkRoomLoad) {
  const std::string obj = shared_data("hololens_obj_collabxr/SRMesh.obj");
  const std::string room = shared_data("hololens_mrtk_example_room/ExampleSpatialMesh.room");
  if (obj.empty() || room.empty()) GTEST_SKIP() << "../shared/data absent";
  const Scan a = load_scan(obj);
  EXPECT_EQ(a.mesh.vertex_count(), 8024u);
  EXPECT_EQ(a.mesh.triangle_count(), 12144u);
  EXPECT_EQ(a.mesh.group_names.size(), 10u);
  const Scan b = load_scan(room);
  EXPECT_EQ(b.mesh.vertex_count(), 85988u);
  EXPECT_EQ(b.mesh.triangle_count(), 117689u);
  EXPECT_EQ(b.mesh.group_names.size(), 247u);
}

}  // namespace
}  // namespace holo::testing
