// The second half of the pipeline on synthetic rooms of every layout over
// several seeds: patches, the watertight shell, interior objects with their
// suggestions, object meshes and the final model, against ground truth.
#include <gtest/gtest.h>

#include <set>

#include "decisions.h"
#include "mesh/mesh_check.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

using Case = SynthCase;

class ShellTest : public ::testing::TestWithParam<Case> {
 protected:
  const RunResult& result() {
    static std::map<std::string, std::shared_ptr<RunResult>> cache;
    const Case& c = GetParam();
    auto& slot = cache[c.layout + std::to_string(c.seed)];
    if (!slot) {
      SynthOptions o;
      o.layout = c.layout;
      o.seed = c.seed;
      slot = std::make_shared<RunResult>(run_synthetic(o));
    }
    return *slot;
  }
};

TEST_P(ShellTest, ShellIsWatertightAndOutward) {
  const auto& r = result();
  const Pipeline& d = *r.pipeline;
  ASSERT_TRUE(r.pipeline->done(Pipeline::stage_index("final")));
  const MeshCheck c = check_mesh(d.get<ShellOut>().mesh);
  EXPECT_TRUE(c.closed) << c.describe();
  EXPECT_TRUE(c.oriented) << c.describe();
  EXPECT_TRUE(c.outward) << c.describe();
  EXPECT_TRUE(d.get<ShellOut>().watertight);
  // The same holds in the scan frame, where it is exported.
  EXPECT_TRUE(check_mesh(d.get<AlignOut>().mesh_to_scan(d.get<ShellOut>().mesh)).watertight());
}

TEST_P(ShellTest, AreaHeightAndVolumeMatchTheTruth) {
  const auto& r = result();
  const ShellOut& s = r.pipeline->get<ShellOut>();
  const GroundTruth& gt = r.room.truth;
  EXPECT_NEAR(s.floor_area, gt.floor_area, 0.03 * gt.floor_area);
  EXPECT_NEAR(s.height, gt.ceiling_height, 0.02);
  EXPECT_NEAR(s.volume, gt.volume, 0.04 * gt.volume);
  EXPECT_NEAR(s.volume, s.floor_area * s.height, 1e-3 * s.volume);  // a prism
}

TEST_P(ShellTest, EveryFaceIsLabelledAndEveryWallIsInTheOutline) {
  const auto& r = result();
  const Pipeline& d = *r.pipeline;
  const Mesh& m = d.get<ShellOut>().mesh;
  ASSERT_EQ(m.triangle_group.size(), m.triangle_count());
  std::set<std::string> walls;
  for (const auto& w : d.get<WallsOut>().walls) walls.insert(w.id);
  std::set<std::string> seen;
  for (uint32_t g : m.triangle_group) {
    const std::string& name = m.group_names.at(g);
    EXPECT_TRUE(name == "floor" || name == "ceiling" || walls.count(name) ||
                name.rfind("gap-", 0) == 0)
        << name;
    seen.insert(name);
  }
  EXPECT_TRUE(seen.count("floor") && seen.count("ceiling"));
  // The synthetic rooms are fully scanned walls: the outline has one edge per true wall.
  EXPECT_EQ(d.get<ShellOut>().polygon.size(), r.room.truth.walls.size());
  for (const auto& id : walls) EXPECT_TRUE(seen.count(id)) << id << " missing from the shell";
}

TEST_P(ShellTest, PatchesCoverWhatTheScanSaw) {
  const auto& r = result();
  const Pipeline& d = *r.pipeline;
  ASSERT_EQ(d.get<PatchesOut>().patches.size(), 2 + d.get<WallsOut>().walls.size());
  for (const Patch& p : d.get<PatchesOut>().patches) {
    EXPECT_FALSE(p.mesh.empty()) << p.id;
    const double coverage = d.get<ShellOut>().cover.at(p.id).coverage;
    EXPECT_GE(coverage, 0.0) << p.id;
    EXPECT_LE(coverage, 1.0) << p.id;
    // Every patch vertex lies on its segment's plane.
    const Segment* s = p.id == "floor"     ? &*d.get<FloorOut>().floor
                       : p.id == "ceiling" ? &*d.get<FloorOut>().ceiling
                                           : nullptr;
    for (const auto& w : d.get<WallsOut>().walls)
      if (w.id == p.id) s = &w;
    ASSERT_NE(s, nullptr);
    for (const Vec3& v : p.mesh.vertices)
      ASSERT_NEAR(s->plane.signed_distance(v.cast<double>()), 0.0, 1e-3) << p.id;
  }
  // The floor is mostly seen; the ceiling has large unseen areas in these rooms.
  const auto& cover = d.get<ShellOut>().cover;
  EXPECT_GT(cover.at("floor").coverage, 0.8);
  EXPECT_LT(cover.at("ceiling").coverage, cover.at("floor").coverage);
}

TEST_P(ShellTest, ObjectsFoundWithTheRightSuggestion) {
  const auto& r = result();
  const Pipeline& d = *r.pipeline;
  std::vector<ObjectHint> found;
  for (const auto& o : d.get<ObjectsOut>().objects) found.push_back(object_in_scan_frame(d, o));
  size_t matched = 0;
  for (const GtObject& g : r.room.truth.objects) {
    const RoomObject* hit = nullptr;
    for (size_t k = 0; k < found.size(); ++k) {
      const Vec3d lo = found[k].bbox_min.array() - 0.15, hi = found[k].bbox_max.array() + 0.15;
      if ((g.centroid.array() >= lo.array()).all() && (g.centroid.array() <= hi.array()).all())
        hit = &d.get<ObjectsOut>().objects[k];
    }
    if (!hit) continue;
    ++matched;
    if (g.kind == "pillar") {
      EXPECT_EQ(hit->kind, ObjectKind::kPillar) << g.id;
      EXPECT_EQ(hit->suggestion, Decision::kKeep) << g.id;
    } else {
      EXPECT_NE(hit->kind, ObjectKind::kPillar) << g.id << " (" << g.what << ")";
      EXPECT_EQ(hit->suggestion, Decision::kDiscard) << g.id;
    }
  }
  EXPECT_GE(double(matched), 0.9 * double(r.room.truth.objects.size()));
  // Nothing else is suggested for keeping: one pillar found per true pillar at most.
  size_t pillars = 0, true_pillars = 0;
  for (const auto& o : d.get<ObjectsOut>().objects) pillars += o.kind == ObjectKind::kPillar;
  for (const auto& g : r.room.truth.objects) true_pillars += g.kind == "pillar";
  EXPECT_EQ(pillars, true_pillars);
}

TEST_P(ShellTest, FinalModelIsTheShellPlusKeptObjects) {
  const auto& r = result();
  const Pipeline& d = *r.pipeline;
  size_t expected = d.get<ShellOut>().mesh.triangle_count();
  const auto& objects = d.get<ObjectsOut>().objects;
  const auto& meshes = d.get<MeshesOut>().meshes;
  ASSERT_EQ(meshes.size(), objects.size());
  for (size_t k = 0; k < objects.size(); ++k)
    if (d.get<FinalOut>().decisions.at(objects[k].id) == Decision::kKeep)
      expected += meshes[k].triangle_count();
  EXPECT_EQ(d.get<FinalOut>().model.triangle_count(), expected);
  for (size_t k = 0; k < objects.size(); ++k) {
    EXPECT_EQ(d.get<FinalOut>().decisions.at(objects[k].id), objects[k].suggestion);
    if (objects[k].kind == ObjectKind::kPillar) {
      EXPECT_TRUE(check_mesh(meshes[k]).closed) << objects[k].id;
    }
  }
}

std::vector<Case> all_cases() {
  std::vector<Case> cs;
  for (const auto& l : synth_layouts())
    for (uint32_t seed : {1u, 2u, 3u}) cs.push_back({l, seed});
  return cs;
}

INSTANTIATE_TEST_SUITE_P(Synthetic, ShellTest, ::testing::ValuesIn(all_cases()), synth_case_name);

}  // namespace
}  // namespace holo::testing
