#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <variant>

namespace srps::modeling {

// The primitive collision shapes of srps's world, in world coordinates. Robot links, phalanges
// and obstacles are made of these; objects are triangle meshes.

// All points within `radius` of the segment a–b.
struct Capsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

struct Sphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

// A box centred at world_T_box's origin, its edges along that frame's axes.
struct OrientedBox {
  Eigen::Isometry3d world_T_box = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
};

// A solid cylinder centred at world_T_cylinder's origin, its axis along that frame's z.
struct Cylinder {
  Eigen::Isometry3d world_T_cylinder = Eigen::Isometry3d::Identity();
  double radius = 0.0;
  double length = 0.0;
};

// The half-space below a plane: points x with normal·x ≤ offset (a table top, normal up).
struct HalfSpace {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;
};

// A moving shape tested against the world: a robot link, a phalanx, a fingertip, the palm.
using ProbeShape = std::variant<Capsule, Sphere, OrientedBox>;

}  // namespace srps::modeling
