// PLY and PCD through PCL's readers: these formats have many variants
// (ascii, binary, compressed, organised clouds) that PCL already handles.
#include <pcl/PolygonMesh.h>
#include <pcl/console/print.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstring>
#include <sstream>

#include "error.h"
#include "import.h"

namespace holo {
namespace {

bool has_field(const pcl::PCLPointCloud2& c, const char* name) {
  for (const auto& f : c.fields)
    if (f.name == name) return true;
  return false;
}

// PCL's readers trust their input: a PCD without a header or a binary body
// shorter than its header claims crashes them. The header is checked here
// first so that such files get an error instead.
void preflight_pcd(const std::string& path) {
  const std::string bytes = read_file_bytes(path);
  size_t pos = 0, line = 0, points = 0, record = 0;
  std::vector<size_t> sizes, counts;
  bool have_fields = false;
  std::string data;
  while (pos < bytes.size() && data.empty()) {
    size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) end = bytes.size();
    ++line;
    std::string l = bytes.substr(pos, end - pos);
    pos = end + 1;
    if (!l.empty() && l.back() == '\r') l.pop_back();
    if (l.empty() || l[0] == '#') continue;
    std::istringstream in(l);
    std::string key;
    in >> key;
    auto numbers = [&](std::vector<size_t>& out) {
      size_t v;
      while (in >> v) out.push_back(v);
    };
    if (key == "VERSION" || key == "TYPE" || key == "VIEWPOINT" || key == "WIDTH" ||
        key == "HEIGHT") {
    } else if (key == "FIELDS") {
      have_fields = true;
    } else if (key == "SIZE") {
      numbers(sizes);
    } else if (key == "COUNT") {
      numbers(counts);
    } else if (key == "POINTS") {
      in >> points;
    } else if (key == "DATA") {
      in >> data;
    } else {
      throw InputError(path, "line " + std::to_string(line),
                       "not a PCD header line (not a PCD file?)");
    }
  }
  if (!have_fields || data.empty() || sizes.empty())
    throw InputError(path, "", "PCD header lacks FIELDS, SIZE or DATA (not a PCD file?)");
  for (size_t i = 0; i < sizes.size(); ++i)
    record += sizes[i] * (i < counts.size() ? counts[i] : 1);
  const size_t body = pos <= bytes.size() ? bytes.size() - pos : 0;
  if (data == "binary" && points * record > body)
    throw InputError(path, "byte " + std::to_string(pos),
                     "binary data holds " + std::to_string(body) + " bytes, the header needs " +
                         std::to_string(points * record) + " (truncated file?)");
  if (data == "binary_compressed") {
    if (body < 8)
      throw InputError(path, "byte " + std::to_string(pos), "truncated compressed data");
    uint32_t compressed = 0;
    std::memcpy(&compressed, bytes.data() + pos, 4);
    if (compressed > body - 8)
      throw InputError(path, "byte " + std::to_string(pos), "compressed data is truncated");
  }
}

void preflight_ply(const std::string& path) {
  const std::string head = read_file_bytes(path).substr(0, 4096);
  if (head.rfind("ply", 0) != 0 || (head[3] != '\n' && head[3] != '\r'))
    throw InputError(path, "byte 0", "does not start with 'ply' (not a PLY file?)");
  if (head.find("end_header") == std::string::npos)
    throw InputError(path, "", "no end_header in the first 4 KiB (not a PLY file?)");
}

// A point cloud: NaN entries are how organised clouds mark "no return".
void take_points(const pcl::PointCloud<pcl::PointXYZ>& xyz, const std::string& path, Scan& scan) {
  scan.points.positions.reserve(xyz.size());
  for (const auto& p : xyz) {
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
      scan.points.positions.emplace_back(p.x, p.y, p.z);
    else
      ++scan.dropped_nonfinite_points;
  }
  if (scan.points.empty()) throw InputError(path, "", "every point is NaN or infinite");
}

// A mesh: polygons fanned into triangles, every index checked.
void take_mesh(const pcl::PolygonMesh& pm, const pcl::PointCloud<pcl::PointXYZ>& xyz,
               const std::string& path, Scan& scan) {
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
}

}  // namespace

Scan load_with_pcl(const std::string& path, const std::string& format) {
  // PCL prints its own errors; we throw ours, which name the file.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  if (format == "pcd") preflight_pcd(path);
  if (format == "ply") preflight_ply(path);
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
  if (rc < 0)
    throw InputError(path, "", "cannot parse " + format + " file (malformed or truncated)");
  if (!has_field(pm.cloud, "x") || !has_field(pm.cloud, "y") || !has_field(pm.cloud, "z"))
    throw InputError(path, "", "no x, y, z fields");
  pcl::PointCloud<pcl::PointXYZ> xyz;
  pcl::fromPCLPointCloud2(pm.cloud, xyz);
  if (xyz.empty()) throw InputError(path, "", "no points in file");
  if (pm.polygons.empty())
    take_points(xyz, path, scan);
  else
    take_mesh(pm, xyz, path, scan);
  return scan;
}

}  // namespace holo
