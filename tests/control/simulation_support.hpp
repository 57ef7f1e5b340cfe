#pragma once

// Scenes and robots shared by the simulation tests: the shipped PUMA 560 and hand, a table and
// a block built in code so that every number the tests rely on is visible here.
#include "control/detail/goin_expansion.hpp"
#include "control/interpreter.hpp"
#include "control/parser.hpp"
#include "control/simulator.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/geometry/roll_pitch_yaw.hpp"
#include "modeling/robots/hand_description.hpp"
#include "modeling/robots/robot_description.hpp"
#include "modeling/robots/robot_model.hpp"
#include "modeling/world/scene.hpp"

#include <filesystem>
#include <numbers>
#include <string>

namespace srps::control::test {

inline std::filesystem::path sourceDir() { return SRPS_SOURCE_DIR; }

inline modeling::RobotModel shippedRobot() {
  const modeling::RobotDescription d =
      modeling::loadRobotDescription(sourceDir() / "data/robots/puma560.yaml");
  return modeling::RobotModel(d.chain, d.link_radii,
                              modeling::loadHandModel(sourceDir() / "data/robots/hand.yaml"));
}

// A table top at z = −0.3 m (a box 0.5 × 0.8 × 0.04 m) and a 50 × 50 × 100 mm block standing on
// it at (0.6, −0.15), μ 0.8, 0.2 kg, Kc 2000 N/m^0.5 and no damping.
inline modeling::Scene tableAndBlock() {
  modeling::Scene scene;
  scene.source = "test scene";
  modeling::Support support;
  modeling::OrientedBox table;
  table.world_T_box.translation() = Eigen::Vector3d(0.65, 0.0, -0.32);
  table.half_extents = Eigen::Vector3d(0.25, 0.4, 0.02);
  support.shape = table;
  support.height = -0.3;
  scene.support = support;
  modeling::SceneObject block;
  block.name = "block";
  block.mesh =
      modeling::makeBox(Eigen::Vector3d(-0.025, -0.025, 0.0), Eigen::Vector3d(0.025, 0.025, 0.1));
  block.world_T_object.translation() = Eigen::Vector3d(0.6, -0.15, -0.3);
  block.world_T_object.linear() =
      Eigen::AngleAxisd(0.5 * 3.14159265358979323846, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  block.mu = 0.8;
  block.mass = 0.2;
  block.centre_of_gravity = Eigen::Vector3d(0.0, 0.0, 0.05);
  block.stiffness = 2000.0;
  block.damping = 0.0;
  block.touchable.assign(block.mesh.triangleCount(), true);
  scene.objects.push_back(block);
  return scene;
}

// The arm's start configuration in the simulator.
inline modeling::PumaJoints ready() { return SimulationOptions{}.start; }

// The arm with its palm 350 mm above tableAndBlock's block, facing down (the IK solution
// nearest `ready`).
inline modeling::PumaJoints aboveBlock(const modeling::RobotModel& robot) {
  Eigen::Isometry3d above = Eigen::Isometry3d::Identity();
  above.translation() = Eigen::Vector3d(0.6, -0.15, 0.05);
  above.linear() = modeling::rotationFromRpy(std::numbers::pi, 0.0, 0.0);
  return palmPoseConfigurations(robot.arm(), above, ready()).front();
}

// An axis-aligned cube obstacle of half edge `half` (m) centred at `centre`.
inline modeling::Obstacle cubeAt(const std::string& name, const Eigen::Vector3d& centre,
                                 double half) {
  modeling::Obstacle cube;
  cube.name = name;
  modeling::OrientedBox box;
  box.world_T_box.translation() = centre;
  box.half_extents = Eigen::Vector3d::Constant(half);
  cube.shape = box;
  return cube;
}

// tableAndBlock with a 120 mm cube where the wrist passes halfway along the straight joint motion
// from `ready` to aboveBlock, so that the direct GO collides and a path must go round it.
inline modeling::Scene blockedScene(const modeling::RobotModel& robot) {
  modeling::Scene scene = tableAndBlock();
  scene.obstacles.push_back(cubeAt(
      "cube", robot.arm().chain().world_T_tool(0.5 * (ready() + aboveBlock(robot))).translation(),
      0.06));
  return scene;
}

inline RunResult runText(const std::string& text, Simulator& simulator) {
  const ParseResult parsed = parseProgram(text, "test.srps");
  if (!parsed.ok()) {
    RunResult failed;
    RunMessage message;
    message.message = "parse error: " + formatDiagnostic(parsed.diagnostics.front());
    failed.error = message;
    return failed;
  }
  return runProgram(parsed.program, simulator);
}

// The approach of data/programs/pick.srps: palm 197 mm above the block's base, facing down.
inline const char* kApproach =
    "FRAME block = OBJECT block\n"
    "LOAD above = P 0 0 350 180 0 0\n"
    "LOAD at = P 0 0 197 180 0 0\n"
    "LOAD splay = H 0 -10 5 5  0 -10 5 5  0 -10 5 5\n"
    "GRASP splay\n"
    "GO above\n"
    "GOS at\n";

}  // namespace srps::control::test
