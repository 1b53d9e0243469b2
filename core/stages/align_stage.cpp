// The estimate is the mean of the normals of near-horizontal surfaces (ceiling
// normals flipped), refined in a narrowing cone so walls and sloped clutter
// stop pulling on it.
#include "align_stage.h"

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>
#include <cmath>

#include "display.h"
#include "mesh/room_frame.h"
#include "sample_stage.h"
#include "stage.h"

namespace holo {

Plane AlignOut::to_scan(const Plane& p) const {
  // n.(R (x - a)) + d = 0  <=>  (R^T n).x + d - (R^T n).a = 0.
  const Vec3d n = to_aligned.transpose() * p.normal;
  return {n, p.d - n.dot(anchor)};
}

Vec3 AlignOut::to_scan(const Vec3& p) const {
  return (to_aligned.transpose() * p.cast<double>() + anchor).cast<float>();
}

Vec3 AlignOut::to_aligned_frame(const Vec3& scan) const {
  return (to_aligned * (scan.cast<double>() - anchor)).cast<float>();
}

Mesh AlignOut::mesh_to_scan(const Mesh& aligned) const {
  Mesh m = aligned;
  for (Vec3& v : m.vertices) v = to_scan(v);
  return m;
}

PointCloud AlignOut::cloud_to_scan(const PointCloud& aligned) const {
  PointCloud pc;
  const Eigen::Matrix3f back = to_aligned.transpose().cast<float>();
  pc.positions.reserve(aligned.size());
  for (const Vec3& p : aligned.positions) pc.positions.push_back(to_scan(p));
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

// The samples into the aligned frame: in double, about the anchor.
void transform(const PointCloud& samples, AlignOut& out) {
  const Eigen::Matrix3f R = out.to_aligned.cast<float>();
  out.cloud.positions.resize(samples.size());
  out.cloud.normals.resize(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    // In the scan's own frame, the float product the stages were measured with.
    out.cloud.positions[i] = out.anchor.isZero() ? Vec3(R * samples.positions[i])
                                                 : out.to_aligned_frame(samples.positions[i]);
    out.cloud.normals[i] = R * samples.normals[i];
  }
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
  if (o.frame == AlignOptions::FrameChoice::kRoom) {
    // Across only: heights stay the file's (floor.floor_at, the reported
    // levels), which a sideways move or a turn does not change.
    out.anchor = mean_position(samples.positions);
    out.anchor.y() = 0;
    transform(samples, out);
    out.yaw_deg = wall_yaw_deg(out.cloud);
    const double a = out.yaw_deg * kDeg;
    // x' = x cos a + z sin a, z' = z cos a - x sin a (Eigen's turn about +Y by a): a
    // normal at angle phi (from +x towards +z) comes to phi - a.
    out.to_aligned = Eigen::AngleAxisd(a, Vec3d::UnitY()).toRotationMatrix() * out.to_aligned;
  }
  transform(samples, out);
}

void report_align(const Pipeline&, const AlignOut& out, nlohmann::json& j) {
  j["up"] = {out.up.x(), out.up.y(), out.up.z()};
  j["tilt_deg"] = out.tilt_deg;
  j["align"] = {{"yaw_deg", out.yaw_deg},
                {"anchor", {out.anchor.x(), out.anchor.y(), out.anchor.z()}},
                {"frame",
                 "aligned = R (scan - anchor): up along +Y, then turned by yaw_deg about it "
                 "(walls along the axes); every position reported is in the scan frame"}};
}

void summarise_align(const Pipeline&, const AlignOut& out, std::vector<SummaryLine>& lines) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "tilt %.2f deg, walls at %.1f deg", out.tilt_deg, out.yaw_deg);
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
                   opt::choice(&O::frame, "frame", "Working frame", {"scan", "room"},
                               "room: the later stages' grids in the room's own frame (walls "
                               "along the axes, the scan's centre at the origin), so a scan moved "
                               "sideways gives the same room; scan: the file's zero and heading"),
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
