#include "control/program_compiler.hpp"

#include "tests/control/arm_motion_support.hpp"
#include "tests/control/simulation_support.hpp"

#include "control/checker.hpp"
#include "control/detail/goin_expansion.hpp"
#include "control/parser.hpp"
#include "modeling/geometry/roll_pitch_yaw.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace srps::control {
namespace {

using test::aboveBlock;
using test::blockedScene;
using test::cubeAt;
using test::ready;

Program parsed(const std::string& text) {
  ParseResult result = parseProgram(text, "goin.srps");
  EXPECT_TRUE(result.ok()) << (result.diagnostics.empty()
                                   ? ""
                                   : formatDiagnostic(result.diagnostics.front()));
  return result.program;
}

CheckContext contextFor(const modeling::Scene& scene, const modeling::RobotModel& robot) {
  CheckContext context;
  context.robot = robot.arm();
  context.hand = robot.hand();
  std::vector<SceneObject> objects;
  for (const auto& o : scene.objects) objects.push_back({o.name, o.world_T_object});
  context.objects = objects;
  context.start = ready();
  return context;
}

// GOIN to aboveBlock's joints (a Cartesian target could take another IK solution, to which the
// straight motion is free), then back.
std::string detourProgram(const modeling::RobotModel& robot) {
  std::string text = "LOAD above = J";
  const modeling::PumaJoints q = aboveBlock(robot);
  for (int i = 0; i < 6; ++i) text += " " + std::to_string(q[i] * 180.0 / std::numbers::pi);
  return text + "\nFRAME block = OBJECT block\nGOIN above\nUNFRAME block\nGOIN J 0 90 -90 0 0 0\n";
}

TEST(ProgramCompiler, ReplacesGoinWithProvenGoLinesThatRunAsTheyAre) {
  const modeling::RobotModel robot = test::shippedRobot();
  const modeling::Scene scene = blockedScene(robot);
  const Program source = parsed(detourProgram(robot));
  Simulator simulator(scene, robot);
  CompileOptions options;
  options.seed = 5;
  const CompileResult compiled = compileProgram(source, simulator, options);
  ASSERT_TRUE(compiled.ok()) << formatRunError(*compiled.run.error);
  ASSERT_EQ(compiled.run.expansions.size(), 2u);

  const std::string text = printCompiledProgram(source, compiled);
  EXPECT_NE(text.find("; goin.srps:3: GOIN above"), std::string::npos) << text;
  const Program low = parsed(text);
  EXPECT_EQ(low, compiled.program);
  std::vector<modeling::PumaJoints> path{ready()};
  for (const Statement& statement : low.statements) {
    EXPECT_FALSE(isHighLevel(statement));
    if (const auto* go = std::get_if<GoCommand>(&statement))
      path.push_back(std::get<JointPosition>(go->target.value).radians());
  }
  EXPECT_GE(path.size(), 4u) << "the way round the cube takes more than one GO";
  EXPECT_FALSE(hasErrors(checkProgram(low, contextFor(scene, robot))));

  Simulator fresh(scene, robot);
  EXPECT_EQ(test::fineCollision(fresh.armWorld(), path), std::nullopt);
  const RunResult run = runProgram(low, fresh);
  EXPECT_TRUE(run.ok()) << formatRunError(*run.error);

  Simulator again(scene, robot);
  EXPECT_EQ(printCompiledProgram(source, compileProgram(source, again, options)), text);
}

RunMessage compileError(const std::string& text, const modeling::Scene& scene) {
  Simulator simulator(scene, test::shippedRobot());
  const CompileResult compiled = compileProgram(parsed(text), simulator);
  EXPECT_FALSE(compiled.ok());
  return compiled.run.error.value_or(RunMessage{});
}

TEST(ProgramCompiler, AGoalInCollisionIsAnErrorAtTheTarget) {
  modeling::Scene scene = test::tableAndBlock();
  scene.obstacles.push_back(cubeAt("cube", Eigen::Vector3d(0.6, -0.15, 0.05),
                                   0.04));  // round the palm at every IK solution
  const RunMessage error = compileError("GO J 0 90 -90 0 0 0\nGOIN P 600 -150 50 180 0 0\n", scene);
  EXPECT_EQ(error.location.line, 2);
  EXPECT_EQ(error.location.column, 6);
  EXPECT_NE(error.message.find("in collision"), std::string::npos) << error.message;
  EXPECT_NE(error.message.find("cube"), std::string::npos) << error.message;
}

TEST(ProgramCompiler, AnUnreachableGoalIsAnErrorAtTheTarget) {
  const RunMessage error =
      compileError("\nGOIN J 0 90 -90 0 0 0 VIA P 2000 0 0 0 0 0\n", test::tableAndBlock());
  EXPECT_EQ(error.location.line, 2);
  EXPECT_EQ(error.location.column, 27);
  EXPECT_NE(error.message.find("unreachable"), std::string::npos) << error.message;
  EXPECT_NE(error.message.find("VIA"), std::string::npos) << error.message;
}

TEST(ProgramCompiler, AStartInCollisionNamesTheBodies) {
  // Fingertips pressed onto a block too slippery to hold: the hand touches it without holding it,
  // and no motion may start from there.
  modeling::Scene scene = test::tableAndBlock();
  scene.objects.front().mu = 0.01;
  const RunMessage error =
      compileError(std::string(test::kApproach) +
                       "GRASP tripod FORCE 8 TOUCH F1.3 F2.3 F3.3\nGOIN J 0 90 -90 0 0 0\n",
                   scene);
  EXPECT_EQ(error.location.line, 9);
  EXPECT_EQ(error.location.column, 1);
  EXPECT_NE(error.message.find("cannot start"), std::string::npos) << error.message;
  EXPECT_NE(error.message.find("block"), std::string::npos) << error.message;
}

}  // namespace
}  // namespace srps::control
