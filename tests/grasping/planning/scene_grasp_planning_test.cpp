// planGraspsOnWorldMesh refuses what it cannot plan on before building anything for it; each case
// was found by feeding srps plan hostile files (a crash in the ray caster, memory without bound).
#include "grasping/planning/scene_grasp_planning.hpp"

#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/robots/hand_description.hpp"

#include "tests/support/thrown_message.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace srps::grasping {
namespace {

std::string refusal(const modeling::Mesh& mesh) {
  const modeling::HandModel hand =
      modeling::loadHandModel(std::string(SRPS_SOURCE_DIR) + "/data/robots/hand.yaml");
  return srps::test::thrownMessage<std::runtime_error>([&] {
    planGraspsOnWorldMesh(mesh, "m.ply", hand, GraspPlanningOptions{}, GraspSurroundings{});
  });
}

TEST(SceneGraspPlanning, CoordinatesOutsideTheCellAreAnInputErrorNamingTheVertex) {
  // A closed ball with one coordinate of 1e30 (Embree's ray.valid() assertion aborted on it).
  modeling::Mesh ball = modeling::makeIcosphere(Eigen::Vector3d::Zero(), 0.04, 2);
  ball.vertices[5].y() = 1e30;
  const std::string far = refusal(ball);
  EXPECT_EQ(far.rfind("m.ply: vertex 5 at (", 0), 0u) << far;
  EXPECT_NE(far.find("lies outside the 100 m the planner works in"), std::string::npos) << far;
  // A 12-triangle cube with one corner at z = 1e6 m (the sharp-edge grid grew past 8 GB).
  modeling::Mesh spike = modeling::makeBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.1));
  spike.vertices.back().z() = 1e6;
  EXPECT_NE(refusal(spike).find("lies outside the 100 m"), std::string::npos);
  // Not a number at all.
  modeling::Mesh broken =
      modeling::makeBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.1));
  broken.vertices.front().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refusal(broken).rfind("m.ply: vertex 0 at (nan", 0), 0u) << refusal(broken);
  // Within the bound, the same cube plans.
  EXPECT_NO_THROW(planGraspsOnWorldMesh(
      modeling::makeBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.06)), "m.ply",
      modeling::loadHandModel(std::string(SRPS_SOURCE_DIR) + "/data/robots/hand.yaml"),
      GraspPlanningOptions{}, GraspSurroundings{}));
}

TEST(SceneGraspPlanning, AMeshBeyondTheMemoryLimitIsRefusedBeforeAnythingIsBuilt) {
  // A valid sphere of 2 M triangles took 2.6 GB; the bound is checked on the count alone.
  const modeling::Mesh ball = modeling::makeIcosphere(Eigen::Vector3d::Zero(), 0.04, 2);
  ASSERT_EQ(ball.triangleCount(), 320u);
  const modeling::HandModel hand =
      modeling::loadHandModel(std::string(SRPS_SOURCE_DIR) + "/data/robots/hand.yaml");
  GraspPlanningOptions options;
  options.memory_limit_bytes = planningBytes(320) - 1;
  const std::string message = srps::test::thrownMessage<std::runtime_error>(
      [&] { planGraspsOnWorldMesh(ball, "m.ply", hand, options, GraspSurroundings{}); });
  EXPECT_EQ(message.rfind("m.ply: the mesh's 320 triangles need at least ", 0), 0u) << message;
  EXPECT_NE(message.find(" to plan on; "), std::string::npos) << message;
  EXPECT_NE(message.find(" is the limit (decimate the mesh first)"), std::string::npos) << message;
  options.memory_limit_bytes = planningBytes(320);
  EXPECT_NO_THROW(planGraspsOnWorldMesh(ball, "m.ply", hand, options, GraspSurroundings{}));
  // Linear in the triangles, at the measured kilobyte and more per triangle.
  EXPECT_EQ(planningBytes(2'000'000), 2 * planningBytes(1'000'000));
  EXPECT_GT(planningBytes(1'000'000), 1'000'000'000u);
}

TEST(SceneGraspPlanning, SmallHolesAreFilledOnlyWhenAskedAndTheirPatchesAreNotTouched) {
  modeling::Mesh ball = modeling::makeIcosphere(Eigen::Vector3d::Zero(), 0.04, 2);
  ball.triangles.pop_back();
  EXPECT_EQ(refusal(ball),
            "m.ply: the mesh is not closed (3 boundary and 0 non-manifold edges): grasp stars need "
            "a solid");
  const modeling::HandModel hand =
      modeling::loadHandModel(std::string(SRPS_SOURCE_DIR) + "/data/robots/hand.yaml");
  const MeshGraspPlan plan =
      planGraspsOnWorldMesh(ball, "m.ply", hand, GraspPlanningOptions{}, GraspSurroundings{},
                            modeling::HoleFillingOptions{});
  ASSERT_EQ(plan.filled_holes.size(), 1u);
  EXPECT_EQ(plan.filled_holes[0].boundary_edges, 3u);
  const std::size_t triangles = plan.surface->mesh().triangleCount();
  ASSERT_GT(triangles, ball.triangleCount());
  ASSERT_EQ(plan.options.untouchable_triangles.size(), triangles);
  for (std::size_t t = 0; t < triangles; ++t)
    EXPECT_EQ(plan.options.untouchable_triangles[t], t >= ball.triangleCount()) << t;
  EXPECT_FALSE(plan.plan.grasps.empty()) << plan.no_grasps_reason;
}

}  // namespace
}  // namespace srps::grasping
