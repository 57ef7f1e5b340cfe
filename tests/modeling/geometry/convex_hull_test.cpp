#include "modeling/geometry/convex_hull.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace srps::modeling {
namespace {

TEST(ConvexHull, CubeCornersAndInnerPointsGiveTheCubesSixFaces) {
  std::vector<Eigen::Vector3d> points;
  for (int c = 0; c < 8; ++c) points.emplace_back(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> inner(-0.9, 0.9);
  for (int i = 0; i < 50; ++i) points.emplace_back(inner(random), inner(random), inner(random));
  const ConvexHull hull = convexHull(points);
  // Coplanar triangles merge into one facet per face of the cube.
  ASSERT_EQ(hull.normals.size(), 6u);
  EXPECT_NEAR(hull.volume, 8.0, 1e-12);
  for (std::size_t f = 0; f < 6; ++f) {
    EXPECT_NEAR(hull.normals[f].norm(), 1.0, 1e-12);
    EXPECT_NEAR(hull.normals[f].cwiseAbs().maxCoeff(), 1.0, 1e-12);
    EXPECT_NEAR(hull.offsets[f], -1.0, 1e-12);
  }
  EXPECT_TRUE(hull.contains({0.99, -0.99, 0.5}));
  EXPECT_TRUE(hull.contains({1.0, 0.0, 0.0}));
  EXPECT_FALSE(hull.contains({1.01, 0.0, 0.0}));
  EXPECT_TRUE(hull.contains({1.01, 0.0, 0.0}, 0.02));
  EXPECT_FALSE(hull.contains({0.995, 0.0, 0.0}, -0.01));
}

TEST(ConvexHull, SphereSamplesApproachTheBallsVolume) {
  std::vector<Eigen::Vector3d> points;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {  // a Fibonacci sphere of radius 1
    const double z = 1 - (2.0 * i + 1) / n, r = std::sqrt(1 - z * z);
    const double a = i * std::numbers::pi * (3 - std::sqrt(5.0));
    points.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
  const ConvexHull hull = convexHull(points);
  const double ball = 4.0 / 3.0 * std::numbers::pi;
  EXPECT_LT(hull.volume, ball);
  EXPECT_GT(hull.volume, 0.998 * ball);
  EXPECT_TRUE(hull.contains(Eigen::Vector3d(0.99, 0, 0) / std::sqrt(1.0)));
  EXPECT_FALSE(hull.contains({0.8, 0.8, 0.0}));
}

TEST(ConvexHull, FlatOrTooFewPointsAreAnError) {
  EXPECT_THROW(convexHull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), ConvexHullError);
  std::vector<Eigen::Vector3d> plane;
  for (int i = 0; i < 10; ++i) plane.emplace_back(i % 3, i / 3, 0.0);
  try {
    convexHull(plane);
    FAIL() << "a flat set has no solid hull";
  } catch (const ConvexHullError& error) {
    EXPECT_NE(std::string(error.what()).find("no solid convex hull"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace srps::modeling
