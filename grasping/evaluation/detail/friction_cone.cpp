#include "grasping/evaluation/detail/friction_cone.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace srps::grasping {

TangentBasis tangentBasis(const Eigen::Vector3d& n) {
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(n[k]) < std::abs(n[axis])) axis = k;
  const Eigen::Vector3d a = Eigen::Vector3d::Unit(axis);
  const Eigen::Vector3d t1 = n.cross(a).normalized();
  return {t1, n.cross(t1)};
}

FrictionCone::FrictionCone(const Eigen::Vector3d& normal, double mu)
    : normal_(normal), mu_(mu), basis_(tangentBasis(normal)) {
  if (!normal.allFinite() || std::abs(normal.norm() - 1.0) > 1e-9)
    throw std::invalid_argument("friction cone: the contact normal must be a finite unit vector");
  if (!std::isfinite(mu) || mu < 0.0)
    throw std::invalid_argument("friction cone: mu must be finite and non-negative");
}

std::vector<Eigen::Vector3d> FrictionCone::inscribedForces(int m, double phase) const {
  if (m < 1) throw std::invalid_argument("friction cone: at least one primitive force is needed");
  std::vector<Eigen::Vector3d> forces;
  forces.reserve(static_cast<std::size_t>(m));
  const double scale = 1.0 / std::sqrt(1.0 + mu_ * mu_);
  for (int j = 0; j < m; ++j) {
    const double theta = 2.0 * std::numbers::pi * j / m + phase;
    forces.push_back(scale *
                     (normal_ + mu_ * (std::cos(theta) * basis_.t1 + std::sin(theta) * basis_.t2)));
  }
  return forces;
}

std::vector<Eigen::Vector3d> FrictionCone::circumscribedForces(int m) const {
  if (m < 3)
    throw std::invalid_argument("friction cone: a circumscribed pyramid needs at least 3 edges");
  std::vector<Eigen::Vector3d> forces;
  forces.reserve(static_cast<std::size_t>(m));
  const double radius = mu_ / std::cos(std::numbers::pi / m);
  for (int j = 0; j < m; ++j) {
    const double theta = 2.0 * std::numbers::pi * j / m;
    forces.push_back(normal_ +
                     radius * (std::cos(theta) * basis_.t1 + std::sin(theta) * basis_.t2));
  }
  return forces;
}

bool FrictionCone::contains(const Eigen::Vector3d& force, double slack) const {
  const double normal_part = force.dot(normal_);
  if (normal_part <= 0.0) return false;
  const double tangential = (force - normal_part * normal_).norm();
  return std::atan2(tangential, normal_part) <= std::atan(mu_) + slack;
}

}  // namespace srps::grasping
