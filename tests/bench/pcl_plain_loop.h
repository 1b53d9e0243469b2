// The plain PCL way of finding a room's planes, shared by the in-process
// benchmark (bench_baselines.cpp) and the whole-process one (pcl_way.cpp).
#pragma once

#include <pcl/ModelCoefficients.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <cmath>

namespace holo::bench {

// SACSegmentation with an axis on the whole cloud, inliers extracted, until
// the plane found is small. No normal filter, no validation (which is why it
// reports furniture faces as walls).
inline size_t sac_loop(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud, int model,
                       size_t min_inliers, int max_planes) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr rest(new pcl::PointCloud<pcl::PointXYZ>(*cloud));
  size_t planes = 0;
  for (int k = 0; k < max_planes && rest->size() > min_inliers; ++k) {
    pcl::SACSegmentation<pcl::PointXYZ> seg;
    seg.setOptimizeCoefficients(true);
    seg.setModelType(model);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setAxis(Eigen::Vector3f(0, 1, 0));
    seg.setEpsAngle(3 * M_PI / 180);
    seg.setDistanceThreshold(0.03);
    seg.setMaxIterations(1000);
    seg.setInputCloud(rest);
    pcl::PointIndices::Ptr inl(new pcl::PointIndices);
    pcl::ModelCoefficients coeff;
    seg.segment(*inl, coeff);
    if (inl->indices.size() < min_inliers) break;
    ++planes;
    pcl::ExtractIndices<pcl::PointXYZ> ex;
    ex.setInputCloud(rest);
    ex.setIndices(inl);
    ex.setNegative(true);
    pcl::PointCloud<pcl::PointXYZ>::Ptr next(new pcl::PointCloud<pcl::PointXYZ>);
    ex.filter(*next);
    rest = next;
  }
  return planes;
}

}  // namespace holo::bench
