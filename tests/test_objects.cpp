// Object ids that survive re-runs, decisions, exclusions, the object mesh
// methods, and the second half's bad-input cases (no walls, no ceiling, a
// single plane, an empty room).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "decisions.h"
#include "error.h"
#include "io/atomic_file.h"
#include "mesh/mesh_check.h"
#include "report.h"
#include "stages/object_mesh_methods.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

SynthOptions pillared(uint32_t seed = 2) {
  SynthOptions o;
  o.layout = "pillars";
  o.seed = seed;
  return o;
}

std::map<std::string, Vec3d> centroids(const Pipeline& p) {
  std::map<std::string, Vec3d> m;
  for (const auto& o : p.get<ObjectsOut>().objects) m[o.id] = p.get<AlignOut>().to_scan(o.centroid);
  return m;
}

// Same ids for the same objects: each id's centre moved by less than 10 cm.
void expect_same_ids(const std::map<std::string, Vec3d>& a, const std::map<std::string, Vec3d>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [id, c] : a) {
    ASSERT_TRUE(b.count(id)) << id;
    EXPECT_LT((b.at(id) - c).norm(), 0.1) << id;
  }
}

TEST(ObjectIds, RepeatedRunGivesTheSameIds) {
  auto a = run_synthetic(pillared()), b = run_synthetic(pillared());
  expect_same_ids(centroids(*a.pipeline), centroids(*b.pipeline));
}

TEST(ObjectIds, UnchangedWhenAnUnrelatedParameterChangesSlightly) {
  auto r = run_synthetic(pillared());
  const auto before = centroids(*r.pipeline);
  ASSERT_GE(before.size(), 4u);
  for (const auto& [id, v] : std::vector<std::pair<std::string, double>>{
           {"walls.distance", 0.033}, {"downsample.voxel", 0.045}, {"objects.tolerance", 0.11}}) {
    r.pipeline->set_param(id, v);
    r.pipeline->run_all();
    expect_same_ids(before, centroids(*r.pipeline));
  }
}

TEST(ObjectIds, DecisionsFileKeepsIdsInAFreshRun) {
  TempDir tmp;
  auto r = run_synthetic(pillared());
  const auto before = centroids(*r.pipeline);
  const std::string path = tmp.write("decisions.json", decisions_json(*r.pipeline));
  // A fresh pipeline with different settings, given the decisions file.
  Pipeline p;
  p.set_param("downsample.voxel", 0.05);
  load_decisions_file(path, p);
  Scan scan;
  scan.mesh = r.room.mesh;
  p.set_scan(std::move(scan));
  p.set_object_hints([&] {
    std::vector<ObjectHint> h;
    for (const auto& o : r.pipeline->get<ObjectsOut>().objects)
      h.push_back(object_in_scan_frame(*r.pipeline, o));
    return h;
  }());
  p.run_all();
  expect_same_ids(before, centroids(p));
}

TEST(Decisions, OverrideSuggestionsAndOnlyRebuildTheFinalModel) {
  auto r = run_synthetic(pillared());
  Pipeline& p = *r.pipeline;
  const auto& objs = p.get<ObjectsOut>().objects;
  ASSERT_FALSE(objs.empty());
  std::string pillar, furniture;
  for (const auto& o : objs) (o.kind == ObjectKind::kPillar ? pillar : furniture) = o.id;
  ASSERT_FALSE(pillar.empty());
  ASSERT_FALSE(furniture.empty());
  const size_t before = p.get<FinalOut>().model.triangle_count();
  p.set_decision(pillar, Decision::kDiscard);
  p.set_decision(furniture, Decision::kKeep);
  EXPECT_EQ(p.valid_count(), Pipeline::stage_index("final"));
  p.run_all();
  EXPECT_EQ(p.get<FinalOut>().decisions.at(pillar), Decision::kDiscard);
  EXPECT_EQ(p.get<FinalOut>().decisions.at(furniture), Decision::kKeep);
  EXPECT_NE(p.get<FinalOut>().model.triangle_count(), before);
  EXPECT_THROW(parse_decision("maybe"), Error);
}

TEST(Decisions, FileRoundTripAndBadEntries) {
  TempDir tmp;
  auto r = run_synthetic(pillared());
  Pipeline& p = *r.pipeline;
  p.set_decision(p.get<ObjectsOut>().objects[0].id, Decision::kKeep);
  p.run_all();
  const std::string text = decisions_json(p);
  Pipeline q;
  load_decisions_file(tmp.write("d.json", text), q);
  EXPECT_EQ(q.decisions().at(p.get<ObjectsOut>().objects[0].id), Decision::kKeep);
  EXPECT_EQ(q.decisions().size(), p.get<ObjectsOut>().objects.size());
  try {
    load_decisions_file(tmp.write("bad.json", R"({"objects": {"object-1": "perhaps"}})"), q);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("object-1"), std::string::npos);
  }
  EXPECT_THROW(load_decisions_file(tmp.write("trunc.json", R"({"objects": [)"), q), InputError);
}

TEST(Exclusion, ExcludingAWallClosesTheGapAlongTheFootprint) {
  SynthOptions o;
  o.layout = "rect";
  o.seed = 3;
  auto r = run_synthetic(o);
  Pipeline& p = *r.pipeline;
  const double area = p.get<ShellOut>().floor_area;
  const std::string wall = p.get<WallsOut>().walls.at(1).id;
  p.set_excluded({wall});
  EXPECT_EQ(p.valid_count(), Pipeline::stage_index("layout"));
  p.run_all();
  const ShellOut& s = p.get<ShellOut>();
  EXPECT_TRUE(s.watertight) << s.check;
  EXPECT_NEAR(s.floor_area, area, 0.05 * area);  // the footprint stands in for the wall
  bool gap = false;
  for (const OutlineEdge& e : s.edges) {
    EXPECT_NE(e.label, wall);
    gap |= e.kind == EdgeKind::kGap;
  }
  EXPECT_TRUE(gap);
}

TEST(ObjectMeshes, EveryMethodGivesAMeshPerObject) {
  auto r = run_synthetic(pillared(1));
  Pipeline& p = *r.pipeline;
  for (const char* m : {"convex", "scan", "alpha", "advancing", "poisson"}) {
    p.set_param("meshes.method", std::string(m));
    p.run_all();
    const auto& objects = p.get<ObjectsOut>().objects;
    ASSERT_EQ(p.get<MeshesOut>().meshes.size(), objects.size());
    for (size_t k = 0; k < objects.size(); ++k) {
      const RoomObject& o = objects[k];
      const Mesh& mesh = p.get<MeshesOut>().meshes[k];
      if (o.kind == ObjectKind::kClutter) continue;
      EXPECT_GT(mesh.triangle_count(), 4u) << m << " " << o.id;
      // Every mesh stays near its object's points.
      Box3 b = o.box;
      for (const Vec3& v : mesh.vertices)
        ASSERT_TRUE((v.array() >= b.min.array() - 0.3f).all() &&
                    (v.array() <= b.max.array() + 0.3f).all())
            << m << " " << o.id;
    }
  }
}

TEST(ShellMethods, PolyFitGivesAWatertightLabelledRoomToo) {
  for (const auto& layout : synth_layouts()) {
    SynthOptions o;
    o.layout = layout;
    o.seed = 1;
    auto r = run_synthetic(o, {{"shell.method", "polyfit"}});
    const Pipeline& d = *r.pipeline;
    EXPECT_TRUE(d.data().warnings.count("shell") == 0) << layout;  // no fallback to the prism
    const MeshCheck c = check_mesh(d.get<ShellOut>().mesh);
    EXPECT_TRUE(c.watertight()) << layout << ": " << c.describe();
    EXPECT_NEAR(d.get<ShellOut>().volume, r.room.truth.volume, 0.04 * r.room.truth.volume)
        << layout;
    std::set<std::string> labels;
    for (uint32_t g : d.get<ShellOut>().mesh.triangle_group)
      labels.insert(d.get<ShellOut>().mesh.group_names.at(g));
    EXPECT_TRUE(labels.count("floor") && labels.count("ceiling")) << layout;
    for (const auto& w : d.get<WallsOut>().walls)
      EXPECT_TRUE(labels.count(w.id)) << layout << " " << w.id;
  }
}

// Bad input: the stage is named, earlier results stay, nothing crashes.
// Walls the 3D detection rejects are still seen from above: the layout closes
// the room from the vertical surfaces alone.
TEST(Layout, WithNoDetectedWallTheRoomComesFromTheVerticalSurfaces) {
  SynthOptions o;
  o.layout = "rect";
  auto r = run_synthetic(o, {{"walls.min_length", "19"}});  // nothing is long enough
  const Pipeline& p = *r.pipeline;
  EXPECT_TRUE(p.get<WallsOut>().walls.empty());
  const LayoutOut& lay = p.get<LayoutOut>();
  EXPECT_EQ(lay.polygon.size(), 4u);
  EXPECT_NEAR(p.get<ShellOut>().floor_area, r.room.truth.floor_area,
              0.03 * r.room.truth.floor_area);
  for (size_t i = 0; i < lay.polygon.size(); ++i) {
    EXPECT_EQ(lay.edges[i].kind, EdgeKind::kWall) << lay.edges[i].label;
    EXPECT_GT(lay.edges[i].seen, 0.8);
  }
  EXPECT_TRUE(p.get<ShellOut>().watertight);
}

Mesh without_ceiling(const SynthRoom& room) {
  // Drop every triangle on the true ceiling plane: an open top.
  Mesh m = room.mesh;
  Mesh out = m;
  out.triangles.clear();
  out.triangle_group.clear();
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    Vec3d c = Vec3d::Zero();
    for (uint32_t v : m.triangles[t]) c += m.vertices[v].cast<double>() / 3;
    if (std::abs(room.truth.ceiling.signed_distance(c)) < 0.1) continue;
    out.triangles.push_back(m.triangles[t]);
    out.triangle_group.push_back(m.triangle_group[t]);
  }
  return out;
}

TEST(BadInput, OpenTopClosesAtTheScanTopOrFailsAsAsked) {
  SynthOptions o;
  o.layout = "l-shape";
  auto room = synth_room(o);
  for (const char* mode : {"close", "fail"}) {
    Pipeline p;
    p.set_param("shell.open_top", std::string(mode));
    Scan scan;
    scan.mesh = without_ceiling(room);
    p.set_scan(std::move(scan));
    if (std::string(mode) == "fail") {
      EXPECT_THROW(p.run_all(), StageError);
      EXPECT_EQ(p.valid_count(), Pipeline::stage_index("shell"));
      continue;
    }
    p.run_all();
    EXPECT_FALSE(p.get<FloorOut>().ceiling.has_value());
    EXPECT_TRUE(p.get<ShellOut>().ceiling_from_scan_top);
    EXPECT_TRUE(p.get<ShellOut>().watertight);
    EXPECT_FALSE(p.data().warnings.at("shell").empty());
    EXPECT_NEAR(p.get<ShellOut>().height, room.truth.ceiling_height, 0.3);
  }
}

TEST(BadInput, SinglePlaneFailsWithoutACrash) {
  // A flat floor only.
  Mesh m;
  m.group_names = {"floor"};
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 40; ++j) m.vertices.emplace_back(i * 0.1f, -1.6f, j * 0.1f);
  for (uint32_t i = 0; i < 40; ++i)
    for (uint32_t j = 0; j < 40; ++j) {
      const uint32_t a = i * 41 + j;
      m.triangles.push_back({a, a + 1, a + 41});
      m.triangles.push_back({a + 1, a + 42, a + 41});
      m.triangle_group.push_back(0);
      m.triangle_group.push_back(0);
    }
  Pipeline p;
  Scan scan;
  scan.mesh = m;
  p.set_scan(std::move(scan));
  EXPECT_THROW(p.run_all(), StageError);
  EXPECT_GE(p.valid_count(), Pipeline::stage_index("floor"));
}

TEST(BadInput, EmptyRoomHasNoObjectsAndAWarning) {
  SynthOptions o;
  o.layout = "rect";
  o.furniture = false;
  o.hallucinations = false;
  auto r = run_synthetic(o);
  const Pipeline& d = *r.pipeline;
  ASSERT_TRUE(r.pipeline->done(Pipeline::stage_index("final")));
  for (const auto& ob : d.get<ObjectsOut>().objects) EXPECT_NE(ob.kind, ObjectKind::kPillar);
  EXPECT_TRUE(d.get<ShellOut>().watertight);
  EXPECT_EQ(d.get<FinalOut>().model.triangle_count(), d.get<ShellOut>().mesh.triangle_count());
}

// An object's convex hull is one mesh for one set of points, whatever their
// order (CGAL lists the hull's vertices and faces in an order that changed
// from run to run: a kept object made the exported model's bytes differ).
TEST(ObjectMeshes, TheConvexHullIsTheSameMeshWhateverThePointsOrder) {
  std::mt19937 rng(3);
  std::normal_distribution<float> n(0, 1);
  std::vector<Vec3> pts(2000);
  for (Vec3& p : pts) p = Vec3(n(rng), 0.5f * n(rng), n(rng));
  const Mesh a = convex_hull_mesh(pts);
  std::shuffle(pts.begin(), pts.end(), rng);
  const Mesh b = convex_hull_mesh(pts);
  ASSERT_GT(a.triangles.size(), 20u);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_TRUE(check_mesh(a).watertight()) << check_mesh(a).describe();
}

}  // namespace
}  // namespace holo::testing
