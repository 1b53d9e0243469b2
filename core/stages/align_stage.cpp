// align: find "up" from the dominant horizontal surfaces and rotate the cloud
// so that up is +Y (the gravity-tilt "bias"). The estimate is the mean of the
// normals of near-horizontal surfaces (ceiling normals flipped), refined in a
// narrowing cone so walls and sloped clutter stop pulling on it.
#include <Eigen/Geometry>
#include <cmath>

#include "stage.h"

namespace holo {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

Vec3d estimate_up(const PointCloud& pc, double search_deg, int iterations) {
  Vec3d up(0, 1, 0);
  double cone = search_deg;
  for (int it = 0; it < iterations; ++it) {
    const double c = std::cos(cone * kDeg);
    Vec3d sum = Vec3d::Zero();
    for (const Vec3& nf : pc.normals) {
      const Vec3d n = nf.cast<double>();
      const double dot = n.dot(up);
      if (std::abs(dot) >= c) sum += dot > 0 ? n : Vec3d(-n);
    }
    if (sum.norm() == 0) break;
    up = sum.normalized();
    cone = std::max(cone * 0.5, 2.0);
  }
  return up;
}

void run_align(PipelineData& d, const StageContext& ctx) {
  d.up = Vec3d::UnitY();
  if (ctx.params.get_choice("align.enabled") == "on") {
    d.up = estimate_up(d.samples, ctx.p("search_angle"), ctx.params.get_int("align.iterations"));
    const double tilt = std::acos(std::clamp(d.up.y(), -1.0, 1.0)) / kDeg;
    if (tilt > ctx.p("max_tilt")) {
      d.warnings["align"].push_back("estimated tilt " + std::to_string(tilt) +
                                    " deg exceeds align.max_tilt; scan left as it is");
      d.up = Vec3d::UnitY();
    }
  }
  d.tilt_deg = std::acos(std::clamp(d.up.y(), -1.0, 1.0)) / kDeg;
  d.to_aligned = Eigen::Quaterniond::FromTwoVectors(d.up, Vec3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3f R = d.to_aligned.cast<float>();
  d.aligned.positions.resize(d.samples.size());
  d.aligned.normals.resize(d.samples.size());
  for (size_t i = 0; i < d.samples.size(); ++i) {
    d.aligned.positions[i] = R * d.samples.positions[i];
    d.aligned.normals[i] = R * d.samples.normals[i];
  }
}

}  // namespace

StageDef align_stage() {
  return {"align",
          "Align to gravity",
          {
              choice_param("align.enabled", "Correct tilt", {"off", "on"}, 1,
                           "estimate up from horizontal surfaces and rotate the scan to it"),
              real_param("align.search_angle", "Search cone", "deg", 2, 45, 15,
                         "normals within this of +Y start the up estimate"),
              int_param("align.iterations", "Refinements", 1, 10, 4,
                        "each halves the cone (down to 2 deg)"),
              real_param("align.max_tilt", "Max tilt", "deg", 0.5, 45, 10,
                         "a larger estimated tilt is distrusted and ignored"),
          },
          run_align};
}

}  // namespace holo
