#include "scan_alignment.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/transformation_estimation_2D.h>

#include <cmath>

#include "error.h"
#include "pipeline.h"
#include "stages/align_stage.h"
#include "stages/downsample_stage.h"
#include "stages/floor_stage.h"

namespace holo {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr size_t kMaxPoints = 20000;  // ICP's work: every k-th vertical point
constexpr size_t kMinPoints = 50;
constexpr size_t kCoarsePoints = 2000;  // the quarter turns' trial fits

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

// The vertical surfaces of a scan's downsampled cloud, in its aligned frame,
// as PCL points (x, z, 0): the plan, where PCL's 2-D estimate turns about z.
Cloud::Ptr plan_points(const Pipeline& p, const char* which) {
  const PointCloud& pc = p.get<DownsampleOut>().cloud;
  std::vector<size_t> vertical;
  for (size_t i = 0; i < pc.size(); ++i)
    if (std::abs(pc.normals[i].y()) < 0.3f) vertical.push_back(i);
  if (vertical.size() < kMinPoints)
    throw Error(std::string("scan ") + which + " shows too few walls to align (" +
                std::to_string(vertical.size()) + " points of vertical surface)");
  const size_t step = std::max<size_t>(1, vertical.size() / kMaxPoints);
  Cloud::Ptr c(new Cloud);
  for (size_t k = 0; k < vertical.size(); k += step) {
    const Vec3& q = pc.positions[vertical[k]];
    c->push_back(pcl::PointXYZ(q.x(), q.z(), 0));
  }
  return c;
}

Eigen::Vector2f centroid(const Cloud& c) {
  Eigen::Vector2f s = Eigen::Vector2f::Zero();
  for (const auto& q : c) s += Eigen::Vector2f(q.x, q.y);
  return s / float(c.size());
}

struct Fit {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  double share = 0, rms = 0;
};

// How well `a` moved by m lies on `b`.
void score(const Cloud& a, const pcl::KdTreeFLANN<pcl::PointXYZ>& b, double within, Fit& f) {
  std::vector<int> idx(1);
  std::vector<float> d2(1);
  size_t in = 0;
  double sum = 0;
  for (const auto& q : a) {
    const Eigen::Vector4f p = f.m * Eigen::Vector4f(q.x, q.y, 0, 1);
    if (b.nearestKSearch(pcl::PointXYZ(p.x(), p.y(), 0), 1, idx, d2) == 1 &&
        d2[0] <= within * within)
      ++in, sum += d2[0];
  }
  f.share = double(in) / double(a.size());
  f.rms = in ? std::sqrt(sum / double(in)) : 0;
}

// PCL's ICP in the plan (2-D estimate) from `guess`.
Fit icp_from(const Cloud::Ptr& a, const Cloud::Ptr& b, const Eigen::Matrix4f& guess,
             const AlignmentOptions& o) {
  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
  icp.setTransformationEstimation(
      pcl::make_shared<
          pcl::registration::TransformationEstimation2D<pcl::PointXYZ, pcl::PointXYZ>>());
  icp.setInputSource(a);
  icp.setInputTarget(b);
  icp.setMaxCorrespondenceDistance(o.icp_max_distance);
  icp.setMaximumIterations(o.iterations);
  icp.setTransformationEpsilon(1e-10);
  Cloud moved;
  icp.align(moved, guess);
  return {icp.getFinalTransformation(), 0, 0};
}

// A quarter turn (k * 90 deg) with the centroids put together.
Eigen::Matrix4f quarter_turn(const Cloud& a, const Cloud& b, int k) {
  const float t = float(k) * float(M_PI) / 2;
  Eigen::Matrix4f guess = Eigen::Matrix4f::Identity();
  guess.block<2, 2>(0, 0) << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
  guess.block<2, 1>(0, 3) = centroid(b) - guess.block<2, 2>(0, 0) * centroid(a);
  return guess;
}

// Every k-th point, about `n` of them.
Cloud::Ptr thinned(const Cloud& c, size_t n) {
  Cloud::Ptr out(new Cloud);
  const size_t step = std::max<size_t>(1, c.size() / n);
  for (size_t k = 0; k < c.size(); k += step) out->push_back(c[k]);
  return out;
}

// The floor's height in the aligned frame (0 without one).
double floor_level(const Pipeline& p) {
  const FloorOut* f = p.find<FloorOut>();
  return f && f->floor ? f->floor->level() : 0.0;
}

}  // namespace

Vec3d PlanMove::apply(const Vec3d& p) const {
  const double c = std::cos(yaw_deg * kDeg), s = std::sin(yaw_deg * kDeg);
  return Vec3d(p.x() * c + p.z() * s, p.y(), p.z() * c - p.x() * s) + translation;
}

ScanAlignment align_scans(const Pipeline& a, const Pipeline& b, const AlignmentOptions& o) {
  const Cloud::Ptr pa = plan_points(a, "A"), pb = plan_points(b, "B");
  // The four quarter turns tried on a few of the points (which one fits is
  // plain at that density), the best refined on them all: a quarter of the
  // work of four full fits.
  const Cloud::Ptr ca = thinned(*pa, kCoarsePoints), cb = thinned(*pb, kCoarsePoints);
  pcl::KdTreeFLANN<pcl::PointXYZ> coarse_tree;
  coarse_tree.setInputCloud(cb);
  Fit coarse;
  coarse.share = -1;
  for (int k = 0; k < 4; ++k) {
    Fit f = icp_from(ca, cb, quarter_turn(*ca, *cb, k), o);
    score(*ca, coarse_tree, o.inlier_distance, f);
    if (f.share > coarse.share) coarse = f;
  }
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(pb);
  Fit best = icp_from(pa, pb, coarse.m, o);
  score(*pa, tree, o.inlier_distance, best);
  // The plan fit as a 3-D move of the aligned frames: (x, z) turned and
  // shifted, y by the floors' difference.
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  m(0, 0) = best.m(0, 0), m(0, 2) = best.m(0, 1), m(2, 0) = best.m(1, 0), m(2, 2) = best.m(1, 1);
  const Vec3d shift(best.m(0, 3), floor_level(b) - floor_level(a), best.m(1, 3));
  const AlignOut &aa = a.get<AlignOut>(), &ab = b.get<AlignOut>();
  // Scan A -> aligned A -> aligned B -> scan B.
  auto move = [&](const Vec3d& s) { return ab.to_scan(Vec3d(m * aa.to_aligned_frame(s) + shift)); };
  const Vec3d origin = move(Vec3d::Zero()), ex = move(Vec3d::UnitX()) - origin;
  ScanAlignment out;
  // x' = x cos + z sin, z' = z cos - x sin: the unit x goes to (cos, -sin).
  out.move.yaw_deg = std::atan2(-ex.z(), ex.x()) / kDeg;
  out.move.translation = origin;
  out.rms = best.rms;
  out.inlier_share = best.share;
  return out;
}

}  // namespace holo
