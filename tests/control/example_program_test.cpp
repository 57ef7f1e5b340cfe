// The shipped example of the high level: data/programs/pick_place_ycb.srps on
// data/scenes/cluttered_table.yaml (a YCB mustard bottle among eleven obstacles, one of them
// across the straight motion from the start to the bottle, and a shelf), compiled and run.
#include "tests/control/simulation_support.hpp"

#include "control/checker.hpp"
#include "control/program_compiler.hpp"
#include "modeling/world/scene_description.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace srps::control {
namespace {

TEST(ExampleProgram, PicksTheBottleAmongTheClutterAndStandsItUprightOnTheShelf) {
  const auto data = srps::test::sharedDataDir();
  SRPS_REQUIRE_DATA(data, "the shared data folder (ycb_meshes)");
  const std::filesystem::path scene_file = test::sourceDir() / "data/scenes/cluttered_table.yaml";
  const modeling::Scene scene = modeling::loadScene(scene_file);
  ASSERT_GE(scene.obstacles.size(), 10u);
  const ParseResult source =
      parseProgram(srps::test::slurp(test::sourceDir() / "data/programs/pick_place_ycb.srps"),
                   "pick_place_ycb.srps");
  ASSERT_TRUE(source.ok());
  EXPECT_TRUE(
      std::any_of(source.program.statements.begin(), source.program.statements.end(),
                  [](const Statement& s) { return std::holds_alternative<GraspinCommand>(s); }));

  Simulator planning(scene, test::shippedRobot());
  const CompileResult compiled = compileProgram(source.program, planning);
  ASSERT_TRUE(compiled.ok()) << formatRunError(*compiled.run.error);
  const std::string text = printCompiledProgram(source.program, compiled);
  Simulator again(scene, test::shippedRobot());
  EXPECT_EQ(printCompiledProgram(source.program, compileProgram(source.program, again)), text);

  const ParseResult low = parseProgram(text, "pick_place_ycb.low.srps");
  ASSERT_TRUE(low.ok());
  std::size_t go_lines_before_grasp = 0;
  bool grasped = false;
  for (const Statement& s : low.program.statements) {
    EXPECT_FALSE(isHighLevel(s));
    if (const auto* g = std::get_if<GraspCommand>(&s)) grasped = grasped || !g->force.empty();
    if (std::holds_alternative<GoCommand>(s) && !grasped) ++go_lines_before_grasp;
  }
  // The lamp arm lies across the straight motion: the way to the bottle takes a detour.
  EXPECT_GE(go_lines_before_grasp, 2u);

  CheckContext context;
  const modeling::RobotModel robot = test::shippedRobot();
  context.robot = robot.arm();
  context.hand = robot.hand();
  std::vector<SceneObject> objects;
  for (const auto& o : scene.objects) objects.push_back({o.name, o.world_T_object});
  context.objects = objects;
  context.start = SimulationOptions{}.start;
  EXPECT_FALSE(hasErrors(checkProgram(low.program, context)));

  Simulator sim(scene, test::shippedRobot());
  const RunResult run = runProgram(low.program, sim);
  ASSERT_TRUE(run.ok()) << formatRunError(*run.error);
  // Standing on the shelf (its top at z = -0.16; the bottle's frame is 84 mm above its bottom),
  // at the place the program names, released, upright.
  const Eigen::Isometry3d& bottle = sim.objectPose(0);
  EXPECT_NEAR(bottle.translation().x(), 0.6, 1e-3);
  EXPECT_NEAR(bottle.translation().y(), -0.42, 1e-3);
  EXPECT_NEAR(bottle.translation().z(), -0.16 + 0.083973, 1.5e-3);
  EXPECT_FALSE(sim.heldObject());
  // Home again, the arm straight up, with nothing left in the hand.
  const modeling::PumaJoints home =
      (modeling::PumaJoints() << 0.0, 90.0, -90.0, 0.0, 0.0, 0.0).finished() * std::numbers::pi /
      180.0;
  EXPECT_LT((sim.arm() - home).cwiseAbs().maxCoeff(), 1e-9);
  bool held = false;
  for (const TraceStep& step : sim.trace()) {
    if (!step.held) continue;
    held = true;
    const Eigen::Vector3d axis = step.objects[0].linear() * Eigen::Vector3d::UnitZ();
    EXPECT_LE(std::acos(std::clamp(axis.z(), -1.0, 1.0)), 15.0 * std::numbers::pi / 180.0)
        << "at t = " << step.time;
  }
  EXPECT_TRUE(held);
}

}  // namespace
}  // namespace srps::control
