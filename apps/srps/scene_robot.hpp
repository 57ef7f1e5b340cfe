#pragma once

#include "modeling/robots/robot_model.hpp"
#include "modeling/world/scene.hpp"

namespace srps::app {

// The robot a scene names: its arm and hand description files, or the built-in PUMA 560 and
// the hand built into the program when it names none; the scene's base pose applied.
modeling::RobotModel robotForScene(const modeling::Scene& scene);

}  // namespace srps::app
