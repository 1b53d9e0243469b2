// The synthetic room generator: deterministic, HoloLens-like, truthful.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "import/import.h"
#include "synth/synth_layout.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

TEST(Synth, SameSeedSameScanOtherSeedOtherScan) {
  SynthOptions o;
  const SynthRoom a = synth_room(o), b = synth_room(o);
  EXPECT_EQ(a.mesh.vertices, b.mesh.vertices);
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
  o.seed = 2;
  const SynthRoom c = synth_room(o);
  EXPECT_NE(a.mesh.vertices.size(), c.mesh.vertices.size());
}

// Another session of a room: the same room (footprint, height, furniture,
// openings), seen from another start pose and yaw with another coverage.
TEST(Synth, AnotherSessionIsTheSameRoomFromElsewhere) {
  SynthOptions o;
  o.layout = "office";
  o.seed = 4;
  const SynthRoom first = synth_room(o);
  o.session = 1;
  const SynthRoom one = synth_room(o), again = synth_room(o);
  o.session = 2;
  const SynthRoom two = synth_room(o);
  EXPECT_EQ(mesh_to_obj(one.mesh), mesh_to_obj(again.mesh));  // deterministic
  for (const SynthRoom* s : {&one, &two}) {
    EXPECT_EQ(s->truth.footprint, first.truth.footprint);
    EXPECT_EQ(s->truth.ceiling_height, first.truth.ceiling_height);
    EXPECT_EQ(s->truth.objects.size(), first.truth.objects.size());
    EXPECT_EQ(s->truth.openings.size(), first.truth.openings.size());
    EXPECT_GT((s->truth.head - first.truth.head).norm() +
                  (s->truth.rotation - first.truth.rotation).norm(),
              0.01);
    EXPECT_NE(s->mesh.triangle_count(), first.mesh.triangle_count());  // other unseen patches
  }
  EXPECT_NE(mesh_to_obj(one.mesh), mesh_to_obj(two.mesh));
}

TEST(Synth, EveryLayoutHasItsShape) {
  std::map<std::string, size_t> walls;
  for (const auto& layout : synth_layouts()) {
    SynthOptions o;
    o.layout = layout;
    const GroundTruth gt = synth_room(o).truth;
    walls[layout] = gt.walls.size();
    size_t pillars = 0, furniture = 0;
    for (const auto& obj : gt.objects) (obj.kind == "pillar" ? pillars : furniture)++;
    EXPECT_GE(furniture, 2u) << layout;
    EXPECT_EQ(pillars > 0, layout == "pillars") << layout;
    if (layout == "pillars") {
      EXPECT_GE(pillars, 3u);
    }
    EXPECT_GE(gt.hallucinations.size(), 3u);
    EXPECT_GT(gt.floor_area, 10.0);
    // The truth against the mesh it describes: the triangles facing up on
    // the true floor plane cover the floor less its holes and the pillars'
    // feet, never more; the ceiling plane lies ceiling_height above it.
    const SynthRoom room = synth_room(o);
    double floor_seen = 0;
    for (size_t t = 0; t < room.mesh.triangles.size(); ++t) {
      const Vec3 c = room.mesh.face_cross(t);
      const Tri& f = room.mesh.triangles[t];
      const Vec3d mid =
          ((room.mesh.vertices[f[0]] + room.mesh.vertices[f[1]] + room.mesh.vertices[f[2]]) / 3)
              .cast<double>();
      if (c.cast<double>().normalized().dot(gt.up) > 0.99 &&
          std::abs(gt.floor.signed_distance(mid)) < 0.03)
        floor_seen += 0.5 * c.norm();
    }
    EXPECT_LT(floor_seen, 1.02 * gt.floor_area) << layout;
    EXPECT_GT(floor_seen, 0.6 * gt.floor_area) << layout;
    EXPECT_NEAR(gt.ceiling.d + gt.floor.d, gt.ceiling_height, 1e-6) << layout;
    EXPECT_NEAR(gt.floor.normal.dot(gt.up), 1.0, 1e-9);
  }
  EXPECT_EQ(walls["rect"], 4u);
  EXPECT_EQ(walls["l-shape"], 6u);
  EXPECT_EQ(walls["angled"], 4u);
  // The angled room has a wall at a non-right angle to its neighbour.
  SynthOptions o;
  o.layout = "angled";
  const GroundTruth gt = synth_room(o).truth;
  bool oblique = false;
  for (size_t i = 0; i < gt.walls.size(); ++i) {
    const double a =
        angle_deg(gt.walls[i].plane.normal, gt.walls[(i + 1) % gt.walls.size()].plane.normal);
    if (std::abs(a - 90) > 10 && std::abs(a - 180) > 10 && a > 10) oblique = true;
  }
  EXPECT_TRUE(oblique);
}

// A window the generator places is one a scan could show and a person
// would draw: at least 0.5 m wide, on a wall with 0.5 m beside it, and no
// cabinet in front of it reaching its sill.
TEST(Synth, EveryWindowCanBeSeen) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    SynthOptions o;
    o.layout = "alcove";
    o.seed = seed;
    std::mt19937_64 rng = synth::layout_stream(o);
    const synth::Layout L = synth::build_layout(o, rng);
    ASSERT_EQ(L.windows.size(), 1u) << "seed " << seed;
    const synth::Window& w = L.windows[0];
    const V2 a = L.footprint[w.wall], b = L.footprint[(w.wall + 1) % L.footprint.size()];
    EXPECT_GE(w.width, 0.5) << "seed " << seed;
    EXPECT_GE((b - a).norm(), w.width + 1.0 - 1e-9) << "seed " << seed;
    const V2 u = (b - a).normalized(), mid = a + u * (w.t + w.width / 2);
    V2 in(-u.y(), u.x());
    if (!synth::inside_polygon(L.footprint, mid + 0.05 * in)) in = -in;
    for (const auto& it : L.items) {
      if (it.what == "cabinet" && it.bounds.contains(mid + 0.2 * in)) {
        EXPECT_LT(it.bounds.y1, w.sill) << "seed " << seed;
      }
    }
  }
}

TEST(Synth, LooksLikeAHoloLensScan) {
  SynthOptions o;
  o.layout = "l-shape";
  const SynthRoom r = synth_room(o);
  const GroundTruth& gt = r.truth;
  // Y up with a slight tilt, origin at the head, floor about 1.6 m below.
  const double tilt = angle_deg(gt.up, Vec3d::UnitY());
  EXPECT_LE(tilt, 1.5);
  EXPECT_NEAR(-gt.floor.d / gt.floor.normal.y(), -1.6, 0.15);
  // Chunks with duplicated seam vertices.
  EXPECT_GT(r.mesh.group_names.size(), 10u);
  std::map<std::array<float, 3>, int> seen;
  for (const Vec3& v : r.mesh.vertices) seen[{v.x(), v.y(), v.z()}]++;
  size_t duplicated = 0;
  for (const auto& [k, n] : seen) duplicated += n > 1;
  EXPECT_GT(duplicated, 100u);
  // Triangles of about 5 to 10 cm.
  double edge = 0;
  for (size_t t = 0; t < r.mesh.triangle_count(); ++t) {
    const Tri& f = r.mesh.triangles[t];
    edge += (r.mesh.vertices[f[1]] - r.mesh.vertices[f[0]]).norm();
  }
  edge /= double(r.mesh.triangle_count());
  EXPECT_GT(edge, 0.05);
  EXPECT_LT(edge, 0.10);
  // Holes: the ceiling is far less complete than the floor.
  double up_area = 0, down_area = 0;
  for (size_t t = 0; t < r.mesh.triangle_count(); ++t) {
    const Vec3d c = r.mesh.face_cross(t).cast<double>();
    const double along = c.normalized().dot(gt.up);
    if (along > 0.99) up_area += 0.5 * c.norm();
    if (along < -0.99) down_area += 0.5 * c.norm();
  }
  EXPECT_LT(down_area, 0.9 * gt.floor_area);
}

TEST(Synth, TargetTriangleCountIsMet) {
  SynthOptions o;
  o.target_triangles = 120000;
  const size_t n = synth_room(o).mesh.triangle_count();
  EXPECT_NEAR(double(n), 120000.0, 12000.0);
}

TEST(Synth, ObjAndGroundTruthFilesRoundTrip) {
  TempDir t;
  SynthOptions o;
  const SynthRoom r = synth_room(o);
  const std::string path = t.write("room.obj", mesh_to_obj(r.mesh));
  const Scan s = load_scan(path);
  EXPECT_EQ(s.mesh.triangle_count(), r.mesh.triangle_count());
  EXPECT_EQ(s.mesh.group_names.size(), r.mesh.group_names.size());
  const auto j = nlohmann::json::parse(ground_truth_json(r.truth));
  EXPECT_EQ(j["walls"].size(), r.truth.walls.size());
  EXPECT_EQ(j["objects"].size(), r.truth.objects.size());
  EXPECT_EQ(j["floor"]["plane"].size(), 4u);
  EXPECT_TRUE(j.contains("ceiling_height_m"));
}

}  // namespace
}  // namespace holo::testing
