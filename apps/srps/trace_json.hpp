#pragma once

#include "control/simulator.hpp"
#include "modeling/robots/hand_model.hpp"
#include "modeling/robots/puma560.hpp"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace srps::app {

// The steps of a run as trace.json holds them (docs/simulation.md): time, arm and hand joints,
// contacts, holding, the command and its line, every object's pose.
nlohmann::json traceJson(const std::vector<control::TraceStep>& trace);

// A moment of a run to draw: the robot's joints and the objects' poses.
struct RobotFrame {
  std::string label;  // file name suffix, "_k00", "_k01", ...; empty for a single frame
  modeling::PumaJoints arm = modeling::PumaJoints::Zero();
  modeling::HandConfiguration hand;
  std::vector<Eigen::Isometry3d> objects;
  nlohmann::json describe;  // step, line, command, time
};

// The key frames of a trace's steps: the last step of each program line (and the very last
// step). Malformed steps throw std::invalid_argument naming `where` and the step.
std::vector<RobotFrame> traceKeyFrames(const nlohmann::json& steps, const std::string& where);

// 12 hand joint values (finger by finger) as a configuration; `where` names them in errors.
modeling::HandConfiguration handFromValues(const std::vector<double>& values,
                                           const std::string& where);

}  // namespace srps::app
