#include "grasping/planning/detail/plan_diagnosis.hpp"

#include "modeling/geometry/primitive_meshes.hpp"
#include "tests/grasping/planning_scene.hpp"

#include <gtest/gtest.h>

#include <string>

namespace srps::grasping {
namespace {

// A slab 100 × 100 × 20 mm standing on z = 0: 28 000 mm² of surface, 10 000 of them its top.
modeling::Mesh slab() {
  return modeling::makeBox(Eigen::Vector3d(-0.05, -0.05, 0.0), Eigen::Vector3d(0.05, 0.05, 0.02));
}

TEST(PlanDiagnosis, TheTouchableShareIsTheSurfaceAboveTheSupportsExclusion) {
  const modeling::Mesh mesh = slab();
  StarSearchOptions options;
  EXPECT_NEAR(touchableAreaFraction(mesh, options), 1.0, 1e-12);
  // 15 mm above the table: the top and the sides' upper 5 mm, (10 000 + 4 × 100 × 5) / 28 000.
  options.support_z = 0.0;
  options.support_exclusion = 0.015;
  EXPECT_NEAR(touchableAreaFraction(mesh, options), 12000.0 / 28000.0, 1e-12);
  // The top marked untouchable as well leaves the sides' band.
  options.seat.excluded_triangles.assign(mesh.triangles.size(), false);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    options.seat.excluded_triangles[t] = mesh.areaNormal(t).normalized().z() > 0.5;
  EXPECT_NEAR(touchableAreaFraction(mesh, options), 2000.0 / 28000.0, 1e-12);
  // A support above the slab's top less the exclusion leaves nothing.
  options.support_z = 0.006;
  EXPECT_EQ(touchableAreaFraction(mesh, options), 0.0);
}

TEST(PlanDiagnosis, DepthBelowTheSupportIsHowFarTheObjectSinksIntoIt) {
  const modeling::Mesh mesh = slab();
  EXPECT_NEAR(depthBelowSupport(mesh, 0.005), 0.005, 1e-15);
  EXPECT_EQ(depthBelowSupport(mesh, 0.0), 0.0);
  EXPECT_EQ(depthBelowSupport(mesh, -0.01), 0.0);
  EXPECT_EQ(depthBelowSupport(mesh, std::nullopt), 0.0);
}

TEST(PlanDiagnosis, AnEmptyPlanSaysWhereItsCandidatesRanOut) {
  GraspPlanningOptions options;
  options.count = 3;
  {
    // Nothing lies 15 mm above a table at 10 mm on a 20 mm slab.
    // (A scene lists every face's touchability; none marked is no limit to name.)
    const test::PlanningScene scene(slab(), 0.01);
    options.support_z = 0.01;
    options.untouchable_triangles.assign(scene.surface->mesh().triangles.size(), false);
    const GraspPlan plan = scene.plan(options);
    ASSERT_TRUE(plan.grasps.empty());
    const std::string reason = emptyPlanReason(scene.problem(), options, plan);
    EXPECT_EQ(
        reason,
        "no part of the surface may be touched: contacts keep 15 mm above the support z = 0.01");
    options.untouchable_triangles.clear();
  }
  // Without friction three fingertips never close.
  const test::PlanningScene cube(
      modeling::makeBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.06)));
  options.support_z.reset();
  options.mu = 0.0;
  const GraspPlan frictionless = cube.plan(options);
  ASSERT_TRUE(frictionless.grasps.empty());
  const std::string reason = emptyPlanReason(cube.problem(), options, frictionless);
  EXPECT_EQ(reason.find("no candidate was force closure with mu = 0: of 3200 grasp stars started "
                        "(1600 of them two-on-one)"),
            0u)
      << reason;
  EXPECT_EQ(reason.find("surface"), std::string::npos) << reason;  // nothing limited where to touch
  // A 5 mm cube (a mesh in millimetres read as metres, say) is far smaller than the hand.
  const test::PlanningScene tiny(
      modeling::makeBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.005)));
  options.mu = 0.6;
  const GraspPlan none = tiny.plan(options);
  ASSERT_TRUE(none.grasps.empty());
  EXPECT_NE(emptyPlanReason(tiny.problem(), options, none)
                .find("; the object is only 8.66 mm across (its bounding box's diagonal), less "
                      "than the 30 mm the "
                      "fingertips keep apart: is the mesh in metres?"),
            std::string::npos)
      << emptyPlanReason(tiny.problem(), options, none);
  // A plan with grasps needs no reason.
  options.mu = 0.6;
  const GraspPlan plan = cube.plan(options);
  ASSERT_FALSE(plan.grasps.empty());
  EXPECT_TRUE(emptyPlanReason(cube.problem(), options, plan).empty());
}

}  // namespace
}  // namespace srps::grasping
