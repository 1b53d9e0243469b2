// holorecon_pcl_way SCAN.obj: the plain PCL way of finding a room's planes as
// a whole process (read the OBJ with PCL, voxel grid, RANSAC the horizontal
// and the vertical planes), the baseline scripts/bench-process.py times
// `holorecon run --until walls` against. PCL 1.13's OBJReader needs LF line
// endings (it crashes on CRLF files), so the script hands it an LF copy.
#include <pcl/PolygonMesh.h>
#include <pcl/conversions.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/io/obj_io.h>

#include <cstdio>

#include "pcl_plain_loop.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: holorecon_pcl_way SCAN.obj\n");
    return 2;
  }
  pcl::PolygonMesh mesh;
  if (pcl::io::loadOBJFile(argv[1], mesh) != 0) {
    std::fprintf(stderr, "holorecon_pcl_way: cannot read %s\n", argv[1]);
    return 2;
  }
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::fromPCLPointCloud2(mesh.cloud, *cloud);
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
