// The room cells (core/layout/room_cells.*) phase by phase on tiny inputs
// whose answers are known: the covering raster, the sight marking (shadows,
// enclosure, the wearer's sight, parting), the labelling (cut and moves)
// through choose_rooms, and the outline's tidying.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "error.h"
#include "layout/cell_raster.h"
#include "layout/cell_sight.h"
#include "layout/room_cells.h"
#include "layout/room_shape.h"
#include "testing/cell_fixtures.h"

namespace holo::testing {
namespace {

const CellOptions kCells;

// The covering raster: a pixel is covered where the footprint (grown by the
// margin) is; a cell's cover is its pixels' mean; a shadow uncovers, an
// enclosed pixel counts for enclosed_cover.
TEST(CellRaster, CoverIsTheShareOfPixelsInTheGrownFootprint) {
  const Ring fp = rect(0, 0, 2, 1);
  const Raster none = rasterize(fp, V2(-1, -1), V2(3, 2), 0.1, 0.0);
  EXPECT_NEAR(cover_of(rect(0, 0, 2, 1), none), 1.0, 1e-9);
  EXPECT_NEAR(cover_of(rect(0, 0, 2, 2), none), 0.5, 0.03);  // half of it on the footprint
  EXPECT_NEAR(cover_of(rect(2.05, 0, 2.25, 1), none), 0.0, 1e-9);
  const Raster grown = rasterize(fp, V2(-1, -1), V2(3, 2), 0.1, 0.2);
  EXPECT_NEAR(cover_of(rect(2.0, 0, 2.2, 1), grown), 1.0, 1e-9);  // within the margin
  EXPECT_NEAR(cover_of(rect(2.3, 0, 2.5, 1), grown), 0.0, 1e-9);
  // Thinner than a pixel: the value at its centre.
  EXPECT_NEAR(cover_of(rect(1.0, 0.5, 1.01, 0.51), grown), 1.0, 1e-9);
  Raster marked = none;
  marked.shadow.assign(marked.in.size(), 0);
  marked.enclosed.assign(marked.in.size(), 0);
  marked.enclosed_cover = 0.6;
  for (int j = 0; j < marked.ny; ++j)
    for (int i = 0; i < marked.nx; ++i) {
      const V2 c = marked.centre(i, j);
      if (c.x() > 1) marked.shadow[size_t(j * marked.nx + i)] = 1;  // right half behind a wall
      if (c.x() < 0) marked.enclosed[size_t(j * marked.nx + i)] = 1;
    }
  EXPECT_NEAR(cover_of(rect(0, 0, 2, 1), marked), 0.5, 0.03);
  EXPECT_NEAR(cover_of(rect(-1, 0, 0, 1), marked), 0.6, 1e-9);
}

// The surfaces near the floor (their outline, holes among its rings) keep the
// footprint's cover whole; elsewhere on the footprint it counts for
// overhead_cover, but only behind a low line seen over (Raster::over).
TEST(CellRaster, FootprintWithoutFeetCountsOnlyWhereItWasSeenOver) {
  const Ring fp = rect(0, 0, 4, 1);
  Raster r = rasterize(fp, V2(-1, -1), V2(5, 2), 0.1, 0.0);
  mark_feet(r, {rect(0, 0, 3, 1), rect(1, 0.2, 1.6, 0.8)}, 0.1, 0.3);  // a hole at x 1..1.6
  EXPECT_NEAR(cover_of(rect(3.2, 0, 4, 1), r), 1.0, 1e-9);             // not seen over: whole
  r.over.assign(r.in.size(), 1);
  EXPECT_NEAR(cover_of(rect(0, 0, 0.9, 1), r), 1.0, 1e-9);
  EXPECT_NEAR(cover_of(rect(1.2, 0.4, 1.4, 0.6), r), 0.3, 1e-9);  // in the hole
  EXPECT_NEAR(cover_of(rect(2.9, 0, 3.1, 1), r), 1.0, 1e-9);      // within the margin
  EXPECT_NEAR(cover_of(rect(3.2, 0, 4, 1), r), 0.3, 1e-9);
  EXPECT_NEAR(cover_of(rect(4.2, 0, 4.5, 1), r), 0.0, 1e-9);  // off the footprint
  // overhead_cover 1 (the rule off): nothing marked.
  Raster off = rasterize(fp, V2(-1, -1), V2(5, 2), 0.1, 0.0);
  mark_feet(off, {rect(0, 0, 3, 1)}, 0.1, 1.0);
  EXPECT_TRUE(off.feet.empty());
}

TEST(CellRaster, AHugeBoxGetsCoarserPixelsNotGigabytes) {
  const Ring fp = rect(0, 0, 10000, 10000);
  const Raster r = rasterize(fp, V2(0, 0), V2(10000, 10000), 0.05, 0.0);
  EXPECT_LE(double(r.nx) * double(r.ny), kMaxRasterPixels * 1.01);
  EXPECT_NEAR(cover_of(rect(10, 10, 9000, 9000), r), 1.0, 1e-9);
}

// A 4 x 3 room with walls seen from inside above the eyes, the wearer at (1, 1).
std::vector<LayoutLine> seen_room() {
  return seen_from_inside(walls_along(rect(0, 0, 4, 3)));
}

TEST(CellSight, AWallAboveTheEyesHidesWhatIsBehindItFromTheWearer) {
  const std::vector<LayoutLine> lines = seen_room();
  const Ring fp = rect(0, 0, 4, 3);
  const Sight sight(lines, kCells, V2(1, 1), {}, fp);
  EXPECT_TRUE(sight.in_sight(V2(3, 2)));
  EXPECT_FALSE(sight.in_sight(V2(5, 1)));  // past the right wall (x = 4)
  // A low wall (furniture) is looked over.
  std::vector<LayoutLine> low = lines;
  low[1].top = 1.0;
  EXPECT_TRUE(Sight(low, kCells, V2(1, 1), {}, fp).in_sight(V2(5, 1)));
  // Without a viewpoint nothing is in sight.
  EXPECT_FALSE(Sight(lines, kCells, std::nullopt, {}, fp).in_sight(V2(3, 2)));
}

TEST(CellSight, TheFloorSeenBehindAWallIsShadowedUpToTheShadowDepth) {
  const std::vector<LayoutLine> lines = seen_room();
  const Ring fp = rect(0, 0, 9, 3);  // the footprint runs on 5 m past the right wall
  Raster ras = rasterize(fp, V2(-1, -1), V2(10, 4), 0.1, 0.0);
  CellOptions o = kCells;
  o.shadow_depth = 3.0;
  Sight(lines, o, V2(1, 1), {}, fp).mark_shadows(ras);
  EXPECT_NEAR(cover_of(rect(0, 0, 4, 3), ras), 1.0, 1e-9);      // the room: in front
  EXPECT_NEAR(cover_of(rect(4.2, 0, 6.9, 3), ras), 0.0, 1e-9);  // behind, within 3 m
  EXPECT_NEAR(cover_of(rect(7.2, 0, 9, 3), ras), 1.0, 1e-9);    // beyond the depth
  // No viewpoint, no shadows.
  Raster plain = rasterize(fp, V2(-1, -1), V2(10, 4), 0.1, 0.0);
  Sight(lines, o, std::nullopt, {}, fp).mark_shadows(plain);
  EXPECT_NEAR(cover_of(rect(4.2, 0, 6.9, 3), plain), 1.0, 1e-9);
}

TEST(CellSight, BetweenTwoWallsFacingEachOtherIsEnclosedBesideOneItIsNot) {
  std::vector<LayoutLine> lines = seen_room();
  const Ring fp = rect(0, 0, 4, 3);
  EXPECT_TRUE(Sight(lines, kCells, V2(1, 1), {}, fp).enclosed(V2(2, 1.5)));
  // Only the bottom wall (y = 0): nothing faces it.
  const std::vector<LayoutLine> one = {lines[0]};
  EXPECT_FALSE(Sight(one, kCells, V2(1, 1), {}, fp).enclosed(V2(2, 1.5)));
  // Past the right wall and the seen ends of the two facing it: not enclosed.
  EXPECT_FALSE(Sight(lines, kCells, V2(1, 1), {}, fp).enclosed(V2(6, 1.5)));
}

TEST(CellSight, AWallTheWearerWalkedPastPartsAcrossADoorsGap) {
  // The wall at x = 4, seen only from the room's side (front -x), the scan
  // started 2 m beyond it: the wearer walked past it, through its door, into
  // the room. Seen along y 0-1 and 2-3: the 1 m gap (the door, narrower than
  // the widest door) parts too.
  std::vector<LayoutLine> lines = seen_room();
  LayoutLine& w = lines[1];  // x = 4, t = y
  for (size_t k = 0; k < w.seen.size(); ++k) {
    const double y = (double(k) + 0.5) * w.step;
    w.seen[k] = y < 1 || y > 2;
  }
  const Ring fp = rect(0, 0, 8, 3);
  const Sight past(lines, kCells, V2(6, 1), {}, fp);
  EXPECT_NEAR(past.parting_share(1, 0, 3), 1.0, 1e-9);
  // Started on its seen side (the wearer at x = 3), it parts nothing.
  const Sight before(lines, kCells, V2(3, 1), {}, fp);
  EXPECT_NEAR(before.parting_share(1, 0, 3), 0.0, 1e-9);
  // A gap wider than the widest door stays open.
  CellOptions narrow = kCells;
  narrow.widest_door = 0.5;
  EXPECT_LT(Sight(lines, narrow, V2(6, 1), {}, fp).parting_share(1, 0, 3), 0.8);
}

TEST(RoomShapeTidy, AShallowKinkGoesACornerDoesNot) {
  RoomShape s;
  s.polygon = {V2(0, 0), V2(2, 0.01), V2(4, 0), V2(4, 3), V2(0, 3)};  // 1 cm kink on the bottom
  s.line = {0, 1, 2, 3, 4};
  straighten(s, 4, 0.03);
  EXPECT_EQ(s.polygon.size(), 4u);
  EXPECT_EQ(s.line[0], 0);  // the longer part's line (equal: the first)
  RoomShape step;
  step.polygon = {V2(0, 0), V2(2, 0.2), V2(4, 0), V2(4, 3), V2(0, 3)};  // 20 cm: a real corner
  step.line = {0, 1, 2, 3, 4};
  straighten(step, 4, 0.03);
  EXPECT_EQ(step.polygon.size(), 5u);
}

TEST(RoomCells, FourSeenWallsMakeTheRectangle) {
  const Ring room = rect(0, 0, 4, 3);
  const CellRooms cr = choose_rooms(walls_along(room), shrunk(room, 0.05), kCells);
  ASSERT_EQ(cr.rooms.size(), 1u);
  const RoomShape& s = cr.rooms[0];
  ASSERT_EQ(s.polygon.size(), 4u);
  EXPECT_NEAR(signed_area(s.polygon), 12.0, 1e-6);  // counter-clockwise, on the wall lines
  for (const V2& c : s.polygon) EXPECT_NEAR(distance_to_ring(room, c), 0.0, 1e-6);
  for (int l : s.line) EXPECT_GE(l, 0);  // every edge on a wall line
  EXPECT_EQ(cr.inside, 1u);
}

TEST(RoomCells, TheLShapeKeepsItsSixCorners) {
  const Ring room = l_shape();
  const CellRooms cr = choose_rooms(walls_along(room), shrunk(room, 0.05), kCells);
  ASSERT_EQ(cr.rooms.size(), 1u);
  EXPECT_EQ(cr.rooms[0].polygon.size(), 6u);
  EXPECT_NEAR(cr.rooms[0].area, 12.0, 1e-6);
  EXPECT_FALSE(point_in_ring(cr.rooms[0].polygon, V2(3, 3)));
}

TEST(RoomCells, AWallNeverSeenIsTheStraightContinuationNotAZigzag) {
  // The right wall was never seen: only the footprint (jagged, 5-20 cm inside
  // it) says where the room ends. The outline stays a rectangle.
  const Ring room = rect(0, 0, 4, 3);
  std::vector<LayoutLine> lines = walls_along(room, {1});
  const Ring fp = {V2(0.05, 0.05), V2(3.9, 0.05),  V2(3.8, 1.0),
                   V2(3.95, 1.6),  V2(3.85, 2.95), V2(0.05, 2.95)};
  for (double x : {3.8, 3.85, 3.9, 3.95}) {  // a line along each jag of the footprint
    LayoutLine l;
    l.point = V2(x, 0);
    l.dir = V2(0, 1);
    lines.push_back(l);
  }
  const CellRooms cr = choose_rooms(lines, fp, kCells);
  ASSERT_EQ(cr.rooms.size(), 1u);
  EXPECT_EQ(cr.rooms[0].polygon.size(), 4u);
  EXPECT_NEAR(cr.rooms[0].area, 12.0, 0.6);
}

TEST(RoomCells, AWallSeenUpToTheCeilingPartsTwoRoomsACounterFrontDoesNot) {
  // Two 3 x 3 rooms side by side, the wall between them seen up to the ceiling.
  std::vector<LayoutLine> lines = walls_along(rect(0, 0, 6, 3));
  LayoutLine mid = walls_along(rect(3, 0, 3.1, 3))[3];  // x = 3, seen along its length
  lines.push_back(mid);
  const Ring both = shrunk(rect(0, 0, 6, 3), 0.05);
  const CellRooms parted = choose_rooms(lines, both, kCells);
  ASSERT_EQ(parted.rooms.size(), 2u);
  EXPECT_NEAR(parted.rooms[0].area, 9.0, 1e-6);
  EXPECT_NEAR(parted.rooms[1].area, 9.0, 1e-6);
  // Asked to be seen high along more than all of it (layout.parting_share): one room.
  CellOptions strict = kCells;
  strict.parting_share = 1.01;
  EXPECT_EQ(choose_rooms(lines, both, strict).rooms.size(), 1u);
  // Seen only low (a counter front): one room.
  lines.back().high.assign(lines.back().high.size(), 0);
  const CellRooms one = choose_rooms(lines, both, kCells);
  ASSERT_EQ(one.rooms.size(), 1u);
  EXPECT_NEAR(one.rooms[0].area, 18.0, 1e-6);
  EXPECT_EQ(one.rooms[0].polygon.size(), 4u);
}

TEST(RoomCells, WhatIsSeenBehindAWallFromTheWearersSideStaysOutside) {
  // A 4 x 3 room; through a door in its right wall (x = 4, the door's gap
  // filled) the scan saw a corridor, 2 m wide, out to x = 6.
  const Ring room = rect(0, 0, 4, 3);
  const Ring fp = {V2(0.05, 0.05), V2(3.95, 0.05), V2(3.95, 0.5),  V2(6, 0.5),
                   V2(6, 2.5),     V2(3.95, 2.5),  V2(3.95, 2.95), V2(0.05, 2.95)};
  std::vector<LayoutLine> lines = seen_from_inside(walls_along(room, {}, false));
  for (const V2& at : {V2(6, 0), V2(0, 0.5), V2(0, 2.5)}) {  // the corridor's sides
    LayoutLine l;
    l.point = at;
    l.dir = at.x() > 0 ? V2(0, 1) : V2(1, 0);
    lines.push_back(l);
  }
  const CellRooms out = choose_rooms(lines, fp, kCells, V2(2, 1.5));
  ASSERT_EQ(out.rooms.size(), 1u);
  EXPECT_NEAR(out.rooms[0].area, 12.0, 1e-6);
  EXPECT_EQ(out.rooms[0].polygon.size(), 4u);
  // Without a viewpoint (a scan from elsewhere) the corridor is room.
  const CellRooms open = choose_rooms(lines, fp, kCells);
  EXPECT_GT(open.rooms[0].area, 14.0);
  // A wall seen only below the eyes (a counter) was looked over: no shadow.
  lines[1].top = 1.0;
  EXPECT_GT(choose_rooms(lines, fp, kCells, V2(2, 1.5)).rooms[0].area, 14.0);
  // A room beyond, behind a wall of its own facing it: a room, not a shadow.
  lines[1].top = 2.4;
  LayoutLine own = seen_from_inside(walls_along(rect(4.2, 0, 6, 3)))[3];  // x = 4.2, facing +x
  lines.push_back(own);
  const Ring both = {V2(0.05, 0.05), V2(5.95, 0.05), V2(5.95, 2.95), V2(0.05, 2.95)};
  const CellRooms two = choose_rooms(lines, both, kCells, V2(2, 1.5));
  double total = 0;
  for (const RoomShape& r : two.rooms) total += r.area;
  EXPECT_GT(total, 16.0);
}

TEST(RoomCells, AWallTheWearerWalkedPastPartsTheRoomBeyondAtItsDoor) {
  // A 4 x 3 room and a 3 x 3 room beyond its right wall (x = 4). The wearer
  // started in the first, went through the door (1.4 m, y 0.8 .. 2.2) and saw
  // the wall only from the far side, up to 2.1 m (not near the ceiling).
  const Ring both = rect(0, 0, 7, 3);
  std::vector<LayoutLine> lines = seen_from_inside(walls_along(both, {}, false));
  LayoutLine mid = walls_along(rect(4, 0, 4.1, 3), {}, false)[3];  // x = 4, from (4, 3) down
  mid.point = V2(4, 0);
  mid.dir = V2(0, 1);
  std::fill(mid.seen.begin() + 16, mid.seen.begin() + 44, 0);  // the door
  mid.front = V2(1, 0);                                        // seen from the room beyond
  mid.top = 2.1;
  lines.push_back(mid);
  const Ring fp = shrunk(both, 0.05);
  const CellRooms parted = choose_rooms(lines, fp, kCells, V2(2, 1.5));
  ASSERT_EQ(parted.rooms.size(), 2u);
  EXPECT_NEAR(parted.rooms[0].area, 12.0, 1e-6);
  EXPECT_NEAR(parted.rooms[1].area, 9.0, 1e-6);
  EXPECT_EQ(parted.rooms[0].polygon.size(), 4u);
  // Without a viewpoint (a scan from elsewhere), one space.
  EXPECT_EQ(choose_rooms(lines, fp, kCells).rooms.size(), 1u);
  // The head 0.3 m behind it (leaning over furniture whose front it is):
  // which side it was seen from says nothing, one space.
  EXPECT_EQ(choose_rooms(lines, fp, kCells, V2(3.7, 1.5)).rooms.size(), 1u);
  // Seen only below the eyes (a counter's back): looked over, one space.
  lines.back().top = 1.2;
  EXPECT_EQ(choose_rooms(lines, fp, kCells, V2(2, 1.5)).rooms.size(), 1u);
  // An opening wider than any door (2.4 m): an open plan, one space.
  lines.back().top = 2.1;
  std::fill(lines.back().seen.begin() + 6, lines.back().seen.begin() + 54, 0);
  EXPECT_EQ(choose_rooms(lines, fp, kCells, V2(2, 1.5)).rooms.size(), 1u);
}

TEST(RoomCells, TheFarEndBetweenTwoWallsFacingEachOtherIsRoomThoughUnseen) {
  // A 4 x 3 room: the right wall seen its whole length, the left wall only in
  // its lower half, facing each other; nothing at all seen in the upper left
  // (no floor, no wall), the top never seen. A person draws the rectangle.
  const Ring room = rect(0, 0, 4, 3);
  std::vector<LayoutLine> lines = seen_from_inside(walls_along(room, {2}));
  lines[2].seen.assign(lines[2].seen.size(), 0);  // the left wall (from (0, 3) down)...
  std::fill(lines[2].seen.begin() + 30, lines[2].seen.end(), 1);  // ...seen below y = 1.5
  lines[2].support = 1.5;
  const Ring fp = {V2(0.05, 0.05), V2(3.95, 0.05), V2(3.95, 2.95),
                   V2(2, 2.95),    V2(2, 1.5),     V2(0.05, 1.5)};
  for (const auto& [at, dir] : {std::pair{V2(0, 3), V2(1, 0)}, std::pair{V2(2, 0), V2(0, 1)},
                                std::pair{V2(0, 1.5), V2(1, 0)}}) {  // the footprint's sides
    LayoutLine l;
    l.point = at;
    l.dir = dir;
    lines.push_back(l);
  }
  const CellRooms cr = choose_rooms(lines, fp, kCells, V2(2, 1));
  ASSERT_EQ(cr.rooms.size(), 1u);
  EXPECT_EQ(cr.rooms[0].polygon.size(), 4u);
  EXPECT_NEAR(cr.rooms[0].area, 12.0, 1e-6);
  // Without the side they were seen from, the unseen quarter stays out.
  for (LayoutLine& l : lines) l.front = V2(0, 0);
  EXPECT_NEAR(choose_rooms(lines, fp, kCells, V2(2, 1)).rooms[0].area, 9.0, 1e-6);
}

TEST(RoomCells, TheUnseenCornerBetweenTwoSidesNeverSeenIsRoom) {
  // A 4 x 3 room: the bottom and left walls seen, the top and right never;
  // no floor seen in its top right corner (x > 2.5, y > 1.8: a bite of
  // 1.8 m2 the alpha shape took). Where the scan saw the room (its extent
  // bands) says 4 x 3: a person draws the rectangle.
  const Ring room = rect(0, 0, 4, 3);
  std::vector<LayoutLine> lines = seen_from_inside(walls_along(room, {1, 2}));
  const Ring fp = {V2(0.05, 0.05), V2(3.95, 0.05), V2(3.95, 1.8),
                   V2(2.5, 1.8),   V2(2.5, 2.95),  V2(0.05, 2.95)};
  for (const auto& [at, dir] : {std::pair{V2(4, 0), V2(0, 1)}, std::pair{V2(0, 3), V2(1, 0)},
                                std::pair{V2(2.5, 0), V2(0, 1)}, std::pair{V2(0, 1.8), V2(1, 0)}}) {
    LayoutLine l;  // the footprint's sides, and the bands' ends
    l.point = at;
    l.dir = dir;
    lines.push_back(l);
  }
  const std::vector<ExtentBand> extent = {{V2(1, 0), 0, 4}, {V2(0, 1), 0, 3}};
  const CellRooms cr = choose_rooms(lines, fp, kCells, V2(1, 1), extent);
  ASSERT_EQ(cr.rooms.size(), 1u);
  EXPECT_EQ(cr.rooms[0].polygon.size(), 4u);
  EXPECT_NEAR(cr.rooms[0].area, 12.0, 1e-6);
  // Without the bands, or without a viewpoint (the box is the wearer's room:
  // no telling without one), the bite stays out.
  EXPECT_NEAR(choose_rooms(lines, fp, kCells, V2(1, 1)).rooms[0].area, 10.2, 1e-6);
  EXPECT_NEAR(choose_rooms(lines, fp, kCells, std::nullopt, extent).rooms[0].area, 10.2, 1e-6);
  // Past a wall seen above the eyes from where the wearer stood (x = 2.5,
  // for y > 1.8: the corner is another room's), the box is no room.
  LayoutLine wall =
      seen_from_inside(walls_along(rect(2.5, 1.8, 4, 3)))[3];  // x = 2.5, from y = 3 down
  wall.front = V2(-1, 0);                                      // seen from the wearer's side
  lines.push_back(wall);
  EXPECT_NEAR(choose_rooms(lines, fp, kCells, V2(1, 1), extent).rooms[0].area, 10.2, 1e-6);
}

// A line from a to b, seen (low) where `seen` says, per 5 cm step.
LayoutLine line_seen(V2 a, V2 b, const std::function<bool(double)>& seen) {
  LayoutLine l;
  l.point = a;
  l.dir = (b - a).normalized();
  l.t0 = 0;
  const size_t n = size_t(std::round((b - a).norm() / l.step));
  for (size_t k = 0; k < n; ++k) l.seen.push_back(seen((double(k) + 0.5) * l.step) ? 1 : 0);
  l.high.assign(n, 0);
  return l;
}

TEST(RoomCells, TheHallBeforeABoothIsNotTheBooth) {
  // A 4 x 4 booth (x 0..4, y 0..4), its three walls seen, open at y = 0 onto
  // a hall (x -4..8, y -6..0) whose floor was seen all over but whose only
  // walls seen are the runs of the booth's front line beside the mouth.
  std::vector<LayoutLine> lines = {
      line_seen(V2(0, 0), V2(0, 4), [](double) { return true; }),
      line_seen(V2(0, 4), V2(4, 4), [](double) { return true; }),
      line_seen(V2(4, 4), V2(4, 0), [](double) { return true; }),
      line_seen(V2(-4, 0), V2(8, 0), [](double t) { return t < 4 || t > 8; }),
      line_seen(V2(-4, -6), V2(-4, 0), [](double) { return false; }),
      line_seen(V2(-4, -6), V2(8, -6), [](double) { return false; }),
      line_seen(V2(8, -6), V2(8, 0), [](double) { return false; })};
  const Ring fp = {V2(-3.95, -5.95), V2(7.95, -5.95), V2(7.95, -0.05), V2(3.95, -0.05),
                   V2(3.95, 3.95),   V2(0.05, 3.95),  V2(0.05, -0.05), V2(-3.95, -0.05)};
  const CellRooms booth = choose_rooms(lines, fp, kCells, V2(2, -0.5));
  ASSERT_EQ(booth.rooms.size(), 1u);
  EXPECT_NEAR(booth.rooms[0].area, 16.0, 1e-6);
  EXPECT_EQ(booth.rooms[0].polygon.size(), 4u);
  // Turned 37 degrees about a point far off (the cells know no axes): the same booth.
  const double c = std::cos(37 * std::numbers::pi / 180),
               sn = std::sin(37 * std::numbers::pi / 180);
  auto turn = [&](const V2& p) {
    return V2(c * p.x() - sn * p.y() + 40, sn * p.x() + c * p.y() - 25);
  };
  std::vector<LayoutLine> turned = lines;
  for (LayoutLine& l : turned) {
    l.point = turn(l.point);
    l.dir = V2(c * l.dir.x() - sn * l.dir.y(), sn * l.dir.x() + c * l.dir.y());
  }
  Ring turned_fp;
  for (const V2& p : fp) turned_fp.push_back(turn(p));
  const CellRooms again = choose_rooms(turned, turned_fp, kCells, turn(V2(2, -0.5)));
  ASSERT_EQ(again.rooms.size(), 1u);
  EXPECT_NEAR(again.rooms[0].area, 16.0, 1e-6);
  EXPECT_EQ(again.rooms[0].polygon.size(), 4u);
  for (const V2& p : again.rooms[0].polygon)
    EXPECT_NEAR(
        distance_to_ring({turn(V2(0, 0)), turn(V2(4, 0)), turn(V2(4, 4)), turn(V2(0, 4))}, p), 0.0,
        1e-6);
  // The rule off (layout.beyond_walled 0): the hall is room too.
  CellOptions off = kCells;
  off.beyond_walled = 0;
  EXPECT_NEAR(choose_rooms(lines, fp, off, V2(2, -0.5)).rooms[0].area, 88.0, 1e-6);
  // A hall walled all round is a room the booth opens onto: both stay.
  for (size_t i = 4; i < 7; ++i) lines[i].seen.assign(lines[i].seen.size(), 1);
  EXPECT_NEAR(choose_rooms(lines, fp, kCells, V2(2, -0.5)).rooms[0].area, 88.0, 1e-6);
  // No wall seen beside the gap (no mouth, an open side of one space): both stay.
  for (size_t i = 4; i < 7; ++i) lines[i].seen.assign(lines[i].seen.size(), 0);
  lines[3].seen.assign(lines[3].seen.size(), 0);
  EXPECT_NEAR(choose_rooms(lines, fp, kCells, V2(2, -0.5)).rooms[0].area, 88.0, 1e-6);
}

TEST(RoomCells, WhatWasSeenOnlyOverAParapetAcrossTheRoomIsNotTheRoom) {
  // A 4 x 3 room (x 0..4) ending at a parapet 0.9 m high across its whole
  // width at x = 4, seen from the wearer at (1, 1.5). Its long walls run on
  // to x = 6 and were seen there above the parapet (the footprint reaches x
  // 6), but nothing near the floor was seen past the parapet.
  std::vector<LayoutLine> lines = seen_from_inside(walls_along(rect(0, 0, 6, 3), {1}));
  lines.push_back(line_seen(V2(6, 0), V2(6, 3), [](double) { return false; }));
  LayoutLine parapet = line_seen(V2(4, 0), V2(4, 3), [](double) { return true; });
  parapet.source = LayoutLine::Source::kEvidence;
  parapet.front = V2(-1, 0);
  parapet.top = parapet.tall = 0.9;
  parapet.support = 3.0;
  lines.push_back(parapet);
  const Ring fp = shrunk(rect(0, 0, 6, 3), 0.05);
  const std::vector<Ring> feet = {shrunk(rect(0, 0, 4.05, 3), 0.05)};
  const V2 eye(1, 1.5);
  const CellRooms room = choose_rooms(lines, fp, kCells, eye, {}, [&] { return feet; });
  ASSERT_EQ(room.rooms.size(), 1u);
  EXPECT_NEAR(room.rooms[0].area, 12.0, 1e-6);
  // The rule off, or no feet known: the space past the parapet is room.
  CellOptions off = kCells;
  off.overhead_cover = 1;
  EXPECT_NEAR(choose_rooms(lines, fp, off, eye, {}, [&] { return feet; }).rooms[0].area, 18.0,
              1e-6);
  EXPECT_NEAR(choose_rooms(lines, fp, kCells, eye).rooms[0].area, 18.0, 1e-6);
  // Floor seen past it (the wearer walked there): room.
  EXPECT_NEAR(
      choose_rooms(lines, fp, kCells, eye, {}, [&] { return std::vector<Ring>{fp}; }).rooms[0].area,
      18.0, 1e-6);
  // A table 1.5 m long, not across the room: looked over, but not where the room ends.
  std::vector<LayoutLine> table = lines;
  table.back() = line_seen(V2(4, 0.75), V2(4, 2.25), [](double) { return true; });
  table.back().source = LayoutLine::Source::kEvidence;
  table.back().front = V2(-1, 0);
  table.back().top = table.back().tall = 0.9;
  table.back().support = 1.5;
  EXPECT_NEAR(choose_rooms(table, fp, kCells, eye, {}, [&] { return feet; }).rooms[0].area, 18.0,
              1e-6);
  // A wall above the eyes there instead is a wall (the shadow rule's, not this one's).
  std::vector<LayoutLine> tall = lines;
  tall.back().source = LayoutLine::Source::kWall;
  tall.back().tall = tall.back().top = 2.4;
  EXPECT_NEAR(choose_rooms(tall, fp, off, eye, {}, [&] { return feet; }).rooms[0].area, 12.0, 1e-6);
}

TEST(RoomCells, NoFootprintIsAnError) {
  EXPECT_THROW(choose_rooms(walls_along(rect(0, 0, 1, 1)), {}, kCells), Error);
}

}  // namespace
}  // namespace holo::testing
