#include "control/program_compiler.hpp"

#include "tests/control/ycb_table_scene.hpp"

#include "control/parser.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace srps::control {
namespace {

class GraspinOnYcb : public ::testing::TestWithParam<test::YcbObject> {};

TEST_P(GraspinOnYcb, HoldsLiftsAndKeepsTheObjectUpright) {
  const auto data = srps::test::sharedDataDir();
  SRPS_REQUIRE_DATA(data, "the shared data folder (ycb_meshes)");
  const std::filesystem::path file = *data / "ycb_meshes" / GetParam().file;
  SRPS_REQUIRE_DATA(
      std::filesystem::exists(file) ? std::optional<std::filesystem::path>(file) : std::nullopt,
      file.string());
  const modeling::Scene scene = test::ycbOnTable(file, GetParam().mass);
  const ParseResult source = parseProgram("GRASPIN ycb FORCE 20\n", "pick_ycb.srps");
  ASSERT_TRUE(source.ok());
  Simulator planning(scene, test::shippedRobot());
  const CompileResult compiled = compileProgram(source.program, planning);
  ASSERT_TRUE(compiled.ok()) << formatRunError(*compiled.run.error);

  // The compiled program alone, re-read from its text, on a fresh simulator.
  const ParseResult low =
      parseProgram(printCompiledProgram(source.program, compiled), "pick_ycb.low.srps");
  ASSERT_TRUE(low.ok());
  for (const Statement& s : low.program.statements) EXPECT_FALSE(isHighLevel(s));
  Simulator sim(scene, test::shippedRobot());
  const RunResult run = runProgram(low.program, sim);
  ASSERT_TRUE(run.ok()) << formatRunError(*run.error);
  ASSERT_EQ(sim.heldObject(), std::optional<std::size_t>(0));
  const double rise =
      sim.objectPose(0).translation().z() - scene.objects[0].world_T_object.translation().z();
  EXPECT_GE(rise, 0.05);
  // Upright along the whole trace while held: the object's z axis from the recorded poses.
  std::size_t held_steps = 0;
  for (const TraceStep& step : sim.trace()) {
    if (!step.held) continue;
    ++held_steps;
    const Eigen::Vector3d axis = step.objects[0].linear() * Eigen::Vector3d::UnitZ();
    EXPECT_LE(std::acos(std::clamp(axis.z(), -1.0, 1.0)), 15.0 * std::numbers::pi / 180.0)
        << "at t = " << step.time;
  }
  EXPECT_GT(held_steps, 0u);
}

INSTANTIATE_TEST_SUITE_P(FiveObjects, GraspinOnYcb, ::testing::ValuesIn(test::kYcbObjects),
                         [](const auto& info) {
                           std::string name = info.param.file;
                           return name.substr(0, name.find('.'));
                         });

}  // namespace
}  // namespace srps::control
