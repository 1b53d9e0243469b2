#include "plane_ransac.h"

#include <algorithm>
#include <cmath>

#include <pcl/ModelCoefficients.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/sample_consensus/sac_model_parallel_plane.h>
#include <pcl/sample_consensus/sac_model_perpendicular_plane.h>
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

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

// PCL's plane model with its inlier count, what RANSAC spends nearly all its
// time in, done over the candidates' coordinates laid out in three arrays:
// the compiler vectorises it (4 points per instruction on plain x86-64),
// where Debian's PCL, built without SSE4.1, takes each point through a
// dynamic-size Eigen dot product: 30-45x faster, same counts. The sum is
// formed in the order Eigen's SSE dot product forms it, ((a x + c z) +
// (b y + d)), so every point's distance is the same float, and `< threshold`
// (a double) is the same test as `<= the largest float below it`.
template <class Model>
class ArrayCount : public Model {
 public:
  using Model::Model;

  std::size_t countWithinDistance(const Eigen::VectorXf& c, const double threshold) const override {
    if (!this->isModelValid(c)) return 0;  // what PCL's count checks first (axis, angle)
    layout();
    const float tf = float(threshold);
    const float below = double(tf) >= threshold ? std::nextafter(tf, -INFINITY) : tf;
    const float a = c[0], b = c[1], cz = c[2], d = c[3];
    const float *x = x_.data(), *y = y_.data(), *z = z_.data();
    uint32_t n = 0;
    for (size_t i = 0; i < x_.size(); ++i)
      n += std::abs((a * x[i] + cz * z[i]) + (b * y[i] + d)) <= below;
    return n;
  }

 private:
  // The candidates' coordinates, once per set of indices (a model sees one).
  void layout() const {
    const auto& idx = *this->indices_;
    if (laid_out_ == idx.data() && x_.size() == idx.size()) return;
    x_.resize(idx.size());
    y_.resize(idx.size());
    z_.resize(idx.size());
    const Cloud& cloud = *this->input_;
    for (size_t i = 0; i < idx.size(); ++i) {
      const pcl::PointXYZ& p = cloud[size_t(idx[i])];
      x_[i] = p.x, y_[i] = p.y, z_[i] = p.z;
    }
    laid_out_ = idx.data();
  }

  mutable std::vector<float> x_, y_, z_;
  mutable const void* laid_out_ = nullptr;
};

// SACSegmentation with the two axis-constrained plane models counting as
// above; everything else (sampling, iterations, refinement) is PCL's.
class Segmentation : public pcl::SACSegmentation<pcl::PointXYZ> {
 public:
  Segmentation() : pcl::SACSegmentation<pcl::PointXYZ>(false) {}

 protected:
  bool initSACModel(const int model_type) override {
    if (model_type == pcl::SACMODEL_PARALLEL_PLANE)
      return use<pcl::SampleConsensusModelParallelPlane<pcl::PointXYZ>>();
    if (model_type == pcl::SACMODEL_PERPENDICULAR_PLANE)
      return use<pcl::SampleConsensusModelPerpendicularPlane<pcl::PointXYZ>>();
    return pcl::SACSegmentation<pcl::PointXYZ>::initSACModel(model_type);
  }

 private:
  // As PCL's initSACModel sets up these models.
  template <class Model>
  bool use() {
    auto m = std::make_shared<ArrayCount<Model>>(input_, *indices_, random_);
    if (axis_ != Eigen::Vector3f::Zero() && m->getAxis() != axis_) m->setAxis(axis_);
    if (eps_angle_ != 0.0 && m->getEpsAngle() != eps_angle_) m->setEpsAngle(eps_angle_);
    model_ = m;
    return true;
  }
};

// One PCL RANSAC run over `idx`; false when it found no plane.
bool ransac_once(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud, const pcl::IndicesPtr& idx,
                 const Vec3& axis, PlaneRansac::Axis kind, double distance, double max_angle_rad,
                 int iterations, Plane& plane, pcl::Indices& inliers) {
  // Deterministic (fixed seed) so segment ids stay the same across identical runs.
  Segmentation seg;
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
