// Sharp edges: a cube's twelve creases (not its face diagonals), distances to them, and a
// finely tessellated sphere that has none.
#include "modeling/geometry/sharp_edges.hpp"

#include "modeling/geometry/primitive_meshes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace srps::modeling {
namespace {

TEST(SharpEdges, CubeCreasesAndTheirDistances) {
  const Mesh cube = makeBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  const SharpEdges edges(cube, analyzeTopology(cube), std::numbers::pi / 6, 0.1);
  EXPECT_EQ(edges.size(), 12u);
  EXPECT_NEAR(edges.distanceToNearest({0.5, 0.5, 1.0}, 2.0), 0.5, 1e-15);  // face centre
  EXPECT_NEAR(edges.distanceToNearest({0.9, 0.5, 1.0}, 2.0), 0.1, 1e-15);
  EXPECT_NEAR(edges.distanceToNearest({0.5, 0.5, 1.0}, 0.2), 0.2,
              0.0);  // nothing nearer than the limit
  // Against the analytic distance to the cube's edges at random points on its faces.
  std::mt19937 random(3u);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const double x = u(random), y = u(random);
    const double expected = std::min({x, y, 1.0 - x, 1.0 - y});
    EXPECT_NEAR(edges.distanceToNearest({x, y, 0.0}, 1.0), expected, 1e-15);
  }
}

TEST(SharpEdges, AnyNearerThanAgreesWithTheAnalyticDistance) {
  const Mesh cube = makeBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  // A cell twice the distance asked for, and one much finer than it: the answer is the same.
  for (const double cell : {0.2, 0.013}) {
    const SharpEdges edges(cube, analyzeTopology(cube), std::numbers::pi / 6, cell);
    std::mt19937 random(5u);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 500; ++i) {
      const double x = u(random), y = u(random);
      const double expected = std::min({x, y, 1.0 - x, 1.0 - y});
      EXPECT_EQ(edges.anyNearerThan({x, y, 1.0}, 0.1), expected < 0.1)
          << x << " " << y << " cell " << cell;
    }
    EXPECT_FALSE(
        edges.anyNearerThan({0.5, 0.5, 0.5}, 0.45));  // the cube's centre, 0.707 from every edge
    EXPECT_TRUE(
        edges.anyNearerThan({-0.05, -0.05, 0.5}, 0.08));  // outside, next to a vertical crease
    // Far outside the cells that hold edges (the occupancy flags' box), on every side.
    EXPECT_FALSE(edges.anyNearerThan({3.0, 3.0, 3.0}, 0.1));
    EXPECT_FALSE(edges.anyNearerThan({-2.0, 0.5, 0.5}, 0.1));
    EXPECT_EQ(edges.distanceToNearest({0.5, -4.0, 0.5}, 0.5), 0.5);
  }
}

TEST(SharpEdges, AGridTooLargeForItsOccupancyFlagsAnswersTheSame) {
  // A 60 m cube in 2 cm cells: 3000³ cells, beyond the flags' budget, so every query goes to the
  // hash map. Near one top edge, against the analytic distance.
  const Mesh cube = makeBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(60.0));
  const SharpEdges edges(cube, analyzeTopology(cube), std::numbers::pi / 6, 0.02);
  std::mt19937 random(7u);
  std::uniform_real_distribution<double> u(0.0, 0.03);
  for (int i = 0; i < 500; ++i) {
    const double x = 30.0 + 100.0 * u(random), y = u(random);
    EXPECT_EQ(edges.anyNearerThan({x, y, 60.0}, 0.01), y < 0.01) << x << " " << y;
  }
  EXPECT_FALSE(edges.anyNearerThan({30.0, 30.0, 60.0}, 0.01));
}

TEST(SharpEdges, SmoothSphereHasNoneAndOpenMeshHasItsBoundary) {
  const Mesh sphere = makeIcosphere(Eigen::Vector3d::Zero(), 1.0, 3);
  EXPECT_EQ(SharpEdges(sphere, analyzeTopology(sphere), std::numbers::pi / 6, 0.2).size(), 0u);
  Mesh open = makeBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  open.triangles.pop_back();
  // The removed triangle leaves three boundary edges; creases are counted at any angle below π.
  EXPECT_EQ(SharpEdges(open, analyzeTopology(open), std::numbers::pi, 0.2).size(), 3u);
}

}  // namespace
}  // namespace srps::modeling
