#include "grasping/evaluation/star_equilibrium.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace srps::grasping {
namespace {

Grasp star(double mu, const Eigen::Vector3d& centre) {
  Grasp g;
  for (int i = 0; i < 3; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 3.0;
    const Eigen::Vector3d p(std::cos(a), std::sin(a), 0.0);
    g.contacts.push_back({p, -p, mu});
  }
  g.star_centre = centre;
  return g;
}

TEST(StarEquilibrium, ARegularStarThroughTheCentreBalances) {
  const auto check = checkStarEquilibrium(star(0.3, Eigen::Vector3d::Zero()));
  ASSERT_TRUE(check);
  EXPECT_TRUE(check->holds());
  for (double term : check->balance_terms) EXPECT_NEAR(term, -1.0, 1e-15);  // cos 120° + cos 120°
  for (double angle : check->cone_angles) EXPECT_NEAR(angle, 0.0, 1e-7);
}

TEST(StarEquilibrium, ACentreOutsideTheContactTriangleBreaksEquationFour) {
  // With C beyond contact 0 all three forces point towards +x: e0ᵀ(e1 + e2) ≈ 1.89 > 0.
  const auto check = checkStarEquilibrium(star(2.0, Eigen::Vector3d(2.0, 0.0, 0.0)));
  ASSERT_TRUE(check);
  EXPECT_FALSE(check->balanced);
  EXPECT_NEAR(check->balance_terms[0], 2.0 * 2.5 / std::sqrt(2.5 * 2.5 + 0.75), 1e-12);
  EXPECT_FALSE(check->holds());
  // Inside the triangle, even off-centre, the three forces still cancel.
  EXPECT_TRUE(checkStarEquilibrium(star(2.0, Eigen::Vector3d(0.5, 0.0, 0.0)))->balanced);
}

TEST(StarEquilibrium, ForcesOutsideTheirConesFail) {
  // C moved off-centre tilts the forces by 0.10–0.22 rad from their normals; μ = 0.1 allows 0.0997.
  const auto tight = checkStarEquilibrium(star(0.1, Eigen::Vector3d(0.2, 0.1, 0.0)));
  ASSERT_TRUE(tight);
  EXPECT_FALSE(tight->within_friction_cones);
  const auto loose = checkStarEquilibrium(star(1.0, Eigen::Vector3d(0.2, 0.1, 0.0)));
  EXPECT_TRUE(loose->within_friction_cones);
}

TEST(StarEquilibrium, OnlyForThreeContactsWithACentre) {
  Grasp g = star(0.5, Eigen::Vector3d::Zero());
  g.star_centre.reset();
  EXPECT_FALSE(checkStarEquilibrium(g));
  g = star(0.5, Eigen::Vector3d::Zero());
  g.contacts.pop_back();
  EXPECT_FALSE(checkStarEquilibrium(g));
  g = star(0.5, Eigen::Vector3d(1, 0, 0));  // C on contact 0: no direction
  EXPECT_FALSE(checkStarEquilibrium(g)->holds());
}

}  // namespace
}  // namespace srps::grasping
