// PLY and PCD through PCL's readers: these formats have many variants
// (ascii, binary, compressed, organised clouds) that PCL already handles.
#include <pcl/PolygonMesh.h>
#include <pcl/conversions.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <cmath>

#include "error.h"
#include "import.h"

namespace holo {
namespace {

bool has_field(const pcl::PCLPointCloud2& c, const char* name) {
  for (const auto& f : c.fields)
    if (f.name == name) return true;
  return false;
}

}  // namespace

Scan load_with_pcl(const std::string& path, const std::string& format) {
  // PCL prints its own errors; we throw ours, which name the file.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  Scan scan;
  scan.path = path;
  scan.format = format;
  pcl::PolygonMesh pm;
  int rc = -1;
  try {
    if (format == "ply") {
      rc = pcl::io::loadPLYFile(path, pm);  // faces are optional: a PLY may be a cloud
    } else {
      rc = pcl::io::loadPCDFile(path, pm.cloud);
    }
  } catch (const std::exception& e) {
    throw InputError(path, "", std::string("cannot parse ") + format + ": " + e.what());
  }
  if (rc < 0) throw InputError(path, "", "cannot parse " + format + " file (malformed or truncated)");
  if (!has_field(pm.cloud, "x") || !has_field(pm.cloud, "y") || !has_field(pm.cloud, "z"))
    throw InputError(path, "", "no x, y, z fields");

  pcl::PointCloud<pcl::PointXYZ> xyz;
  pcl::fromPCLPointCloud2(pm.cloud, xyz);
  if (xyz.empty()) throw InputError(path, "", "no points in file");

  if (pm.polygons.empty()) {
    // A point cloud: NaN entries are how organised clouds mark "no return".
    scan.points.positions.reserve(xyz.size());
    for (const auto& p : xyz) {
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
        scan.points.positions.emplace_back(p.x, p.y, p.z);
      else
        ++scan.dropped_nonfinite_points;
    }
    if (scan.points.empty()) throw InputError(path, "", "every point is NaN or infinite");
    return scan;
  }

  Mesh& m = scan.mesh;
  m.vertices.reserve(xyz.size());
  for (size_t i = 0; i < xyz.size(); ++i) {
    const auto& p = xyz[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError(path, "vertex " + std::to_string(i), "coordinate is NaN or infinite");
    m.vertices.emplace_back(p.x, p.y, p.z);
  }
  m.group_names.push_back("mesh");
  for (size_t f = 0; f < pm.polygons.size(); ++f) {
    const auto& idx = pm.polygons[f].vertices;
    if (idx.size() < 3) continue;
    for (const auto v : idx)
      if (v < 0 || size_t(v) >= m.vertices.size())
        throw InputError(path, "face " + std::to_string(f),
                         "index " + std::to_string(v) + " out of range");
    for (size_t i = 1; i + 1 < idx.size(); ++i) {
      m.triangles.push_back({uint32_t(idx[0]), uint32_t(idx[i]), uint32_t(idx[i + 1])});
      m.triangle_group.push_back(0);
    }
  }
  if (m.triangles.empty()) throw InputError(path, "", "no triangles in file");
  return scan;
}

}  // namespace holo
