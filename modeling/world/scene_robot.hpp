#pragma once

#include "modeling/robots/robot_model.hpp"
#include "modeling/world/scene.hpp"

namespace srps::modeling {

// The robot a scene names: its arm and hand description files, or the built-in PUMA 560 and
// the built-in hand when it names none; the scene's base pose applied.
RobotModel robotForScene(const Scene& scene);

}  // namespace srps::modeling
