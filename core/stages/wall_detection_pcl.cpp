#include <cmath>

#include "plane_ransac.h"
#include "wall_detection.h"

namespace holo {

InlierSets detect_walls_pcl(const PointCloud& cloud, std::vector<uint32_t> rest,
                            const WallDetectionParams& p, const DetectionStep& step) {
  InlierSets out;
  PlaneRansac ransac(cloud.positions);
  std::vector<uint32_t> inl;
  std::vector<char> used(cloud.size(), 0);
  for (int k = 0; k < p.max_planes && rest.size() >= p.min_points; ++k) {
    // Progress by planes searched, moving within each search.
    auto tick = [&](double within) { step((k + within) / p.max_planes); };
    tick(0);
    Plane pl;
    if (!ransac.find(rest, Vec3(0, 1, 0), PlaneRansac::Axis::kNormalAcross, p.distance,
                     p.max_tilt_rad, p.iterations, pl, inl, tick))
      break;
    if (inl.size() < p.min_points) break;  // the largest plane left is too small
    std::vector<uint32_t> agree;
    for (uint32_t i : inl) {
      used[i] = 1;
      if (std::abs(cloud.normals[i].cast<double>().dot(pl.normal)) >= p.cos_normal)
        agree.push_back(i);
    }
    std::erase_if(rest, [&](uint32_t i) { return used[i] != 0; });
    if (agree.size() >= p.min_points / 2) out.push_back(std::move(agree));
  }
  return out;
}

}  // namespace holo
