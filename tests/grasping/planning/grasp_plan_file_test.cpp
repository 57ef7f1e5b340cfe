// The grasps file: what the planner planned, read back grasp by grasp by the grasp file reader.
#include "grasping/planning/grasp_plan_file.hpp"

#include "grasping/evaluation/grasp_file.hpp"
#include "grasping/evaluation/star_equilibrium.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "tests/grasping/planning_scene.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace srps::grasping {
namespace {

TEST(GraspPlanFile, EveryGraspOfThePlanReadsBackAsPlanned) {
  const test::PlanningScene scene(modeling::makeIcosphere(Eigen::Vector3d(0.1, 0.0, 0.2), 0.03, 3));
  GraspPlanningOptions options;
  options.count = 3;
  const GraspPlan plan = scene.plan(options);
  ASSERT_EQ(plan.grasps.size(), 3u);
  GraspPlanSource source;
  source.mesh = "ball";
  source.mu = options.mu;
  const nlohmann::json json = graspPlanJson(plan, scene.hand, scene.centre_of_gravity, source);
  EXPECT_EQ(json["mesh"], "ball");
  EXPECT_EQ(json["statistics"]["star_starts"], plan.statistics.star_starts);
  EXPECT_EQ(json["statistics"]["star_equilibria"], plan.statistics.star_equilibria);
  EXPECT_EQ(json["statistics"]["form_relabelled"], 0u);
  EXPECT_FALSE(json.contains("support_z"));
  const auto file = srps::test::scratchDir("grasp-plan-file") / "grasps.json";
  std::ofstream(file) << json.dump(2);
  for (std::size_t k = 0; k < plan.grasps.size(); ++k) {
    const Grasp read = readGraspFile(file, k);
    const Grasp& planned = plan.grasps[k].grasp;
    ASSERT_EQ(read.contacts.size(), planned.contacts.size()) << k;
    for (std::size_t c = 0; c < read.contacts.size(); ++c) {
      EXPECT_EQ(read.contacts[c].position, planned.contacts[c].position);
      EXPECT_LT((read.contacts[c].normal - planned.contacts[c].normal).norm(), 1e-15);
      EXPECT_EQ(read.contacts[c].mu, planned.contacts[c].mu);
    }
    EXPECT_EQ(json["grasps"][k]["epsilon"].get<double>(), plan.grasps[k].quality.epsilon);
    const nlohmann::json& g = json["grasps"][k];
    EXPECT_EQ(g["form_epsilon"].get<double>(), plan.grasps[k].form_epsilon);
    EXPECT_EQ(g["min_clearance"].get<double>(), plan.grasps[k].hand.min_clearance);
    EXPECT_EQ(g["nearest"]["hand_part"], plan.grasps[k].hand.nearest_part);
    EXPECT_EQ(g["nearest"]["body"], plan.grasps[k].hand.nearest_body);
    // A grasp of a ball's star: eq. (4)'s check at its centre, and `srps eval` of the same grasp
    // (its file read back) finds the same.
    ASSERT_TRUE(plan.grasps[k].equilibrium);
    EXPECT_EQ(g["equilibrium"]["holds"].get<bool>(), plan.grasps[k].equilibrium->holds());
    EXPECT_EQ(checkStarEquilibrium(read)->holds(), plan.grasps[k].equilibrium->holds());
    EXPECT_EQ(json["grasps"][k]["joints"].size(), 12u);
    EXPECT_EQ(json["grasps"][k]["fingertips"].size(), 3u);
  }
  std::filesystem::remove_all(file.parent_path());
}

}  // namespace
}  // namespace srps::grasping
