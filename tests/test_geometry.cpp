// The 2D helpers under the outline and shell stages, on tiny hand-built
// inputs whose answers are known exactly: polygon helpers, triangulation,
// concave outlines, the layout's candidate lines and label placement (the
// room cells have test_room_cells.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <tuple>

#include "error.h"
#include "label_layout.h"
#include "layout/layout_lines.h"
#include "mesh/concave_outline.h"
#include "mesh/triangulate.h"
#include "polygon2d.h"
#include "testing/cell_fixtures.h"
#include "voxel_grid.h"

namespace holo::testing {
namespace {

TEST(Polygon2d, AreaSignFollowsOrientation) {
  const Ring r = rect(0, 0, 2, 3);
  EXPECT_DOUBLE_EQ(signed_area(r), 6.0);
  Ring cw(r.rbegin(), r.rend());
  EXPECT_DOUBLE_EQ(signed_area(cw), -6.0);
  EXPECT_DOUBLE_EQ(signed_area(l_shape()), 12.0);
}

TEST(Polygon2d, PointInRingAndDistances) {
  const Ring l = l_shape();
  EXPECT_TRUE(point_in_ring(l, V2(1, 1)));
  EXPECT_TRUE(point_in_ring(l, V2(1, 3)));
  EXPECT_FALSE(point_in_ring(l, V2(3, 3)));  // the missing quarter
  EXPECT_FALSE(point_in_ring(l, V2(-1, 1)));
  EXPECT_DOUBLE_EQ(distance_to_segment(V2(1, 1), V2(0, 0), V2(2, 0)), 1.0);
  EXPECT_DOUBLE_EQ(distance_to_segment(V2(3, 4), V2(0, 0), V2(0, 0)), 5.0);  // zero length
  EXPECT_DOUBLE_EQ(distance_to_segment(V2(5, 0), V2(0, 0), V2(2, 0)), 3.0);  // past the end
  EXPECT_DOUBLE_EQ(distance_to_ring(l, V2(3, 3)), 1.0);
  EXPECT_DOUBLE_EQ(distance_to_ring(l, V2(1, 1)), 1.0);
}

TEST(Polygon2d, SimplifyAndRemoveCollinearKeepTheCorners) {
  // The square's edges with extra points on them and one 2 mm bump.
  Ring r = {V2(0, 0), V2(1, 0), V2(2, 0.002), V2(3, 0), V2(3, 1.5), V2(3, 3), V2(1.5, 3), V2(0, 3)};
  const Ring s = simplify_ring(r, 0.01);
  EXPECT_EQ(s.size(), 4u);
  EXPECT_NEAR(std::abs(signed_area(s)), 9.0, 1e-9);
  const Ring c = remove_collinear(r, 1e-6);
  EXPECT_EQ(c.size(), 6u);  // the bump and its neighbour stay: they are 1-2 mm off the lines
  EXPECT_EQ(remove_collinear(r, 0.01).size(), 4u);
  EXPECT_EQ(remove_collinear(rect(0, 0, 1, 1), 0.5).size(), 4u);  // a corner is never collinear
}

TEST(Triangulate, ASquareWithAHole) {
  const Triangulation2 t = triangulate_rings({rect(0, 0, 4, 4), rect(1, 1, 3, 3)});
  EXPECT_NEAR(t.area(), 12.0, 1e-9);
  EXPECT_EQ(t.points.size(), 8u);
  for (const auto& tri : t.triangles) {
    const V2 a = t.points[tri[0]], b = t.points[tri[1]], c = t.points[tri[2]];
    EXPECT_GT((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x(), 0.0) << "clockwise";
    const V2 mid = (a + b + c) / 3;
    EXPECT_FALSE(point_in_ring(rect(1, 1, 3, 3), mid)) << "a triangle in the hole";
  }
  // Orientation of the input rings does not matter.
  Ring hole = rect(1, 1, 3, 3);
  std::reverse(hole.begin(), hole.end());
  EXPECT_NEAR(triangulate_rings({rect(0, 0, 4, 4), hole}).area(), 12.0, 1e-9);
  EXPECT_NEAR(triangulate_rings({l_shape()}).area(), 12.0, 1e-9);
}

TEST(ConcaveOutline, AnLShapedFieldOfPoints) {
  std::vector<V2> pts;
  for (double x = 0.02; x < 4; x += 0.05)
    for (double y = 0.02; y < 4; y += 0.05)
      if (point_in_ring(l_shape(), V2(x, y))) pts.emplace_back(x, y);
  const auto rings = concave_outline(pts, 0.1, 0.3);
  ASSERT_GE(rings.size(), 1u);
  // The outline runs through cell centres: a little inside the true edges.
  EXPECT_NEAR(std::abs(signed_area(rings[0])), 12.0, 0.9);
  EXPECT_FALSE(point_in_ring(rings[0], V2(3, 3)));  // the concave corner is followed
  EXPECT_TRUE(point_in_ring(rings[0], V2(1, 3)));
  EXPECT_TRUE(concave_outline({V2(0, 0), V2(1, 0)}, 0.1, 0.3).empty());
}

TEST(ConcaveOutline, TwoIslandsLargestFirst) {
  std::vector<V2> pts;
  for (double x = 0; x < 3; x += 0.05)
    for (double y = 0; y < 3; y += 0.05) pts.emplace_back(x, y);
  for (double x = 5; x < 6; x += 0.05)
    for (double y = 0; y < 1; y += 0.05) pts.emplace_back(x, y);
  const auto rings = concave_outline(pts, 0.1, 0.3);
  ASSERT_EQ(rings.size(), 2u);
  EXPECT_GT(std::abs(signed_area(rings[0])), std::abs(signed_area(rings[1])));
  EXPECT_NEAR(std::abs(signed_area(rings[1])), 1.0, 0.3);
}

TEST(ConcaveOutline, AHoleIsARingOfItsOwnAndEveryRingIsSimple) {
  std::vector<V2> pts;
  // A 4 m square with a 2 m hole; beside it two 1 m squares, diagonal to each other.
  for (double x = 0.025; x < 4; x += 0.05)
    for (double y = 0.025; y < 4; y += 0.05)
      if (!(x > 1 && x < 3 && y > 1 && y < 3)) pts.emplace_back(x, y);
  for (double x = 5.025; x < 7; x += 0.05)
    for (double y = 0.025; y < 2; y += 0.05)
      if ((x < 6) == (y < 1)) pts.emplace_back(x, y);
  const auto rings = concave_outline(pts, 0.1, 0.08);
  ASSERT_EQ(rings.size(), 4u);
  EXPECT_NEAR(std::abs(signed_area(rings[0])), 3.9 * 3.9, 0.05);  // through cell centres
  EXPECT_NEAR(std::abs(signed_area(rings[1])), 2.1 * 2.1, 0.05);  // the hole
  EXPECT_NEAR(std::abs(signed_area(rings[2])), 0.9 * 0.9, 0.02);
  EXPECT_NEAR(std::abs(signed_area(rings[3])), 0.9 * 0.9, 0.02);
  // Each ring is simple: no vertex twice.
  for (const Ring& r : rings)
    for (size_t i = 0; i < r.size(); ++i)
      for (size_t j = i + 1; j < r.size(); ++j) EXPECT_GT((r[i] - r[j]).norm(), 1e-9);
}

TEST(ConcaveOutline, CgalAndPclAgreeOnARoomsFloor) {
  std::vector<V2> pts;
  for (double x = 0.01; x < 4; x += 0.03)
    for (double y = 0.01; y < 4; y += 0.03)
      if (point_in_ring(l_shape(), V2(x, y)) && std::fmod(x * 7 + y * 13, 1.0) > 0.2)
        pts.emplace_back(x, y);
  const auto ours = concave_outline(pts, 0.1, 0.5), pcl = concave_outline_pcl(pts, 0.1, 0.5);
  ASSERT_FALSE(ours.empty());
  ASSERT_FALSE(pcl.empty());
  EXPECT_NEAR(std::abs(signed_area(ours[0])), std::abs(signed_area(pcl[0])), 0.05);
}

TEST(LayoutLines, DominantDirectionsAndEvidenceLines) {
  // Vertical points along two walls of a room turned by 30 degrees, the
  // second seen only in a band above furniture.
  const double a = 30 * 3.14159265358979323846 / 180;
  const V2 u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a));
  std::vector<WallPoint> pts;
  for (double t = 0; t < 4; t += 0.04)
    for (double h = 0.1; h < 2.5; h += 0.1) pts.push_back({t * u, v, h});
  for (double t = 0; t < 3; t += 0.04)
    for (double h = 1.9; h < 2.5; h += 0.1) pts.push_back({4 * u + t * v, -u, h});
  const auto dirs = dominant_directions({}, pts);
  ASSERT_GE(dirs.size(), 2u);
  EXPECT_GT(std::abs(dirs[0].dot(u)), 0.9999);
  EXPECT_GT(std::abs(dirs[1].dot(v)), 0.9999);
  LineOptions o;
  const auto lines = regularize(evidence_lines(pts, dirs, o), dirs, pts, o);
  ASSERT_EQ(lines.size(), 2u);
  for (const LayoutLine& l : lines) {
    const bool first = std::abs(l.dir.dot(u)) > 0.99;
    EXPECT_NEAR(std::abs(l.offset_of(first ? V2(0, 0) : 4 * u)), 0.0, 0.01);
    EXPECT_GT(l.support, first ? 3.5 : 2.5);
  }
}

TEST(LayoutLines, TheRoomsExtentIgnoresStraySurfacesAndReachesItsWalls) {
  // Surfaces near the floor over a 4 x 3 room, a few stray ones 1.5 m out
  // (a spike of floor seen through a door).
  std::vector<V2> low;
  for (double x = 0.02; x < 4; x += 0.04)
    for (double y = 0.02; y < 3; y += 0.04) low.emplace_back(x, y);
  for (int k = 0; k < 20; ++k) low.emplace_back(5.5, 1.5);
  const std::vector<V2> dirs = {V2(1, 0), V2(0, 1)};
  std::vector<ExtentBand> e = room_extent(low, dirs);
  ASSERT_EQ(e.size(), 2u);
  // Band 0 is across direction 0 (its normal (0, 1)): y from 0 to 3.
  EXPECT_NEAR(e[0].lo, 0.0, 0.05);
  EXPECT_NEAR(e[0].hi, 3.0, 0.05);
  EXPECT_NEAR(e[1].lo, -4.0, 0.05);  // x, by its normal (-1, 0): -4 .. 0
  EXPECT_NEAR(e[1].hi, 0.0, 0.05);
  // The footprint's far extent and the bands' ends are both on offer.
  const Ring fp = {V2(0, 0), V2(5.5, 0), V2(5.5, 3), V2(0, 3)};
  size_t at_band = 0;
  for (const LayoutLine& l : footprint_lines(fp, dirs, LineOptions{}, e))
    if (std::abs(l.dir.x()) < 0.1 && std::abs(l.point.x() - 4.0) < 0.05) ++at_band;
  EXPECT_EQ(at_band, 1u);
  // A wall seen (from the wearer's side, up to 2.4 m) on to y = 3.6, past
  // the surfaces near the floor: the room reaches it, with a side there.
  LayoutLine w = seen_from_inside(walls_along(rect(0, 0, 4, 3.6)))[1];  // x = 4, upwards
  w.front = V2(-1, 0);
  w.support = 3.6;
  std::vector<LayoutLine> lines = {w};
  const V2 vp(1, 1);
  extend_to_walls(e, dirs, lines, vp, 1.8);
  EXPECT_NEAR(e[0].hi, 3.6, 0.06);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NEAR(lines[1].point.y(), 3.6, 0.06);
  EXPECT_NEAR(std::abs(lines[1].dir.x()), 1.0, 1e-9);
  // Seen from the far side (the next room's wall): no extension.
  std::vector<ExtentBand> e2 = room_extent(low, dirs);
  lines = {w};
  lines[0].front = V2(1, 0);
  extend_to_walls(e2, dirs, lines, vp, 1.8);
  EXPECT_NEAR(e2[0].hi, 3.0, 0.05);
  EXPECT_EQ(lines.size(), 1u);
}

TEST(LayoutLines, ADoorWidthGapIsFilledAWiderOneIsNot) {
  LayoutLine l;
  l.point = V2(0, 0);
  l.dir = V2(1, 0);
  l.t0 = 0;
  l.seen.assign(100, 1);  // 5 m
  std::vector<WallPoint> pts;
  for (double t = 0; t < 5; t += 0.03)
    if (t < 1 || (t > 2 && t < 2.5) || t > 4) pts.push_back({V2(t, 0), V2(0, 1), 1.0});
  LineOptions o;
  const auto lines = regularize({l}, {V2(1, 0)}, pts, o);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NEAR(lines[0].seen_share(1.05, 1.95), 1.0, 1e-9);  // 1 m: a door, filled
  EXPECT_NEAR(lines[0].seen_share(2.55, 3.95), 0.0, 1e-9);  // 1.5 m: an opening, not
}

// Voxels are numbered in the order of their cells (x, then y, then z), each
// point its cell's number, whether the grid is coarse (a table of cells) or
// fine (a sort of the points): downstream stages depend on that order.
TEST(VoxelGrid, AssignmentNumbersTheCellsInOrderCoarseOrFine) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-4, 6);
  std::vector<Vec3> pts(20000);
  for (Vec3& p : pts) p = Vec3(u(rng), 0.3f * u(rng), u(rng));
  for (float leaf : {0.1f, 0.002f}) {
    std::map<std::tuple<long, long, long>, uint32_t> cells;
    const float inv = 1.0f / leaf;  // as voxel_key scales
    auto cell = [&](const Vec3& p) {
      return std::tuple<long, long, long>(long(std::floor(p.x() * inv)),
                                          long(std::floor(p.y() * inv)),
                                          long(std::floor(p.z() * inv)));
    };
    for (const Vec3& p : pts) cells[cell(p)] = 0;
    uint32_t n = 0;
    for (auto& [c, id] : cells) id = n++;
    size_t count = 0;
    const std::vector<uint32_t> vox = voxel_assignment(pts, leaf, &count);
    EXPECT_EQ(count, cells.size()) << leaf;
    for (size_t i = 0; i < pts.size(); ++i) ASSERT_EQ(vox[i], cells[cell(pts[i])]) << leaf;
    std::vector<uint64_t> keys(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) keys[i] = voxel_key(pts[i], inv);
    EXPECT_EQ(voxel_numbers(keys), vox) << leaf;  // from keys made elsewhere: the same
  }
}

// Every point's voxel's lowest point index (the weld's merge target), on
// grids coarse and fine and with many points to a cell (the in-place sort's
// buckets of every size; points repeated exactly, as on a HoloLens seam).
TEST(VoxelGrid, FirstPointIsTheLowestIndexInEachVoxel) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-3, 5);
  std::vector<Vec3> pts(30000);
  for (size_t i = 0; i < pts.size(); ++i)
    pts[i] = i % 3 == 2 ? pts[i / 2] : Vec3(u(rng), 0.5f * u(rng), u(rng));
  for (float leaf : {1.0f, 0.05f, 0.0005f}) {
    const float inv = 1.0f / leaf;
    std::map<uint64_t, uint32_t> lowest;
    for (uint32_t i = 0; i < pts.size(); ++i) lowest.emplace(voxel_key(pts[i], inv), i);
    const std::vector<uint32_t> first = voxel_first_point(pts, leaf);
    ASSERT_EQ(first.size(), pts.size());
    for (size_t i = 0; i < pts.size(); ++i)
      ASSERT_EQ(first[i], lowest.at(voxel_key(pts[i], inv))) << leaf << " point " << i;
  }
}

}  // namespace
}  // namespace holo::testing

namespace holo {
namespace {

// Labels: the most important takes its place, a second one there moves off
// along its `away` (half its extent, then one), an obstacle is kept clear, and
// one with no room left is dropped.
TEST(LabelLayout, LabelsMoveOffEachOtherAndObstaclesOrAreDropped) {
  const Eigen::Vector2d size(40, 10), down(0, 1);
  const std::vector<LabelWish> wishes = {
      {{100, 100}, size, down, 1}, {{100, 100}, size, down, 2}, {{100, 100}, size, {0, 0}, 0}};
  const auto placed = place_labels(wishes, {}, 1);
  ASSERT_TRUE(placed[1]);
  EXPECT_EQ(placed[1]->y0, 95);  // the longer wall's, where it wanted to be
  ASSERT_TRUE(placed[0]);
  EXPECT_EQ(placed[0]->y0, 105);  // half its height down: clear of it
  EXPECT_FALSE(placed[2]);        // may not move: no room
  for (size_t i = 0; i < 2; ++i)
    for (size_t j = i + 1; j < 2; ++j) EXPECT_FALSE(placed[i]->overlaps(*placed[j]));
  const LabelBox handle = box_at({100, 100}, {8, 8});
  const auto around = place_labels({wishes[0]}, {handle}, 1);
  ASSERT_TRUE(around[0]);
  EXPECT_FALSE(around[0]->overlaps(handle));
  const auto none = place_labels({wishes[0]}, {box_at({100, 100}, {100, 100})}, 1);
  EXPECT_FALSE(none[0]);
}

}  // namespace
}  // namespace holo
