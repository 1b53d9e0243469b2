// The estimate is the mean of the normals of near-horizontal surfaces (ceiling
// normals flipped), refined in a narrowing cone so walls and sloped clutter
// stop pulling on it.
#include "align_stage.h"

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>
#include <cmath>

#include "display.h"
#include "sample_stage.h"
#include "stage.h"

namespace holo {

Plane AlignOut::to_scan(const Plane& p) const {
  // A rotation keeps distances to the origin: only the normal turns.
  return {to_aligned.transpose() * p.normal, p.d};
}

Vec3 AlignOut::to_scan(const Vec3& p) const {
  return to_aligned.transpose().cast<float>() * p;
}

Mesh AlignOut::mesh_to_scan(const Mesh& aligned) const {
  Mesh m = aligned;
  const Eigen::Matrix3f back = to_aligned.transpose().cast<float>();
  for (Vec3& v : m.vertices) v = back * v;
  return m;
}

PointCloud AlignOut::cloud_to_scan(const PointCloud& aligned) const {
  PointCloud pc;
  const Eigen::Matrix3f back = to_aligned.transpose().cast<float>();
  pc.positions.reserve(aligned.size());
  for (const Vec3& p : aligned.positions) pc.positions.push_back(back * p);
  pc.normals.reserve(aligned.normals.size());
  for (const Vec3& n : aligned.normals) pc.normals.push_back(back * n);
  return pc;
}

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

double tilt_of(const Vec3d& up) {
  return std::acos(std::clamp(up.y(), -1.0, 1.0)) / kDeg;
}

void run_align(const PipelineData& in, const AlignOptions& o, AlignOut& out,
               const StageContext& ctx) {
  const PointCloud& samples = in.get<SampleOut>().cloud;
  if (o.enabled == AlignOptions::Correct::kOn) {
    out.up = estimate_up(samples, o.search_angle, o.iterations);
    if (tilt_of(out.up) > o.max_tilt) {
      ctx.warn("estimated tilt " + std::to_string(tilt_of(out.up)) +
               " deg exceeds align.max_tilt; scan left as it is");
      out.up = Vec3d::UnitY();
    }
  }
  out.tilt_deg = tilt_of(out.up);
  out.to_aligned = Eigen::Quaterniond::FromTwoVectors(out.up, Vec3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3f R = out.to_aligned.cast<float>();
  out.cloud.positions.resize(samples.size());
  out.cloud.normals.resize(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    out.cloud.positions[i] = R * samples.positions[i];
    out.cloud.normals[i] = R * samples.normals[i];
  }
}

void report_align(const Pipeline&, const AlignOut& out, nlohmann::json& j) {
  j["up"] = {out.up.x(), out.up.y(), out.up.z()};
  j["tilt_deg"] = out.tilt_deg;
}

void summarise_align(const Pipeline&, const AlignOut& out, std::vector<SummaryLine>& lines) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "tilt %.2f deg", out.tilt_deg);
  lines.push_back({"align", buf});
}

void show_align(const Pipeline&, const AlignOut& out, Display& d) {
  d.cloud({.key = "align",
           .cloud = &out.cloud,
           .frame = Frame::kAligned,
           .unlabelled = PointColour::kHeight});
}

const OptionTable<AlignOptions>& align_options() {
  using O = AlignOptions;
  static const OptionTable<O> t(
      "align", {
                   opt::choice(&O::enabled, "enabled", "Correct tilt", {"off", "on"},
                               "estimate up from horizontal surfaces and rotate the scan to it"),
                   opt::real(&O::search_angle, "search_angle", "Search cone", "deg", 2, 45,
                             "normals within this of +Y start the up estimate"),
                   opt::integer(&O::iterations, "iterations", "Refinements", 1, 10,
                                "each halves the cone (down to 2 deg)"),
                   opt::real(&O::max_tilt, "max_tilt", "Max tilt", "deg", 0.5, 45,
                             "a larger estimated tilt is distrusted and ignored"),
               });
  return t;
}

}  // namespace

StageDef align_stage() {
  return Stage<AlignOptions, AlignOut>("align", "Align to gravity", align_options(), run_align)
      .about(
          "Levels the scan: the small tilt of gravity, measured on the horizontal surfaces, is "
          "rotated out.")
      .report(report_align)
      .summary(summarise_align)
      .display(show_align);
}

}  // namespace holo
