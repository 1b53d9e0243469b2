// Sessions of one room give one room (issue 26, repeatability): the
// generator's sessions of a room (another start pose and yaw, another
// coverage, other surface noise and warp: `SynthOptions::session`), each run
// to its layout and brought into one frame by holorecon align's fit, give the
// same outline: each wall within 5 cm of the other session's, the area
// within 2 %; and the fit itself is the true move within 3 cm over the room.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "registration/scan_alignment.h"
#include "stages/scan_frame_json.h"
#include "testing/test_support.h"

namespace holo::testing {
namespace {

struct Session {
  std::unique_ptr<Pipeline> p;
  GroundTruth truth;
  std::vector<Vec3d> outline;  // the layout's corners on the floor, scan frame
};

Session run_session(const TempDir& dir, const std::string& layout, uint32_t session) {
  SynthOptions o;
  o.layout = layout;
  o.seed = 3;
  o.session = session;
  o.max_tilt_deg = 0;  // holorecon align's move is a turn about +Y and a shift
  const SynthRoom room = synth_room(o);
  Session s;
  s.truth = room.truth;
  s.p = std::make_unique<Pipeline>();
  s.p->set_scan_path(
      dir.write(layout + "-" + std::to_string(session) + ".obj", mesh_to_obj(room.mesh)));
  s.p->run_until(Pipeline::stage_index("layout"));
  for (const V2& q : s.p->get<LayoutOut>().polygon)
    s.outline.push_back(floor_point_in_scan(*s.p, q));
  return s;
}

// The true move from a's scan frame to b's (p_scan = R (p_room - head)).
Vec3d true_move(const GroundTruth& a, const GroundTruth& b, const Vec3d& p) {
  return b.rotation * (a.rotation.transpose() * p + a.head - b.head);
}

Ring plan_ring(const std::vector<Vec3d>& pts) {
  Ring r;
  for (const Vec3d& p : pts) r.emplace_back(p.x(), p.z());
  return r;
}

// How far each edge of `a` (its middle) lies from the nearest edge of `b`
// running the same way (within 3 deg): the worst of them.
double worst_wall_gap(const Ring& a, const Ring& b) {
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const V2 p = a[i], q = a[(i + 1) % a.size()];
    if ((q - p).norm() < 0.3) continue;
    double best = 1e9;
    for (size_t j = 0; j < b.size(); ++j) {
      const V2 u = b[j], v = b[(j + 1) % b.size()];
      if (std::abs((q - p).normalized().dot((v - u).normalized())) <
          std::cos(3 * std::numbers::pi / 180))
        continue;
      best = std::min(best, distance_to_segment((p + q) / 2, u, v));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

void expect_one_room(const std::string& layout) {
  SCOPED_TRACE(layout);
  TempDir dir;
  std::vector<Session> s;
  for (uint32_t k : {1u, 2u, 3u}) s.push_back(run_session(dir, layout, k));
  for (size_t i = 0; i < s.size(); ++i)
    for (size_t j = i + 1; j < s.size(); ++j) {
      SCOPED_TRACE("sessions " + std::to_string(i + 1) + " and " + std::to_string(j + 1));
      const ScanAlignment fit = align_scans(*s[i].p, *s[j].p);
      for (const Vec3d& c : s[i].outline)  // the fit is the true move across the room
        EXPECT_LT((fit.move.apply(c) - true_move(s[i].truth, s[j].truth, c)).norm(), 0.03);
      std::vector<Vec3d> moved;
      for (const Vec3d& c : s[i].outline) moved.push_back(fit.move.apply(c));
      const Ring a = plan_ring(moved), b = plan_ring(s[j].outline);
      const double area_a = std::abs(signed_area(a)), area_b = std::abs(signed_area(b));
      EXPECT_LT(std::abs(area_a - area_b) / std::max(area_a, area_b), 0.02);
      EXPECT_LT(worst_wall_gap(a, b), 0.05);
      EXPECT_LT(worst_wall_gap(b, a), 0.05);
    }
}

TEST(Repeatability, ThreeSessionsOfARectangularRoomGiveOneRoom) {
  expect_one_room("rect");
}
TEST(Repeatability, ThreeSessionsOfAnLShapedRoomGiveOneRoom) {
  expect_one_room("l-shape");
}
TEST(Repeatability, ThreeSessionsOfAFurnishedOfficeGiveOneRoom) {
  expect_one_room("office");
}

}  // namespace
}  // namespace holo::testing
