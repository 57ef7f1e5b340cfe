#pragma once

#include <Eigen/Geometry>

#include <optional>
#include <vector>

namespace srps::grasping {

// A point contact with Coulomb friction. `normal` is unit length and points into the object:
// the direction in which the fingertip pushes.
struct Contact {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double mu = 0.5;
};

// A set of contacts on one object, with the reference point c of the torques (the centre of
// gravity) and, for force-directed grasps, the star centre C the fingertip forces meet in (§4).
struct Grasp {
  std::vector<Contact> contacts;
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();
  std::optional<double> lambda;  // torque scale of eq. (6); default 1 / max_i |p_i − c|
  std::optional<Eigen::Vector3d> star_centre;
};

}  // namespace srps::grasping
