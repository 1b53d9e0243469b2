// holorecon_pcl_way SCAN.obj: the plain PCL way of finding a room's planes as
// a whole process, the baseline scripts/bench-process.py times `holorecon run
// --until walls` against: the OBJ's vertices read as such a program reads
// them (a std::getline loop into a pcl::PointCloud: PCL's OBJReader is several
// times slower and would flatter the ratio), a voxel grid, RANSAC the
// horizontal and then the vertical planes.
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "pcl_plain_loop.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: holorecon_pcl_way SCAN.obj\n");
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "holorecon_pcl_way: cannot read %s\n", argv[1]);
    return 2;
  }
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  std::string line;
  while (std::getline(in, line)) {
    pcl::PointXYZ p;
    if (line.size() > 2 && line[0] == 'v' && line[1] == ' ' &&
        std::sscanf(line.c_str() + 2, "%f %f %f", &p.x, &p.y, &p.z) == 3)
      cloud->push_back(p);
  }
  pcl::PointCloud<pcl::PointXYZ>::Ptr down(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::VoxelGrid<pcl::PointXYZ> vg;  // the leaf of holorecon's downsample stage
  vg.setInputCloud(cloud);
  vg.setLeafSize(0.04f, 0.04f, 0.04f);
  vg.filter(*down);
  // What a PCL user would write for a room: the floor and the ceiling, then
  // up to 8 walls of at least 200 points (0.3 m2 at this leaf).
  const size_t horizontal = holo::bench::sac_loop(down, pcl::SACMODEL_PERPENDICULAR_PLANE, 600, 2);
  const size_t vertical = holo::bench::sac_loop(down, pcl::SACMODEL_PARALLEL_PLANE, 200, 8);
  std::printf("%zu points, %zu after the voxel grid, %zu horizontal and %zu vertical planes\n",
              cloud->size(), down->size(), horizontal, vertical);
  return 0;
}
