#include "grasping/evaluation/detail/friction_cone.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace srps::grasping {
namespace {

TEST(TangentBasis, FollowsTheDesignConvention) {
  // n = z: the smallest component is x (tie between x and y goes to the lower index).
  const TangentBasis b = tangentBasis(Eigen::Vector3d::UnitZ());
  EXPECT_TRUE(
      b.t1.isApprox(Eigen::Vector3d::UnitZ().cross(Eigen::Vector3d::UnitX())));  // (0, 1, 0)
  EXPECT_TRUE(b.t2.isApprox(Eigen::Vector3d::UnitZ().cross(b.t1)));              // (−1, 0, 0)
  const Eigen::Vector3d n = Eigen::Vector3d(0.6, 0.1, -0.79).normalized();       // smallest: y
  const TangentBasis c = tangentBasis(n);
  EXPECT_TRUE(c.t1.isApprox(n.cross(Eigen::Vector3d::UnitY()).normalized()));
}

TEST(TangentBasis, IsOrthonormalAndRightHanded) {
  std::mt19937 rng(1);
  std::normal_distribution<double> g;
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d n = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const TangentBasis b = tangentBasis(n);
    EXPECT_NEAR(b.t1.norm(), 1.0, 1e-14);
    EXPECT_NEAR(b.t2.norm(), 1.0, 1e-14);
    EXPECT_NEAR(b.t1.dot(n), 0.0, 1e-14);
    EXPECT_NEAR(b.t2.dot(b.t1), 0.0, 1e-14);
    EXPECT_TRUE(b.t1.cross(b.t2).isApprox(n, 1e-13));
  }
}

TEST(FrictionCone, InscribedForcesAreUnitAndOnTheConeBoundary) {
  const double mu = 0.5;
  const FrictionCone cone(Eigen::Vector3d(0, 0, 1), mu);
  const auto forces = cone.inscribedForces(8);
  ASSERT_EQ(forces.size(), 8u);
  for (const auto& f : forces) {
    EXPECT_NEAR(f.norm(), 1.0, 1e-15);
    EXPECT_NEAR(std::hypot(f.x(), f.y()) / f.z(), mu, 1e-14);
  }
  // θ0 = 0 lies along t1.
  EXPECT_TRUE(forces[0].isApprox((Eigen::Vector3d(0, 0, 1) + mu * cone.basis().t1) /
                                 std::sqrt(1 + mu * mu)));
}

TEST(FrictionCone, CircumscribedPyramidContainsTheCircularCone) {
  const double mu = 0.3;
  const int m = 6;
  const FrictionCone cone(Eigen::Vector3d(1, 0, 0), mu);
  const auto g = cone.circumscribedForces(m);
  // The mid-point of each pyramid face edge pair touches the circle of radius μ.
  for (int j = 0; j < m; ++j) {
    const Eigen::Vector3d mid = 0.5 * (g[j] + g[(j + 1) % m]);
    EXPECT_NEAR((mid - mid.dot(cone.normal()) * cone.normal()).norm(), mu, 1e-14);
  }
}

TEST(FrictionCone, ContainsTellsInsideFromOutside) {
  const FrictionCone cone(Eigen::Vector3d(0, 0, 1), 0.5);
  EXPECT_TRUE(cone.contains(Eigen::Vector3d(0.1, 0.2, 1.0)));
  EXPECT_FALSE(cone.contains(Eigen::Vector3d(0.6, 0.0, 1.0)));
  EXPECT_FALSE(cone.contains(Eigen::Vector3d(0.0, 0.0, -1.0)));
  EXPECT_THROW(FrictionCone(Eigen::Vector3d::Zero(), 0.5), std::invalid_argument);
  EXPECT_THROW(FrictionCone(Eigen::Vector3d::UnitZ(), -0.1), std::invalid_argument);
}

}  // namespace
}  // namespace srps::grasping
