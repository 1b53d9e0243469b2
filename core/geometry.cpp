#include "geometry.h"

namespace holo {

double Mesh::area() const {
  double a = 0;
  for (size_t t = 0; t < triangles.size(); ++t) a += 0.5 * face_cross(t).norm();
  return a;
}

void PointCloud::reserve(size_t n) {
  positions.reserve(n);
  normals.reserve(n);
}

void PointCloud::push_back(const Vec3& p, const Vec3& n) {
  positions.push_back(p);
  normals.push_back(n);
}

Box3 bounds(const std::vector<Vec3>& points) {
  Box3 b;
  for (const Vec3& p : points) b.extend(p);
  return b;
}

}  // namespace holo
