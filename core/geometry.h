// Plain geometric data shared by every stage: triangle meshes and point clouds.
// Only Eigen is included here (Core, and Geometry for cross products); PCL
// and CGAL stay inside .cpp files.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace holo {

using Vec3 = Eigen::Vector3f;
using Vec3d = Eigen::Vector3d;
using Tri = std::array<uint32_t, 3>;

// A triangle mesh cut into groups (HoloLens spatial surfaces). Every
// triangle remembers its group so chunks can be shown and removed.
struct Mesh {
  std::vector<Vec3> vertices;
  std::vector<Tri> triangles;
  std::vector<uint32_t> triangle_group;  // one per triangle, index into group_names
  // Empty, or one per triangle: its index in the mesh as read (kept through
  // cleaning, so what is drawn for a triangle does not hang on which others
  // were removed).
  std::vector<uint32_t> triangle_source;
  std::vector<std::string> group_names;

  size_t vertex_count() const { return vertices.size(); }
  size_t triangle_count() const { return triangles.size(); }
  bool empty() const { return triangles.empty(); }

  // Unnormalised normal (v1 - v0) x (v2 - v0); its length is twice the area.
  Vec3 face_cross(size_t t) const {
    const Tri& f = triangles[t];
    return (vertices[f[1]] - vertices[f[0]]).cross(vertices[f[2]] - vertices[f[0]]);
  }
  double area() const;
};

// A point cloud with optional per-point normals and segment labels.
// labels[i] == kUnlabelled for points that belong to no segment.
struct PointCloud {
  static constexpr int32_t kUnlabelled = -1;
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;    // empty or one per point
  std::vector<int32_t> labels;  // empty or one per point

  size_t size() const { return positions.size(); }
  bool empty() const { return positions.empty(); }
  bool has_normals() const { return !normals.empty(); }
  void reserve(size_t n);
  void push_back(const Vec3& p, const Vec3& n);
};

// An infinite plane a*x + b*y + c*z + d = 0 with |(a, b, c)| = 1.
struct Plane {
  Vec3d normal{0, 1, 0};
  double d = 0;
  double signed_distance(const Vec3d& p) const { return normal.dot(p) + d; }
  std::array<double, 4> coefficients() const { return {normal.x(), normal.y(), normal.z(), d}; }
};

// Axis-aligned bounding box.
struct Box3 {
  Vec3 min{1e30f, 1e30f, 1e30f};
  Vec3 max{-1e30f, -1e30f, -1e30f};
  void extend(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  bool valid() const { return min.x() <= max.x(); }
  Vec3 size() const { return valid() ? Vec3(max - min) : Vec3::Zero(); }
};

Box3 bounds(const std::vector<Vec3>& points);

}  // namespace holo
