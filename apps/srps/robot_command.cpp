#include "apps/srps/command.hpp"
#include "apps/srps/json_output.hpp"

#include "modeling/geometry/roll_pitch_yaw.hpp"
#include "modeling/robots/puma560.hpp"
#include "modeling/robots/robot_description.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace srps::app {

namespace {

// Degrees at the command line, radians inside.
constexpr double kDegree = std::numbers::pi / 180.0;

struct RobotOptions {
  std::string robot;  // YAML description; the built-in PUMA 560 when empty
  std::vector<double> joints_deg;
  std::vector<double> pose;  // x y z (m) roll pitch yaw (deg), R = Rz(yaw) Ry(pitch) Rx(roll)
  std::vector<double> near_deg;
};

modeling::Puma560 robotOf(const RobotOptions& options) {
  return options.robot.empty() ? modeling::Puma560() : modeling::Puma560(modeling::loadDhChain(options.robot));
}

nlohmann::json poseJson(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d t = pose.translation();
  const Eigen::Matrix3d r = pose.linear();
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({r(i, 0), r(i, 1), r(i, 2)});
  const Eigen::Vector3d rpy = modeling::rpyFromRotation(r) / kDegree;
  return {{"position", {t.x(), t.y(), t.z()}}, {"rotation", rows}, {"rpy_deg", {rpy[0], rpy[1], rpy[2]}}};
}

nlohmann::json degrees(const modeling::PumaJoints& q) {
  nlohmann::json out = nlohmann::json::array();
  for (int i = 0; i < 6; ++i) out.push_back(q[i] / kDegree);
  return out;
}

nlohmann::json singularityJson(const modeling::SingularityReport& s) {
  return {{"shoulder", s.shoulder}, {"elbow", s.elbow}, {"wrist", s.wrist},
          {"shoulder_distance", s.shoulder_distance}, {"elbow_distance", s.elbow_distance},
          {"wrist_measure", s.wrist_measure}};
}

nlohmann::json solutionJson(const modeling::IkSolution& s) {
  using modeling::ElbowConfig, modeling::ShoulderConfig, modeling::WristConfig;
  return {{"q_deg", degrees(s.q)},
          {"shoulder", s.configuration.shoulder == ShoulderConfig::Left ? "left" : "right"},
          {"elbow", s.configuration.elbow == ElbowConfig::Up ? "up" : "down"},
          {"wrist", s.configuration.wrist == WristConfig::NoFlip ? "noflip" : "flip"},
          {"within_limits", s.within_limits},
          {"singular", singularityJson(s.singularity)}};
}

modeling::PumaJoints toRadians(const std::vector<double>& deg) {
  modeling::PumaJoints q;
  for (int i = 0; i < 6; ++i) q[i] = deg[static_cast<std::size_t>(i)] * kDegree;
  return q;
}

}  // namespace

Command addRobotCommand(CLI::App& app) {
  auto options = std::make_shared<RobotOptions>();
  CLI::App* sub = app.add_subcommand("robot", "PUMA 560 kinematics (standard DH, Corke's parameters)");
  sub->require_subcommand(1);
  sub->add_option("--robot", options->robot, "robot description YAML (default: the built-in PUMA 560)");
  CLI::App* fk = sub->add_subcommand("fk", "forward kinematics: flange pose and link frames of Q1..Q6 (degrees)");
  fk->add_option("Q", options->joints_deg, "six joint angles, degrees")->required()->expected(6);
  CLI::App* ik = sub->add_subcommand(
      "ik", "inverse kinematics of a flange pose X Y Z (m) ROLL PITCH YAW (deg, R = Rz Ry Rx): all eight solutions");
  ik->add_option("POSE", options->pose, "x y z roll pitch yaw")->required()->expected(6);
  ik->add_option("--near", options->near_deg, "also pick the within-limits solution nearest Q1..Q6 (degrees)")
      ->expected(6);

  auto run = [options, fk, ik]() {
    const modeling::Puma560 robot = robotOf(*options);
    if (fk->parsed()) {
      const modeling::PumaJoints q = toRadians(options->joints_deg);
      const modeling::ChainFrames frames = robot.chain().forwardKinematics(q);
      nlohmann::json links = nlohmann::json::array();
      for (const auto& link : frames.base_T_link) links.push_back(poseJson(link));
      emitJson({{"q_deg", degrees(q)},
                {"within_limits", robot.chain().withinLimits(q)},
                {"base_T_flange", poseJson(frames.base_T_flange)},
                {"world_T_tool", poseJson(frames.world_T_tool)},
                {"base_T_link", links},
                {"singular", singularityJson(robot.singularities(q))}});
      return 0;
    }
    const auto& p = options->pose;
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    target.linear() = modeling::rotationFromRpy(p[3] * kDegree, p[4] * kDegree, p[5] * kDegree);
    const modeling::IkResult result = robot.inverseKinematics(target);
    nlohmann::json solutions = nlohmann::json::array();
    for (const auto& s : result.solutions) solutions.push_back(solutionJson(s));
    nlohmann::json out{{"target", poseJson(target)},
                       {"reachable", result.reachable()},
                       {"status", std::string(modeling::describe(result.status))},
                       {"workspace_violation", result.workspace_violation},
                       {"solutions", solutions}};
    if (ik->parsed() && !options->near_deg.empty()) {
      const auto nearest = robot.nearestSolution(target, toRadians(options->near_deg));
      out["nearest"] = nearest.solution ? solutionJson(*nearest.solution) : nlohmann::json(nullptr);
      out["nearest_status"] = std::string(modeling::describe(nearest.status));
    }
    emitJson(out);
    return result.reachable() ? 0 : 3;  // a valid question with no answer, not bad input
  };
  return {sub, run};
}

}  // namespace srps::app
