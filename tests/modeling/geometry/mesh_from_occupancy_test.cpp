#include "modeling/geometry/mesh_from_occupancy.hpp"

#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "tests/support/thrown_message.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace srps::modeling {
namespace {

// Brute-force well-composedness, written from the definition: no critical 2×2 square around an
// edge, no critical 2×2×2 block (voxels outside the grid are empty).
bool wellComposed(const VoxelGrid& g) {
  for (int k = -1; k < g.nz; ++k)
    for (int j = -1; j < g.ny; ++j)
      for (int i = -1; i < g.nx; ++i) {
        int on[8];
        int count = 0;
        for (int c = 0; c < 8; ++c)
          count += on[c] = g.at(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
        // Every square of the block: faces x = const, y = const, z = const.
        const int squares[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                   {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
        for (const auto& s : squares) {
          const int n = on[s[0]] + on[s[1]] + on[s[2]] + on[s[3]];
          if (n == 2 && on[s[0]] == on[s[2]]) return false;
        }
        for (int c = 0; c < 4; ++c) {
          if (count == 2 && on[c] && on[7 - c]) return false;
          if (count == 6 && !on[c] && !on[7 - c]) return false;
        }
      }
  return true;
}

VoxelGrid randomGrid(int n, double density, unsigned seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution on(density);
  VoxelGrid grid(n, n, n, 0.1, Eigen::Vector3d(-1, 0.5, 2));
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) grid.set(i, j, k, on(rng));
  return grid;
}

TEST(MeshFromOccupancy, WellComposedFillGivesAClosedManifoldVoxelSurfaceOnRandomGrids) {
  for (const unsigned seed : {1u, 2u, 3u, 4u}) {
    for (const double density : {0.2, 0.5, 0.8}) {
      const VoxelGrid original = randomGrid(9, density, seed);
      VoxelGrid grid = original;
      ASSERT_FALSE(wellComposed(grid) && density == 0.5) << "the random grid should need repairs";
      const std::size_t added = makeWellComposed(grid);
      EXPECT_TRUE(wellComposed(grid)) << "seed " << seed << " density " << density;
      std::size_t extra = 0;
      for (std::size_t p = 0; p < grid.occupied.size(); ++p) {
        extra += !original.occupied[p] && grid.occupied[p];
        EXPECT_FALSE(original.occupied[p] && !grid.occupied[p]);
      }
      EXPECT_EQ(extra, added);
      const Mesh mesh = makeVoxelSurface(grid);
      const MeshTopology topology = analyzeTopology(mesh);
      EXPECT_TRUE(topology.closed()) << topology.boundary_edges.size() << " boundary, "
                                     << topology.nonmanifold_edges.size() << " non-manifold edges";
      EXPECT_TRUE(topology.consistentlyOriented());
    }
  }
}

VoxelGrid ball(int n, double radius_cells) {
  VoxelGrid grid(n, n, n, 1.0 / n, Eigen::Vector3d::Zero());
  const double c = n / 2.0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        grid.set(i, j, k, std::hypot(i + 0.5 - c, j + 0.5 - c, k + 0.5 - c) <= radius_cells);
  return grid;
}

TEST(MeshFromOccupancy, BallBecomesAClosedOutwardMeshOfTheRequestedSizeAndVolume) {
  const int n = 40;
  const VoxelGrid grid = ball(n, 15.0);
  std::size_t voxels = 0;
  for (const bool v : grid.occupied) voxels += v;
  const double voxel_volume = static_cast<double>(voxels) / (n * n * n);
  OccupancyMeshOptions options;
  options.target_triangles = 2000;
  OccupancyMeshReport report;
  const Mesh mesh = meshFromOccupancy(grid, options, &report);
  const MeshTopology topology = analyzeTopology(mesh);
  EXPECT_TRUE(topology.closed());
  EXPECT_TRUE(topology.consistentlyOriented());
  EXPECT_TRUE(topology.degenerate_triangles.empty()) << topology.degenerate_triangles.size();
  EXPECT_EQ(topology.components, 1);
  EXPECT_TRUE(report.closed && report.manifold);
  EXPECT_GT(report.voxel_triangles, 8000u);
  EXPECT_LE(mesh.triangleCount(), 2000u);
  EXPECT_GE(mesh.triangleCount(), 1900u);
  // Outward and not shrunk: within 3 % of the voxels' volume and of the true ball's.
  const double volume = signedVolume(mesh);
  EXPECT_NEAR(volume / voxel_volume, 1.0, 0.03);
  EXPECT_NEAR(volume / (4.0 / 3.0 * std::numbers::pi * std::pow(15.0 / n, 3)), 1.0, 0.03);
  // Smoothing took the staircase off: every vertex close to the sphere of radius 15 cells.
  for (const auto& v : mesh.vertices)
    EXPECT_NEAR((v - Eigen::Vector3d::Constant(0.5)).norm() * n, 15.0, 1.0);
}

TEST(MeshFromOccupancy, DiagonalVoxelsAreJoinedNotLeftTouchingAlongAnEdge) {
  VoxelGrid grid(3, 3, 3, 1.0, Eigen::Vector3d::Zero());
  grid.set(0, 0, 0, true);
  grid.set(1, 1, 0, true);
  ASSERT_FALSE(analyzeTopology(makeVoxelSurface(grid)).closed());
  OccupancyMeshReport report;
  const Mesh mesh = meshFromOccupancy(grid, {}, &report);
  EXPECT_EQ(report.filled_voxels, 1u);
  EXPECT_TRUE(analyzeTopology(mesh).closed());
  EXPECT_GT(signedVolume(mesh), 0);
}

TEST(MeshFromOccupancy, AnEmptyGridMakesAnEmptyMesh) {
  EXPECT_TRUE(meshFromOccupancy(VoxelGrid(2, 2, 2, 1.0, Eigen::Vector3d::Zero())).empty());
}

TEST(MeshFromOccupancy, VoxelSurfaceTrianglesAreCountedWithoutBuildingTheSurface) {
  // A block of 3 x 4 x 5 voxels has 2 (3·4 + 4·5 + 3·5) = 94 square faces, two triangles each,
  // inside the grid or against its border (the outside counts as empty).
  for (const int offset : {1, 0}) {
    VoxelGrid grid(5, 6, 7, 0.01, Eigen::Vector3d::Zero());
    for (int k = 0; k < 5; ++k)
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 3; ++i) grid.set(i + offset, j + offset, k + offset, true);
    EXPECT_EQ(voxelSurfaceTriangleCount(grid), 188u) << "offset " << offset;
    EXPECT_EQ(makeVoxelSurface(grid).triangleCount(), 188u) << "offset " << offset;
  }
  for (const unsigned seed : {5u, 6u, 7u})
    for (const double density : {0.1, 0.5, 0.9}) {
      const VoxelGrid grid = randomGrid(11, density, seed);
      EXPECT_EQ(voxelSurfaceTriangleCount(grid), makeVoxelSurface(grid).triangleCount())
          << "seed " << seed << " density " << density;
    }
}

TEST(MeshFromOccupancy, AVoxelSurfaceBeyondItsBoundIsRefusedWithItsSize) {
  const VoxelGrid grid = ball(40, 15.0);
  VoxelGrid composed = grid;
  makeWellComposed(composed);
  const std::size_t triangles = makeVoxelSurface(composed).triangleCount();
  OccupancyMeshOptions options;
  options.target_triangles = 2000;
  options.max_voxel_triangles = triangles - 1;
  const std::string message =
      test::thrownMessage<VoxelSurfaceTooLarge>([&] { (void)meshFromOccupancy(grid, options); });
  EXPECT_EQ(message, "the voxel surface has " + std::to_string(triangles) +
                         " triangles, more than the " + std::to_string(triangles - 1) + " allowed");
  options.max_voxel_triangles = triangles;
  OccupancyMeshReport report;
  EXPECT_EQ(meshFromOccupancy(grid, options, &report).triangleCount(), report.triangles);
  EXPECT_EQ(report.voxel_triangles, triangles);
  EXPECT_LE(report.triangles, 2000u);
}

// A 7³ block with a 3³ cavity inside and a 2 × 1 × 1 pocket open to one face: the cavity is
// filled (27 voxels), the pocket is not; the mesh is then one piece.
TEST(FillEnclosedVoids, FillsOnlyWhatNoFacePathJoinsToTheOutside) {
  VoxelGrid grid(9, 9, 9, 0.01, Eigen::Vector3d::Zero());
  for (int k = 1; k < 8; ++k)
    for (int j = 1; j < 8; ++j)
      for (int i = 1; i < 8; ++i) grid.set(i, j, k, true);
  for (int k = 3; k < 6; ++k)
    for (int j = 3; j < 6; ++j)
      for (int i = 3; i < 6; ++i) grid.set(i, j, k, false);
  grid.set(1, 1, 4, false);  // pocket: open through the face x = 1 ...
  grid.set(2, 1, 4, false);  // ... and two voxels deep
  const std::size_t occupied_before = std::count(grid.occupied.begin(), grid.occupied.end(), true);
  VoxelGrid filled = grid;
  EXPECT_EQ(fillEnclosedVoids(filled), 27u);
  EXPECT_TRUE(filled.at(4, 4, 4));
  EXPECT_FALSE(filled.at(1, 1, 4));
  EXPECT_FALSE(filled.at(2, 1, 4));
  EXPECT_EQ(std::count(filled.occupied.begin(), filled.occupied.end(), true),
            static_cast<std::ptrdiff_t>(occupied_before + 27));

  OccupancyMeshReport report;
  const Mesh with = meshFromOccupancy(grid, {.smoothing_iterations = 0}, &report);
  EXPECT_EQ(report.void_voxels, 27u);
  EXPECT_EQ(report.pieces, 1u);
  OccupancyMeshOptions keep_voids;
  keep_voids.smoothing_iterations = 0;
  keep_voids.fill_enclosed_voids = false;
  meshFromOccupancy(grid, keep_voids, &report);
  EXPECT_EQ(report.void_voxels, 0u);
  EXPECT_EQ(report.pieces, 2u) << "the cavity's own surface";
  EXPECT_GT(with.triangleCount(), 0u);
}

}  // namespace
}  // namespace srps::modeling

namespace srps::modeling {
namespace {

TEST(KeepLargestComponent, RemovesSmallerPiecesAndKeepsDiagonalContacts) {
  VoxelGrid grid(10, 10, 10, 0.01, Eigen::Vector3d::Zero());
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) grid.set(i, j, k, true);  // 27 voxels
  grid.set(3, 3, 3, true);  // touches the block at a corner only: the same piece
  grid.set(7, 7, 7, true);  // a ghost of two voxels
  grid.set(7, 7, 8, true);
  grid.set(9, 0, 0, true);  // and one of one
  EXPECT_EQ(keepLargestComponent(grid), 3u);
  EXPECT_TRUE(grid.at(3, 3, 3));
  EXPECT_TRUE(grid.at(1, 1, 1));
  EXPECT_FALSE(grid.at(7, 7, 7));
  EXPECT_FALSE(grid.at(9, 0, 0));
  EXPECT_EQ(std::count(grid.occupied.begin(), grid.occupied.end(), true), 28);
  EXPECT_EQ(keepLargestComponent(grid), 0u);  // one piece left
  VoxelGrid empty(2, 2, 2, 1.0, Eigen::Vector3d::Zero());
  EXPECT_EQ(keepLargestComponent(empty), 0u);
}

}  // namespace
}  // namespace srps::modeling
