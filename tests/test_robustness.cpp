// Scans that are wrong in ways a reader cannot see: upside down, far from the
// origin, kilometres wide. Each is detected or handled with a message, within
// the work budget, never reconstructed as nonsense or left to hang.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <functional>

#include "error.h"
#include "export/pipeline_exports.h"
#include "import/import.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

// The synthetic room's OBJ with every vertex mapped by `f`, in double.
std::string room_obj(const std::function<Vec3d(Vec3d)>& f) {
  SynthOptions o;
  o.seed = 3;
  const Mesh m = synth_room(o).mesh;
  std::string s;
  char b[128];
  for (const Vec3& v : m.vertices) {
    const Vec3d p = f(v.cast<double>());
    std::snprintf(b, sizeof b, "v %.6f %.6f %.6f\n", p.x(), p.y(), p.z());
    s += b;
  }
  // The scan's chunks kept: the clean stage judges pieces by group.
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    if (t == 0 || m.triangle_group[t] != m.triangle_group[t - 1])
      s += "g " + m.group_names[m.triangle_group[t]] + "\n";
    const Tri& f = m.triangles[t];
    std::snprintf(b, sizeof b, "f %u %u %u\n", f[0] + 1, f[1] + 1, f[2] + 1);
    s += b;
  }
  return s;
}

std::string stage_error(Pipeline& p, const std::string& until) {
  try {
    p.run_until(Pipeline::stage_index(until));
  } catch (const StageError& e) {
    return e.what();
  }
  return "";
}

bool has_warning(const Pipeline& p, const std::string& stage, const std::string& fragment) {
  const auto& w = p.data().warnings;
  const auto it = w.find(stage);
  if (it == w.end()) return false;
  for (const auto& s : it->second)
    if (s.find(fragment) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(Robustness, AnUpsideDownScanIsDetected) {
  TempDir t;
  const std::string path =
      t.write("down.obj", room_obj([](Vec3d p) { return Vec3d(p.x(), -p.y(), p.z()); }));
  Pipeline p;
  p.set_scan_path(path);
  const std::string err = stage_error(p, "floor");
  EXPECT_NE(err.find("stage 'floor': the scan looks upside down (Y down)"), std::string::npos)
      << err;
  // The user can say it is right; the upright room passes the check.
  Pipeline q;
  q.set_scan_path(path);
  q.set_param("floor.orientation", "ignore");
  EXPECT_EQ(stage_error(q, "floor"), "");
  Pipeline up;
  up.set_scan_path(t.write("up.obj", room_obj([](Vec3d p) { return p; })));
  EXPECT_EQ(stage_error(up, "final"), "");
}

// Turned over (rotated half a turn about x, not mirrored): its normals still
// face into the room, but the furniture hangs from the top, tops facing down.
TEST(Robustness, AScanTurnedOverIsDetected) {
  TempDir t;
  Pipeline p;
  p.set_scan_path(
      t.write("over.obj", room_obj([](Vec3d q) { return Vec3d(q.x(), -q.y(), -q.z()); })));
  const std::string err = stage_error(p, "floor");
  EXPECT_NE(err.find("the scan looks upside down"), std::string::npos) << err;
}

TEST(Robustness, AScanFarFromTheOriginIsRecentredAndExportedBack) {
  TempDir t;
  const Vec3d far(1.0e6, 12.0, -2.0e6);
  const std::string near_path = t.write("near.obj", room_obj([](Vec3d p) { return p; }));
  const std::string far_path =
      t.write("far.obj", room_obj([&](Vec3d p) { return Vec3d(p + far); }));
  const Scan s = load_scan(far_path);
  EXPECT_LT((s.offset - far).norm(), 10.0);
  EXPECT_LT(s.mesh.vertices[0].norm(), 20.0f);
  Pipeline a, b;
  a.set_scan_path(near_path);
  b.set_scan_path(far_path);
  // The head prior does not hold for a recentred scan: both decide by evidence.
  a.set_param("floor.origin", "unknown");
  ASSERT_EQ(stage_error(a, "final"), "");
  ASSERT_EQ(stage_error(b, "final"), "");
  EXPECT_TRUE(has_warning(b, "import", "recentred by"));
  const double area_a = a.get<ShellOut>().floor_area, area_b = b.get<ShellOut>().floor_area;
  EXPECT_NEAR(area_b, area_a, 0.01 * area_a);
  // The export carries the scan's own coordinates again.
  export_pipeline(b, t.path("model.obj"));
  const Scan back = load_scan(t.path("model.obj"));
  EXPECT_LT((back.offset - far).norm(), 20.0);
}

// The synthetic room's OBJ with every triangle wound the other way.
std::string reversed_obj(const std::string& obj) {
  std::string out;
  size_t pos = 0;
  while (pos < obj.size()) {
    size_t end = obj.find('\n', pos);
    if (end == std::string::npos) end = obj.size();
    std::string line = obj.substr(pos, end - pos);
    if (line.rfind("f ", 0) == 0) {
      unsigned a = 0, b = 0, c = 0;
      if (std::sscanf(line.c_str(), "f %u %u %u", &a, &b, &c) == 3)
        line = "f " + std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(b);
    }
    out += line + "\n";
    pos = end + 1;
  }
  return out;
}

// Right in itself, wrong as holorecon reads it: triangles wound the other
// way, Z up, millimetres, centimetres. Each is turned right with a warning
// naming the parameter that keeps the file as it is, and gives the room the
// file in metres, Y up, wound as HoloLens winds gives (within 1 %).
TEST(Robustness, WindingAxesAndUnitsOfOtherExportersAreTurnedRight) {
  TempDir t;
  const std::string plain = room_obj([](Vec3d p) { return p; });
  struct Case {
    std::string name, text, warning;
  };
  const std::vector<Case> cases = {
      {"reversed", reversed_obj(plain), "import.winding=keep"},
      {"zup", room_obj([](Vec3d p) { return Vec3d(p.x(), -p.z(), p.y()); }), "import.up=y"},
      {"minus_zup", room_obj([](Vec3d p) { return Vec3d(p.x(), p.z(), -p.y()); }), "import.up=y"},
      {"mm", room_obj([](Vec3d p) { return Vec3d(1000 * p); }), "millimetres"},
      {"cm", room_obj([](Vec3d p) { return Vec3d(100 * p); }), "centimetres"},
  };
  Pipeline base;
  base.set_scan_path(t.write("plain.obj", plain));
  ASSERT_EQ(stage_error(base, "final"), "");
  EXPECT_FALSE(base.data().warnings.count("import"));
  const double area = base.get<ShellOut>().floor_area;
  for (const Case& c : cases) {
    Pipeline p;
    p.set_scan_path(t.write(c.name + ".obj", c.text));
    ASSERT_EQ(stage_error(p, "final"), "") << c.name;
    EXPECT_TRUE(has_warning(p, "import", c.warning)) << c.name;
    EXPECT_NEAR(p.get<ShellOut>().floor_area, area, 0.01 * area) << c.name;
  }
  // Kept as the file has it when asked: the reversed scan is then upside down.
  Pipeline keep;
  keep.set_scan_path(t.path("reversed.obj"));
  keep.set_param("import.winding", "keep");
  EXPECT_NE(stage_error(keep, "floor").find("upside down"), std::string::npos);
}

// The same on a real HoloLens scan (skipped without ../shared/data); and no
// real scan is turned or scaled as it is.
TEST(Robustness, RealScansAreReadAsTheyAreAndTheirConvertedCopiesTurnedBack) {
  const std::string scan = shared_data("hololens_obj_collabxr/SRMesh.obj");
  if (scan.empty()) GTEST_SKIP() << "../shared/data not present";
  TempDir t;
  Pipeline base;
  base.set_scan_path(scan);
  ASSERT_EQ(stage_error(base, "shell"), "");
  EXPECT_FALSE(base.data().warnings.count("import"));
  const double area = base.get<ShellOut>().floor_area;
  const Mesh m = base.get<ImportOut>().scan().mesh;
  Mesh zup = m, rev = m;
  for (Vec3& v : zup.vertices) v = Vec3(v.x(), -v.z(), v.y());
  for (Tri& f : rev.triangles) std::swap(f[1], f[2]);
  for (const auto& [name, mesh] : {std::pair{"zup", zup}, std::pair{"rev", rev}}) {
    Pipeline p;
    p.set_scan_path(t.write(std::string(name) + ".obj", mesh_to_obj(mesh)));
    ASSERT_EQ(stage_error(p, "shell"), "") << name;
    EXPECT_TRUE(p.data().warnings.count("import")) << name;
    EXPECT_NEAR(p.get<ShellOut>().floor_area, area, 0.01 * area) << name;
  }
}

TEST(Robustness, AKilometreWideScanStaysWithinTheWorkBudget) {
  TempDir t;
  Pipeline p;
  p.set_scan_path(t.write("km.obj", room_obj([](Vec3d p) { return Vec3d(250.0 * p); })));
  p.set_param("import.scale", "1");  // a hall of 700 m, not a room in centimetres
  p.set_param("sample.max_points", "300000");
  p.set_param("downsample.max_points", "40000");
  ASSERT_EQ(stage_error(p, "downsample"), "");
  EXPECT_LE(p.get<SampleOut>().cloud.size(), 300000u * 1.02);
  EXPECT_LE(p.get<DownsampleOut>().cloud.size(), 40000u);
  EXPECT_TRUE(has_warning(p, "sample", "is the scan in metres?"));
  EXPECT_TRUE(has_warning(p, "downsample", "instead of 0.04 m"));
}

}  // namespace holo::testing
