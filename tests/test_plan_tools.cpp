// The plan view's tools in core: the evidence image under the outline (seen
// walls dark along the true walls, seen floor inside) and where a dragged
// corner or a drawn wall snaps to.
#include <gtest/gtest.h>

#include <cmath>

#include "layout/plan_snap.h"
#include "plan_evidence.h"
#include "stages/layout_stage.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

using panels::make_plan_evidence;
using panels::PlanEvidence;

// A cell's share of the vertical points, as the sum over a band round a segment.
size_t vertical_near(const PlanEvidence& ev, const V2& a, const V2& b, double band) {
  size_t n = 0;
  for (int j = 0; j < ev.height; ++j)
    for (int i = 0; i < ev.width; ++i) {
      const V2 c = ev.origin + V2((i + 0.5) * ev.cell, (j + 0.5) * ev.cell);
      if (distance_to_segment(c, a, b) <= band) n += ev.vertical[ev.index(i, j)];
    }
  return n;
}

TEST(PlanEvidence, SeenWallsLieAlongTheOutlineAndTheFloorInsideIt) {
  SynthOptions o;
  o.layout = "rect";
  o.seed = 5;
  o.furniture = false;
  const auto run = run_synthetic(o);
  const Pipeline& p = *run.pipeline;
  const PlanEvidence ev = make_plan_evidence(p);
  ASSERT_FALSE(ev.empty());
  const Ring& r = p.get<LayoutOut>().polygon;
  size_t total = 0, along = 0;
  for (uint16_t c : ev.vertical) total += c;
  for (size_t i = 0; i < r.size(); ++i)
    along += vertical_near(ev, r[i], r[(i + 1) % r.size()], 0.1);
  ASSERT_GT(total, 1000u);
  // A bare room: its vertical surfaces are its walls.
  EXPECT_GT(double(along) / double(total), 0.95);
  // Every cell with floor seen lies inside the outline (grown by a cell).
  size_t floor_cells = 0, outside = 0;
  for (int j = 0; j < ev.height; ++j)
    for (int i = 0; i < ev.width; ++i)
      if (ev.floor[ev.index(i, j)]) {
        ++floor_cells;
        const V2 c = ev.origin + V2((i + 0.5) * ev.cell, (j + 0.5) * ev.cell);
        double d = 1e9;
        for (size_t k = 0; k < r.size(); ++k)
          d = std::min(d, distance_to_segment(c, r[k], r[(k + 1) % r.size()]));
        outside += !point_in_ring(r, c) && d > 2 * ev.cell;
      }
  EXPECT_GT(floor_cells * ev.cell * ev.cell, 0.5 * signed_area(r));
  EXPECT_EQ(outside, 0u);
}

// With furniture: its fronts are vertical surfaces away from the walls, but
// none reaches above the eyes; what was seen up there lies along the walls.
TEST(PlanEvidence, WhatWasSeenAboveTheEyesIsWalls) {
  SynthOptions o;
  o.layout = "pillars";
  o.seed = 2;
  const auto run = run_synthetic(o);
  const Pipeline& p = *run.pipeline;
  const PlanEvidence ev = make_plan_evidence(p);
  ASSERT_EQ(ev.high.size(), ev.vertical.size());
  const Ring& r = p.get<LayoutOut>().polygon;
  size_t high = 0, high_off = 0, low_off = 0;
  for (int j = 0; j < ev.height; ++j)
    for (int i = 0; i < ev.width; ++i) {
      const size_t k = ev.index(i, j);
      const V2 c = ev.origin + V2((i + 0.5) * ev.cell, (j + 0.5) * ev.cell);
      const bool off = distance_to_ring(r, c) > 0.15;
      high += ev.high[k];
      high_off += off ? ev.high[k] : 0;
      low_off += off ? ev.vertical[k] - ev.high[k] : 0;
    }
  ASSERT_GT(high, 500u);
  EXPECT_GT(low_off, 200u) << "no furniture or pillar fronts seen";
  // Pillars reach the ceiling: they are the only tall things off the walls.
  EXPECT_LT(double(high_off) / double(high), 0.25);
}

// "Above the eyes" is the layout's one eye height (layout.eye_height): set
// higher, fewer points count as seen above it, and the evidence says so.
TEST(PlanEvidence, TheEyeHeightIsTheLayoutsParameter) {
  SynthOptions o;
  o.layout = "rect";
  o.seed = 2;
  auto high_points = [&](double eye) {
    const auto run = run_synthetic(o, {{"layout.eye_height", std::to_string(eye)}});
    const PlanEvidence ev = make_plan_evidence(*run.pipeline);
    EXPECT_DOUBLE_EQ(ev.eye_height, eye);
    size_t n = 0;
    for (uint16_t h : ev.high) n += h;
    return n;
  };
  EXPECT_GT(high_points(1.8), high_points(2.3) + 100);
}

TEST(PlanEvidence, EmptyBeforeTheLayoutHasRun) {
  Pipeline p;
  EXPECT_TRUE(make_plan_evidence(p).empty());
}

// A 4 x 3 m room turned by 30 deg: a corner dragged near its true place
// snaps back square; near one line only, it goes onto that line; far from
// all, it stays where the mouse is.
TEST(PlanSnap, ACornerSnapsSquareToItsNeighboursAndOntoWallLines) {
  const double a = 30 * M_PI / 180;
  const V2 u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a));
  const Ring room{V2(0, 0), 4 * u, 4 * u + 3 * v, 3 * v};
  const std::vector<V2> dirs{u};
  const auto lines = corner_snap_lines(room, 2, dirs, {});
  const Snapped both = snap_point(room[2] + V2(0.06, -0.05), lines, 0.1);
  EXPECT_LT((both.at - room[2]).norm(), 1e-9);
  EXPECT_EQ(both.onto.size(), 2u);
  const V2 off_one = room[2] + 0.05 * u + 0.5 * v;  // near the line square to the next corner only
  const Snapped one = snap_point(off_one, lines, 0.1);
  ASSERT_EQ(one.onto.size(), 1u);
  EXPECT_NEAR((one.at - room[1]).dot(u), 0, 1e-9);  // in line with it along v
  EXPECT_NEAR((one.at - off_one).dot(v), 0, 1e-9);  // moved across the line only
  const V2 far = room[2] + 0.4 * u + 0.5 * v;
  EXPECT_EQ(snap_point(far, lines, 0.1).at, far);
  // A detected wall's line counts too.
  // A detected wall's line counts too: one seen 0.5 m further out.
  const SnapLine wall{3.5 * v, u, "wall-7"};
  const auto with_wall = corner_snap_lines(room, 2, dirs, {wall});
  const Snapped on_wall = snap_point(room[2] + 0.45 * v + 0.3 * u, with_wall, 0.1);
  EXPECT_EQ(on_wall.onto, std::vector<std::string>{"wall-7"});
  EXPECT_NEAR(on_wall.at.dot(v), 3.5, 1e-9);
}

TEST(PlanSnap, ADrawnLineTurnsOntoTheNearestDominantDirection) {
  const std::vector<V2> dirs{V2(1, 0)};
  const V2 from(1, 1);
  const V2 to = snap_direction(from, from + V2(2, 0.1), dirs, 5);
  EXPECT_NEAR(to.y(), 1, 1e-9);
  EXPECT_NEAR((to - from).norm(), std::hypot(2, 0.1), 1e-9);
  const V2 up = snap_direction(from, from + V2(-0.1, -2), dirs, 5);  // square to it, downwards
  EXPECT_NEAR(up.x(), 1, 1e-9);
  EXPECT_LT(up.y(), 0);
  const V2 diagonal = from + V2(1, 1);
  EXPECT_EQ(snap_direction(from, diagonal, dirs, 5), diagonal);
}

}  // namespace
}  // namespace holo::testing
