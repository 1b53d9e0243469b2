// check_mesh, on which every watertightness assertion rests, shown meshes
// whose answers are known by construction: closed, open, inverted, one face
// flipped, an edge in three faces, two parts touching at a corner, two parts
// crossing, faces with a repeated or missing corner.
#include <gtest/gtest.h>

#include "mesh/mesh_check.h"

namespace holo::testing {
namespace {

// A tetrahedron with corners at o, o + x, o + y, o + z, faces outward.
void add_tetra(Mesh& m, const Vec3& o, float s = 1) {
  const uint32_t b = uint32_t(m.vertices.size());
  m.vertices.push_back(o);
  m.vertices.push_back(o + Vec3(s, 0, 0));
  m.vertices.push_back(o + Vec3(0, s, 0));
  m.vertices.push_back(o + Vec3(0, 0, s));
  for (const Tri& t : {Tri{0, 2, 1}, Tri{0, 1, 3}, Tri{0, 3, 2}, Tri{1, 2, 3}}) {
    m.triangles.push_back({b + t[0], b + t[1], b + t[2]});
    m.triangle_group.push_back(0);
  }
  if (m.group_names.empty()) m.group_names.push_back("part");
}

Mesh tetra(float s = 1) {
  Mesh m;
  add_tetra(m, Vec3(0, 0, 0), s);
  return m;
}

TEST(MeshCheck, AClosedOutwardTetrahedronIsWatertightWithItsVolume) {
  const MeshCheck c = check_mesh(tetra(2));
  EXPECT_TRUE(c.watertight()) << c.describe();
  EXPECT_NEAR(c.volume, 8.0 / 6.0, 1e-6);
  EXPECT_EQ(c.describe(), "watertight");
}

TEST(MeshCheck, AMissingFaceLeavesThreeOpenEdges) {
  Mesh m = tetra();
  m.triangles.pop_back();
  m.triangle_group.pop_back();
  const MeshCheck c = check_mesh(m);
  EXPECT_FALSE(c.closed);
  EXPECT_FALSE(c.watertight());
  EXPECT_EQ(c.boundary_edges, 3u);
  EXPECT_NE(c.describe().find("3 open edges"), std::string::npos) << c.describe();
}

TEST(MeshCheck, AllFacesInwardIsClosedAndOrientedButNotWatertight) {
  Mesh m = tetra();
  for (Tri& t : m.triangles) std::swap(t[1], t[2]);
  const MeshCheck c = check_mesh(m);
  EXPECT_TRUE(c.closed);
  EXPECT_TRUE(c.oriented);
  EXPECT_FALSE(c.outward);
  EXPECT_FALSE(c.watertight());
  EXPECT_LT(c.volume, 0);
  EXPECT_NE(c.describe().find("inward"), std::string::npos);
}

TEST(MeshCheck, OneFlippedFaceMisorientsItsThreeEdges) {
  Mesh m = tetra();
  std::swap(m.triangles[3][1], m.triangles[3][2]);
  const MeshCheck c = check_mesh(m);
  EXPECT_TRUE(c.closed);
  EXPECT_FALSE(c.oriented);
  EXPECT_EQ(c.misoriented_edges, 3u);
  EXPECT_FALSE(c.watertight());
}

TEST(MeshCheck, AFinOnAnEdgeMakesItNonManifold) {
  Mesh m = tetra();
  m.vertices.push_back(Vec3(0.5f, -1, 0));  // a third face on edge 0-1
  m.triangles.push_back({0, 1, 4});
  m.triangle_group.push_back(0);
  const MeshCheck c = check_mesh(m);
  EXPECT_EQ(c.nonmanifold_edges, 1u);
  EXPECT_EQ(c.boundary_edges, 2u);
  EXPECT_FALSE(c.watertight());
}

TEST(MeshCheck, TwoPartsTouchingAtACornerArePinched) {
  // The second tetrahedron's corner o is the first's corner (1, 0, 0): one
  // shared vertex, every edge in two faces.
  Mesh m = tetra();
  const uint32_t b = uint32_t(m.vertices.size());
  add_tetra(m, Vec3(1, 0, 0));
  for (size_t t = 4; t < m.triangles.size(); ++t)
    for (uint32_t& v : m.triangles[t])
      if (v == b) v = 1;
  const MeshCheck c = check_mesh(m);
  EXPECT_EQ(c.boundary_edges, 0u);
  EXPECT_EQ(c.nonmanifold_edges, 0u);
  EXPECT_EQ(c.pinched_vertices, 1u);
  EXPECT_FALSE(c.closed);
  EXPECT_FALSE(c.watertight());
  EXPECT_NE(c.describe().find("touch"), std::string::npos) << c.describe();
}

TEST(MeshCheck, TwoClosedPartsThatCrossSelfIntersect) {
  Mesh m = tetra(2);
  add_tetra(m, Vec3(0.3f, 0.3f, 0.3f), 2);  // its own vertices, through the first's faces
  const MeshCheck c = check_mesh(m);
  EXPECT_TRUE(c.closed);
  EXPECT_TRUE(c.oriented);
  EXPECT_TRUE(c.self_intersecting);
  EXPECT_FALSE(c.watertight());
  // Apart, the same two parts are a watertight mesh.
  Mesh apart = tetra(2);
  add_tetra(apart, Vec3(5, 0, 0), 2);
  EXPECT_TRUE(check_mesh(apart).watertight()) << check_mesh(apart).describe();
}

TEST(MeshCheck, FacesWithARepeatedOrMissingCornerAreBad) {
  Mesh m = tetra();
  m.triangles.push_back({0, 0, 1});
  m.triangles.push_back({0, 1, 99});
  m.triangle_group.insert(m.triangle_group.end(), 2, 0);
  const MeshCheck c = check_mesh(m);
  EXPECT_EQ(c.bad_faces, 2u);
  EXPECT_FALSE(c.closed);
  EXPECT_FALSE(c.watertight());
}

TEST(MeshCheck, OrientOutwardMendsMixedFaces) {
  Mesh m = tetra();
  std::swap(m.triangles[0][1], m.triangles[0][2]);
  std::swap(m.triangles[2][1], m.triangles[2][2]);
  orient_outward(m);
  EXPECT_TRUE(check_mesh(m).watertight()) << check_mesh(m).describe();
}

}  // namespace
}  // namespace holo::testing
