#pragma once

#include <Eigen/Core>

namespace srps::grasping {

// A wrench (force, λ-scaled torque) in R⁶: the torque part is multiplied by the torque scale λ
// of eq. (6) so that both halves have the units of force.
using Wrench = Eigen::Matrix<double, 6, 1>;

}  // namespace srps::grasping
