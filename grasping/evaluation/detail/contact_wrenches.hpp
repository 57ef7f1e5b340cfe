#pragma once

#include "grasping/evaluation/contact.hpp"
#include "grasping/evaluation/wrench.hpp"

#include <Eigen/Geometry>

#include <vector>

namespace srps::grasping {

// λ of eq. (6): the grasp's own value, else 1 / max_i |p_i − c| so that a unit force at the
// farthest contact has a torque of unit size.
double torqueScale(const Grasp& grasp);

// The wrench of force f at contact point p about the reference point c: (f, λ (p − c) × f).
inline Wrench contactWrench(const Eigen::Vector3d& p, const Eigen::Vector3d& c, double lambda,
                            const Eigen::Vector3d& f) {
  Wrench w;
  w.head<3>() = f;
  w.tail<3>() = lambda * (p - c).cross(f);
  return w;
}

// Eq. (6): each contact's m primitive contact wrenches from its inscribed friction pyramid.
std::vector<std::vector<Wrench>> primitiveWrenches(const Grasp& grasp, int m, double lambda);

}  // namespace srps::grasping
