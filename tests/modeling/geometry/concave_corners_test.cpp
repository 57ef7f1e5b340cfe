#include "modeling/geometry/concave_corners.hpp"

#include "modeling/geometry/mesh_topology.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/geometry/vertex_normals.hpp"

#include <gtest/gtest.h>

namespace srps::modeling {
namespace {

std::vector<ConcaveCorner> cornersOf(const Mesh& mesh) {
  return findConcaveCorners(mesh, analyzeTopology(mesh), areaWeightedVertexNormals(mesh));
}

// A 2×2×2 block of unit voxels with the listed ones left empty.
Mesh blockWithout(std::initializer_list<std::array<int, 3>> empty, int n = 2) {
  VoxelGrid grid(n, n, n, 1.0, Eigen::Vector3d::Zero());
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) grid.set(i, j, k, true);
  for (const auto& v : empty) grid.set(v[0], v[1], v[2], false);
  return makeVoxelSurface(grid);
}

TEST(ConcaveCorners, CubeHasNone) {
  EXPECT_TRUE(cornersOf(makeBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones())).empty());
}

TEST(ConcaveCorners, ConvexSphereHasNone) {
  EXPECT_TRUE(cornersOf(makeIcosphere(Eigen::Vector3d::Zero(), 1.0, 3)).empty());
}

TEST(ConcaveCorners, CubeWithAnOctantRemovedHasExactlyTheInnerVertex) {
  const Mesh mesh = blockWithout({{1, 1, 1}});
  const auto corners = cornersOf(mesh);
  ASSERT_EQ(corners.size(), 1u);
  const ConcaveCorner& c = corners[0];
  EXPECT_TRUE(c.position.isApprox(Eigen::Vector3d(1, 1, 1)));
  EXPECT_TRUE(mesh.vertices[static_cast<std::size_t>(c.vertex)].isApprox(Eigen::Vector3d(1, 1, 1)));
  // The three inner faces have outward normals +x, +y, +z: the vertex normal is along the
  // octant diagonal, pointing into the removed octant.
  const Eigen::Vector3d diagonal = Eigen::Vector3d::Ones().normalized();
  EXPECT_NEAR(c.normal.normalized().dot(diagonal), 1.0, 1e-12);
  EXPECT_NEAR(c.plane_normal.dot(diagonal), 1.0, 1e-9);
  // The three axis edges make asin(1/√3) with the plane x + y + z = 3.
  EXPECT_NEAR(c.edge_elevation, std::asin(1.0 / std::sqrt(3.0)), 1e-9);
}

TEST(ConcaveCorners, AReflexEdgeAloneMakesNoConcaveCorner) {
  // An L-shaped prism: a concave edge along z, but at its ends the edges spread over more than
  // a half-space.
  VoxelGrid grid(2, 2, 1, 1.0, Eigen::Vector3d::Zero());
  grid.set(0, 0, 0, true);
  grid.set(1, 0, 0, true);
  grid.set(0, 1, 0, true);
  EXPECT_TRUE(cornersOf(makeVoxelSurface(grid)).empty());
}

TEST(ConcaveCorners, EveryCornerOfABoxShapedCavityIsConcave) {
  // A 3×3×3 block with its centre voxel hollow: the cavity's eight corners are concave (the
  // object surrounds them), the block's own eight corners are convex.
  const Mesh mesh = blockWithout({{1, 1, 1}}, 3);
  const auto corners = cornersOf(mesh);
  ASSERT_EQ(corners.size(), 8u);
  for (const auto& c : corners) {
    for (int axis = 0; axis < 3; ++axis)
      EXPECT_TRUE(c.position[axis] == 1.0 || c.position[axis] == 2.0) << c.position.transpose();
    EXPECT_LT(c.normal.dot(c.position - Eigen::Vector3d::Constant(1.5)), 0.0);  // into the cavity
  }
}

TEST(ConcaveCorners, InsideOfASphericalCavityIsConcaveEverywhere) {
  Mesh cavity = makeIcosphere(Eigen::Vector3d::Zero(), 1.0, 2);
  for (auto& tri : cavity.triangles) std::swap(tri[1], tri[2]);  // the surface faces its centre
  EXPECT_EQ(cornersOf(cavity).size(), cavity.vertices.size());
}

TEST(ConcaveCorners, BoundaryVerticesAreNeverConcave) {
  Mesh cavity = makeIcosphere(Eigen::Vector3d::Zero(), 1.0, 1);
  for (auto& tri : cavity.triangles) std::swap(tri[1], tri[2]);
  const Eigen::Vector3i removed = cavity.triangles.back();
  cavity.triangles.pop_back();
  const auto corners = cornersOf(cavity);
  EXPECT_EQ(corners.size(), cavity.vertices.size() - 3);
  for (const auto& c : corners)
    for (int k = 0; k < 3; ++k) EXPECT_NE(c.vertex, removed[k]);
}

}  // namespace
}  // namespace srps::modeling
