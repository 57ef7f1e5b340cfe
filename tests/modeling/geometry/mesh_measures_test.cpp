#include "modeling/geometry/mesh_measures.hpp"

#include "modeling/geometry/primitive_meshes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace srps::modeling {
namespace {

TEST(MeshMeasures, UnitCube) {
  const Mesh cube = makeBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  EXPECT_EQ(cube.vertexCount(), 8u);
  EXPECT_EQ(cube.triangleCount(), 12u);
  EXPECT_DOUBLE_EQ(surfaceArea(cube), 6.0);
  EXPECT_DOUBLE_EQ(signedVolume(cube), 1.0);
  const AlignedBox box = boundingBox(cube);
  EXPECT_EQ(box.min, Eigen::Vector3d::Zero());
  EXPECT_EQ(box.max, Eigen::Vector3d::Ones());
}

TEST(MeshMeasures, VolumeStaysAccurateFarFromTheOrigin) {
  const Eigen::Vector3d far(1e6, -2e6, 3e6);
  const Mesh box = makeBox(far, far + Eigen::Vector3d(0.1, 0.2, 0.3));
  // The box that doubles can hold there is not exactly 0.1 × 0.2 × 0.3: measure the stored one.
  const Eigen::Vector3d size = box.vertices[6] - box.vertices[0];
  ASSERT_TRUE(size.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3), 1e-8));
  EXPECT_NEAR(signedVolume(box), size.prod(), 1e-15 * size.prod() * 10);
  EXPECT_NEAR(surfaceArea(box),
              2 * (size.x() * size.y() + size.y() * size.z() + size.z() * size.x()), 1e-14);
}

TEST(MeshMeasures, CubeWithAnOctantRemoved) {
  VoxelGrid grid(2, 2, 2, 1.0, Eigen::Vector3d::Zero());
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) grid.set(i, j, k, !(i && j && k));
  const Mesh mesh = makeVoxelSurface(grid);
  EXPECT_DOUBLE_EQ(signedVolume(mesh), 7.0);
  EXPECT_DOUBLE_EQ(surfaceArea(mesh), 24.0);  // three unit squares move inside, none are lost
}

TEST(MeshMeasures, CentroidOfTheLShapedCube) {
  // Seven unit cubes of the 2×2×2 block: the missing octant's centre (1.5,1.5,1.5) pulls the
  // centroid to (8·1 − 1.5) / 7 on every axis.
  VoxelGrid grid(2, 2, 2, 1.0, Eigen::Vector3d::Zero());
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) grid.set(i, j, k, !(i && j && k));
  const auto centroid = volumeCentroid(makeVoxelSurface(grid));
  ASSERT_TRUE(centroid);
  EXPECT_LT((*centroid - Eigen::Vector3d::Constant(6.5 / 7.0)).norm(), 1e-14);
  Mesh inside_out = makeBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  for (auto& t : inside_out.triangles) std::swap(t[1], t[2]);
  EXPECT_FALSE(volumeCentroid(inside_out));
}

TEST(MeshMeasures, TessellatedSphereConvergesToTheAnalyticMeasures) {
  const double r = 0.7;
  const double area = 4 * std::numbers::pi * r * r,
               volume = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  double last_area_error = 1.0, last_volume_error = 1.0;
  for (int level = 1; level <= 6; ++level) {
    const Mesh sphere = makeIcosphere(Eigen::Vector3d(1, 2, 3), r, level);
    const double area_error = std::abs(surfaceArea(sphere) - area) / area;
    const double volume_error = std::abs(signedVolume(sphere) - volume) / volume;
    // Inscribed polyhedra: always smaller, and the error falls about fourfold per subdivision.
    EXPECT_LT(surfaceArea(sphere), area);
    EXPECT_LT(signedVolume(sphere), volume);
    EXPECT_LT(area_error, 0.4 * last_area_error) << "level " << level;
    EXPECT_LT(volume_error, 0.4 * last_volume_error) << "level " << level;
    last_area_error = area_error;
    last_volume_error = volume_error;
  }
  EXPECT_LT(last_area_error, 1e-3);
  EXPECT_LT(last_volume_error, 1e-3);
}

}  // namespace
}  // namespace srps::modeling
