#include "plane_ransac.h"

#include <algorithm>

#include <pcl/ModelCoefficients.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

namespace holo {

struct PlaneRansac::Impl {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZ>};
};

PlaneRansac::PlaneRansac(const std::vector<Vec3>& points) : impl_(new Impl) {
  impl_->cloud->resize(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    (*impl_->cloud)[i] = pcl::PointXYZ(points[i].x(), points[i].y(), points[i].z());
}

PlaneRansac::~PlaneRansac() = default;

namespace {

// One PCL RANSAC run over `idx`; false when it found no plane.
bool ransac_once(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud, const pcl::IndicesPtr& idx,
                 const Vec3& axis, PlaneRansac::Axis kind, double distance, double max_angle_rad,
                 int iterations, Plane& plane, pcl::Indices& inliers) {
  // Deterministic (fixed seed) so segment ids stay the same across identical runs.
  pcl::SACSegmentation<pcl::PointXYZ> seg(false);
  seg.setOptimizeCoefficients(true);
  // PCL names models by the plane's relation to the axis: a "perpendicular"
  // plane has its normal along the axis (floors), a "parallel" plane contains it (walls).
  seg.setModelType(kind == PlaneRansac::Axis::kNormalAlong ? pcl::SACMODEL_PERPENDICULAR_PLANE
                                                           : pcl::SACMODEL_PARALLEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setAxis(Eigen::Vector3f(axis.x(), axis.y(), axis.z()));
  seg.setEpsAngle(max_angle_rad);
  seg.setDistanceThreshold(distance);
  seg.setMaxIterations(iterations);
  seg.setInputCloud(cloud);
  seg.setIndices(idx);
  pcl::PointIndices result;
  pcl::ModelCoefficients coeff;
  seg.segment(result, coeff);
  if (result.indices.empty() || coeff.values.size() != 4) return false;
  Vec3d n(coeff.values[0], coeff.values[1], coeff.values[2]);
  const double len = n.norm();
  if (len == 0) return false;
  plane.normal = n / len;
  plane.d = coeff.values[3] / len;
  inliers = std::move(result.indices);
  return true;
}

}  // namespace

bool PlaneRansac::find(const std::vector<uint32_t>& candidates, const Vec3& axis, Axis kind,
                       double distance, double max_angle_rad, int iterations, Plane& plane,
                       std::vector<uint32_t>& inliers, const std::function<void(double)>& tick) {
  inliers.clear();
  if (candidates.size() < 3) return false;
  pcl::IndicesPtr idx(new pcl::Indices(candidates.begin(), candidates.end()));
  const int chunks = tick && iterations > kChunk ? (iterations + kChunk - 1) / kChunk : 1;
  pcl::Indices best, found;
  bool any = false;
  for (int c = 0; c < chunks; ++c) {
    if (c > 0) {
      tick(double(c) / chunks);
      // PCL's sampler restarts from its fixed seed each run: each chunk draws
      // from the candidates rotated anew, so the chunks try other hypotheses
      // (and stay deterministic).
      std::rotate(idx->begin(), idx->begin() + long(idx->size() / 7 + 1) % long(idx->size()),
                  idx->end());
    }
    Plane p;
    const int n = chunks == 1 ? iterations : std::min(kChunk, iterations - c * kChunk);
    if (!ransac_once(impl_->cloud, idx, axis, kind, distance, max_angle_rad, n, p, found) ||
        found.size() <= best.size())
      continue;
    best.swap(found);
    plane = p;
    any = true;
  }
  if (!any) return false;
  inliers.assign(best.begin(), best.end());
  return true;
}

}  // namespace holo
