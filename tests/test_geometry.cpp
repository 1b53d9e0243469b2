// The 2D helpers under the outline and shell stages, on tiny hand-built
// inputs whose answers are known exactly: polygon helpers, triangulation,
// concave outlines and the room polygon from wall lines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "error.h"
#include "mesh/concave_outline.h"
#include "mesh/room_polygon.h"
#include "mesh/triangulate.h"
#include "polygon2d.h"

namespace holo::testing {
namespace {

Ring rect(double x0, double y0, double x1, double y1) {
  return {V2(x0, y0), V2(x1, y0), V2(x1, y1), V2(x0, y1)};
}

// An L: a 4 x 4 square without its 2 x 2 top-right quarter (area 12).
Ring l_shape() {
  return {V2(0, 0), V2(4, 0), V2(4, 2), V2(2, 2), V2(2, 4), V2(0, 4)};
}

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

const RoomPolygonOptions kOptions{0.05, 0.15, 0.5, 0.3};

// Wall lines along the edges of a ring (id wall-1 ... in order).
std::vector<WallLine> walls_along(const Ring& r, std::vector<size_t> skip = {}) {
  std::vector<WallLine> w;
  for (size_t i = 0; i < r.size(); ++i) {
    if (std::find(skip.begin(), skip.end(), i) != skip.end()) continue;
    const V2 a = r[i], b = r[(i + 1) % r.size()];
    w.push_back({"wall-" + std::to_string(i + 1), (a + b) / 2, (b - a).normalized()});
  }
  return w;
}

// The footprint as a scan sees it: a few centimetres inside the walls.
Ring shrunk(const Ring& r, double by) {
  Ring out;
  for (size_t i = 0; i < r.size(); ++i) {
    const V2 p = r[(i + r.size() - 1) % r.size()], q = r[i], n = r[(i + 1) % r.size()];
    auto inward = [](V2 d) { return V2(-d.y(), d.x()).normalized(); };  // left of a CCW edge
    const V2 u = inward(q - p), v = inward(n - q);
    const V2 bis = (u + v).normalized();
    out.push_back(q + bis * (by / std::max(0.2, bis.dot(u))));
  }
  return out;
}

TEST(RoomPolygon, FourWallsMakeTheRectangle) {
  const Ring room = rect(0, 0, 4, 3);
  const RoomPolygon rp = room_polygon(walls_along(room), shrunk(room, 0.05), kOptions);
  ASSERT_EQ(rp.polygon.size(), 4u);
  EXPECT_NEAR(signed_area(rp.polygon), 12.0, 1e-6);  // counter-clockwise, on the wall lines
  for (const V2& c : rp.polygon) EXPECT_NEAR(distance_to_ring(room, c), 0.0, 1e-6);
  std::vector<std::string> labels = rp.labels;
  std::sort(labels.begin(), labels.end());
  EXPECT_EQ(labels, (std::vector<std::string>{"wall-1", "wall-2", "wall-3", "wall-4"}));
  EXPECT_TRUE(rp.gaps.empty());
  EXPECT_GE(rp.cells, rp.cells_kept);
  EXPECT_EQ(rp.cells_kept, 1u);
}

TEST(RoomPolygon, TheLShapeKeepsItsSixCorners) {
  const Ring room = l_shape();
  const RoomPolygon rp = room_polygon(walls_along(room), shrunk(room, 0.05), kOptions);
  EXPECT_EQ(rp.polygon.size(), 6u);
  EXPECT_NEAR(signed_area(rp.polygon), 12.0, 1e-6);
  EXPECT_FALSE(point_in_ring(rp.polygon, V2(3, 3)));
}

TEST(RoomPolygon, AMissingWallBecomesAGapWallAlongTheFootprint) {
  const Ring room = rect(0, 0, 4, 3);
  const RoomPolygon rp = room_polygon(walls_along(room, {1}), shrunk(room, 0.05), kOptions);
  EXPECT_EQ(rp.gaps.size(), 1u);
  EXPECT_NE(std::find(rp.labels.begin(), rp.labels.end(), "gap-1"), rp.labels.end());
  EXPECT_EQ(std::find(rp.labels.begin(), rp.labels.end(), "wall-2"), rp.labels.end());
  // The gap wall follows the footprint, 5 cm inside the true wall.
  EXPECT_NEAR(signed_area(rp.polygon), 12.0 - 0.05 * 3, 0.05);
}

TEST(RoomPolygon, NoFootprintIsAnError) {
  EXPECT_THROW(room_polygon(walls_along(rect(0, 0, 1, 1)), {}, kOptions), Error);
}

}  // namespace
}  // namespace holo::testing
