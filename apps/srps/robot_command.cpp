#include "apps/srps/command.hpp"
#include "apps/srps/json_output.hpp"
#include "apps/srps/number_checks.hpp"
#include "apps/srps/output_check.hpp"
#include "modeling/world/scene_robot.hpp"

#include "control/simulator.hpp"

#include "modeling/atomic_file.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/roll_pitch_yaw.hpp"
#include "modeling/robots/puma560.hpp"
#include "modeling/robots/robot_description.hpp"
#include "modeling/world/robot_urdf.hpp"
#include "modeling/world/scene_description.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace srps::app {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

struct RobotOptions {
  std::string robot;  // YAML description; the built-in PUMA 560 when empty
  std::vector<double> joints;
  // 16 numbers (row-major 4×4), or x y z (m) rx ry rz (fixed axes X, Y, Z: R = Rz Ry Rx)
  std::vector<double> pose;
  std::vector<double> near;
  bool degrees = false;  // angles at the command line in degrees rather than radians
  std::string scene;     // urdf: the scene whose robot, base and fixed bodies are written
  std::string out;       // urdf: the output folder
};

modeling::Puma560 robotOf(const RobotOptions& options) {
  return options.robot.empty() ? modeling::Puma560()
                               : modeling::Puma560(modeling::loadDhChain(options.robot));
}

nlohmann::json jointsJson(const modeling::PumaJoints& q) {
  return std::vector<double>(q.data(), q.data() + 6);
}

nlohmann::json singularityJson(const modeling::SingularityReport& s) {
  return {{"shoulder", s.shoulder},
          {"elbow", s.elbow},
          {"wrist", s.wrist},
          {"shoulder_distance", s.shoulder_distance},
          {"elbow_distance", s.elbow_distance},
          {"wrist_measure", s.wrist_measure}};
}

nlohmann::json solutionJson(const modeling::IkSolution& s) {
  using modeling::ElbowConfig, modeling::ShoulderConfig, modeling::WristConfig;
  const std::string labels =
      std::string(s.configuration.shoulder == ShoulderConfig::Left ? "left" : "right") +
      (s.configuration.elbow == ElbowConfig::Up ? " elbow-up" : " elbow-down") +
      (s.configuration.wrist == WristConfig::NoFlip ? " no-flip" : " flip");
  return {{"q", jointsJson(s.q)},
          {"labels", labels},
          {"within_limits", s.within_limits},
          {"singular", singularityJson(s.singularity)}};
}

modeling::PumaJoints jointsFrom(const std::vector<double>& values, bool degrees) {
  modeling::PumaJoints q;
  for (int i = 0; i < 6; ++i)
    q[i] = values[static_cast<std::size_t>(i)] * (degrees ? kDegree : 1.0);
  return q;
}

Eigen::Isometry3d poseFrom(const std::vector<double>& p, bool degrees) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (p.size() == 16) {
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) pose.matrix()(r, c) = p[static_cast<std::size_t>(4 * r + c)];
    if (!pose.matrix().row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1)))
      throw std::invalid_argument("robot ik: the last row of a 4×4 pose must be 0 0 0 1");
    return pose;
  }
  if (p.size() != 6)
    throw std::invalid_argument(
        "robot ik: " + std::to_string(p.size()) +
        " numbers: give 16 numbers (a 4×4 matrix, row by row) or X Y Z RX RY RZ");
  const double unit = degrees ? kDegree : 1.0;
  pose.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  pose.linear() = modeling::rotationFromRpy(p[3] * unit, p[4] * unit, p[5] * unit);
  return pose;
}

// srps robot urdf: the robot (and a scene's fixed bodies) for ROS tools, written as one set.
int writeUrdf(const RobotOptions& options) {
  StagedOutputFolder out(options.out);
  modeling::Scene scene;
  if (!options.scene.empty()) scene = modeling::loadScene(options.scene);
  if (!options.robot.empty()) scene.robot_file = options.robot;
  const modeling::RobotModel robot = modeling::robotForScene(scene);
  const control::SimulationOptions simulation;
  const modeling::UrdfDocument urdf =
      modeling::robotUrdf(robot, options.scene.empty() ? nullptr : &scene,
                          {.arm = simulation.joint_speed, .finger = simulation.finger_speed});
  nlohmann::json meshes = nlohmann::json::array();
  for (const auto& [file, mesh] : urdf.meshes) {
    std::filesystem::create_directories((out.path() / file).parent_path());
    modeling::saveMesh(mesh, out.path() / file);
    meshes.push_back(file);
  }
  modeling::writeFileAtomically(out.path() / "srps_robot.urdf", urdf.xml);
  out.commit();
  emitJson({{"urdf", (std::filesystem::path(options.out) / "srps_robot.urdf").string()},
            {"links", urdf.links},
            {"joints", urdf.joints},
            {"meshes", meshes}});
  return 0;
}

}  // namespace

Command addRobotCommand(CLI::App& app) {
  auto options = std::make_shared<RobotOptions>();
  CLI::App* sub =
      app.add_subcommand("robot", "PUMA 560 kinematics (standard DH, Corke's parameters) and URDF");
  sub->require_subcommand(1);
  sub->add_option("--robot", options->robot,
                  "robot description YAML (default: the built-in PUMA 560)");
  CLI::App* fk = sub->add_subcommand(
      "fk", "forward kinematics: the flange pose (4×4, metres) and the link frames");
  fk->add_option("Q", options->joints, "six joint values (rad, or deg with --degrees)")
      ->required()
      ->expected(6)
      ->check(finite());
  CLI::App* ik = sub->add_subcommand(
      "ik",
      "inverse kinematics of a flange pose: every solution within the joint limits, of the eight");
  ik->add_option(
        "POSE", options->pose,
        "16 numbers (4×4, row by row) or X Y Z (m) RX RY RZ (rad, fixed axes X then Y then Z)")
      ->required()
      ->expected(6, 16)
      ->check(finite());
  ik->add_option("--near", options->near, "also pick the within-limits solution nearest Q1..Q6")
      ->expected(6)
      ->check(finite());
  CLI::App* urdf = sub->add_subcommand(
      "urdf",
      "the robot with its hand as URDF (srps_robot.urdf) for rviz, MoveIt, PyBullet and Gazebo");
  urdf->add_option("--scene", options->scene,
                   "scene YAML: its robot, its base pose and its fixed bodies (support, obstacles)")
      ->check(CLI::ExistingFile);
  urdf->add_option("--out", options->out, "output folder (srps_robot.urdf, meshes/)")->required();
  fk->add_flag("--degrees", options->degrees, "joint values in degrees (default radians)");
  ik->add_flag("--degrees", options->degrees, "RX RY RZ and --near in degrees (default radians)");

  auto run = [options, fk, urdf]() {
    if (urdf->parsed()) return writeUrdf(*options);
    const modeling::Puma560 robot = robotOf(*options);
    if (fk->parsed()) {
      const modeling::PumaJoints q = jointsFrom(options->joints, options->degrees);
      const modeling::ChainFrames frames = robot.chain().forwardKinematics(q);
      nlohmann::json links = nlohmann::json::array();
      for (const auto& link : frames.base_T_link) links.push_back(poseRows(link));
      emitJson({{"pose", poseRows(frames.base_T_flange)},
                {"q", jointsJson(q)},
                {"within_limits", robot.chain().withinLimits(q)},
                {"world_T_tool", poseRows(frames.world_T_tool)},
                {"base_T_link", links},
                {"singular", singularityJson(robot.singularities(q))}});
      return 0;
    }
    const Eigen::Isometry3d target = poseFrom(options->pose, options->degrees);
    const modeling::IkResult result = robot.inverseKinematics(target);
    nlohmann::json solutions = nlohmann::json::array(), all = nlohmann::json::array();
    for (const auto& s : result.solutions) {
      all.push_back(solutionJson(s));
      if (s.within_limits) solutions.push_back(all.back());
    }
    nlohmann::json out{{"target", poseRows(target)},
                       {"reachable", result.reachable()},
                       {"status", std::string(modeling::describe(result.status))},
                       {"workspace_violation", result.workspace_violation},
                       {"solutions", solutions},
                       {"all_solutions", all}};
    if (!options->near.empty()) {
      const auto nearest =
          robot.nearestSolution(target, jointsFrom(options->near, options->degrees));
      out["nearest"] = nearest.solution ? solutionJson(*nearest.solution) : nlohmann::json(nullptr);
      out["nearest_status"] = std::string(modeling::describe(nearest.status));
    }
    emitJson(out);
    if (result.reachable()) return 0;
    // A valid question without an answer, not bad input.
    std::cerr << "srps robot ik: no solution: " << modeling::describe(result.status) << "\n";
    return 3;
  };
  return {sub, run};
}

}  // namespace srps::app
