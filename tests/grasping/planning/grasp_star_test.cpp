#include "grasping/planning/grasp_star.hpp"

#include "grasping/evaluation/grasp_evaluator.hpp"
#include "grasping/evaluation/star_equilibrium.hpp"
#include "modeling/geometry/primitive_meshes.hpp"

#include <gtest/gtest.h>

namespace srps::grasping {
namespace {

TEST(GraspStar, RegularStarArmsAre120DegreesApartInItsPlane) {
  const GraspStar star =
      regularStar(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(1, 0, 0.5));
  EXPECT_TRUE(star.directions[0].isApprox(Eigen::Vector3d::UnitX()));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(star.directions[i].norm(), 1.0, 1e-15);
    EXPECT_NEAR(star.directions[i].z(), 0.0, 1e-15);
    EXPECT_NEAR(star.directions[i].dot(star.directions[(i + 1) % 3]), -0.5, 1e-15);
  }
  EXPECT_THROW(
      regularStar(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()),
      std::invalid_argument);
}

TEST(GraspStar, OnASphereItReproducesTheEquatorGrasp) {
  const modeling::ContactSurface ball(modeling::makeIcosphere(Eigen::Vector3d::Zero(), 1.0, 5));
  const auto grasp = castStar(
      ball,
      regularStar(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX()), 0.5,
      Eigen::Vector3d::Zero());
  ASSERT_TRUE(grasp);
  ASSERT_EQ(grasp->contacts.size(), 3u);
  for (const Contact& c : grasp->contacts) {
    EXPECT_NEAR(c.position.norm(), 1.0, 2e-4);                      // on the tessellated sphere
    EXPECT_GT(c.normal.dot(-c.position.normalized()), 1.0 - 1e-6);  // pushing towards the centre
  }
  EXPECT_TRUE(checkStarEquilibrium(*grasp)->holds());
  // The tessellated sphere gives nearly the analytic equator grasp, ε = 0.246795 at m = 8.
  const GraspQuality q = evaluateGrasp(*grasp, {8, WrenchSpaceKind::l1, false});
  EXPECT_TRUE(q.force_closure);
  EXPECT_NEAR(q.epsilon, 0.246795, 2e-3);
}

TEST(GraspStar, ACentreOutsideTheObjectMakesNoGrasp) {
  const modeling::ContactSurface ball(modeling::makeIcosphere(Eigen::Vector3d::Zero(), 1.0, 2));
  EXPECT_FALSE(castStar(
      ball,
      regularStar(Eigen::Vector3d(3, 0, 0), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX()),
      0.5, Eigen::Vector3d::Zero()));
}

}  // namespace
}  // namespace srps::grasping
