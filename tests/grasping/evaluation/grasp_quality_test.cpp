#include "grasping/evaluation/grasp_quality.hpp"

#include "tests/grasping/reference_grasps.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace srps::grasping {
namespace {

using test::equatorGrasp;

TEST(GraspQualityOneCall, ReproducesTheEquatorRegressionValue) {
  const GraspQuality q = evaluateGraspOneCall(equatorGrasp(0.5), {});
  EXPECT_TRUE(q.force_closure);
  EXPECT_NEAR(q.epsilon, 0.246795, 5e-7);
  EXPECT_DOUBLE_EQ(q.lambda, 1.0);
  EXPECT_GT(q.volume, 0.0);
  EXPECT_GT(q.facets, 0u);
}

TEST(GraspQualityOneCall, TwoAntipodalPointContactsAreNeverForceClosure) {
  Grasp grasp;
  grasp.contacts = {{{1, 0, 0}, {-1, 0, 0}, 0.8}, {{-1, 0, 0}, {1, 0, 0}, 0.8}};
  const GraspQuality q = evaluateGraspOneCall(grasp, {});
  EXPECT_FALSE(q.force_closure);
  EXPECT_EQ(q.epsilon, 0.0);
}

TEST(GraspQualityOneCall, DegenerateGraspsAreReportedNotThrown) {
  Grasp none;
  EXPECT_FALSE(evaluateGraspOneCall(none, {}).degenerate.empty());
  Grasp zero = equatorGrasp(0.5);
  zero.contacts[1].normal = Eigen::Vector3d::Zero();
  const GraspQuality q = evaluateGraspOneCall(zero, {});
  EXPECT_FALSE(q.force_closure);
  EXPECT_NE(q.degenerate.find("contact 1"), std::string::npos) << q.degenerate;
  Grasp frictionless = equatorGrasp(0.0);  // all wrenches in a 3-D subspace: a flat hull
  const GraspQuality f = evaluateGraspOneCall(frictionless, {});
  EXPECT_FALSE(f.force_closure);
  EXPECT_FALSE(f.degenerate.empty());
}

}  // namespace
}  // namespace srps::grasping
