#include "plane_fit.h"

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace holo {

Plane fit_plane(const std::vector<Vec3>& points, const std::vector<uint32_t>& idx) {
  Vec3d mean = Vec3d::Zero();
  for (uint32_t i : idx) mean += points[i].cast<double>();
  mean /= double(idx.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (uint32_t i : idx) {
    const Vec3d d = points[i].cast<double>() - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  Plane p;
  p.normal = es.eigenvectors().col(0).normalized();  // smallest eigenvalue
  p.d = -p.normal.dot(mean);
  return p;
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  const size_t k = std::min(values.size() - 1, size_t(q * double(values.size() - 1) + 0.5));
  std::nth_element(values.begin(), values.begin() + long(k), values.end());
  return values[k];
}

}  // namespace holo
