#include "control/holding.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace srps::control {

HoldingResult checkHolding(const std::vector<HoldingContact>& contacts, const Eigen::Vector3d& centre_of_gravity,
                           double mass, const Eigen::Vector3d& gravity) {
  HoldingResult result;
  const Eigen::Vector3d weight = mass * gravity;
  if (contacts.empty()) {
    result.reason = "nothing touches the object";
    result.residual = weight.norm();
    return result;
  }
  // Torques are scaled by 1 / the grasp's size so that both halves of the residual are forces.
  double size = 0.0;
  for (const HoldingContact& c : contacts) size = std::max(size, (c.point - centre_of_gravity).norm());
  const double scale = size > 0.0 ? 1.0 / size : 1.0;

  const auto k = static_cast<Eigen::Index>(contacts.size());
  Eigen::MatrixXd a(6, 2 * k);
  Eigen::Matrix<double, 6, 1> b;
  b.head<3>() = -weight;
  b.tail<3>().setZero();
  Eigen::VectorXd limit(k);
  std::vector<Eigen::Matrix<double, 3, 2>> bases;
  for (Eigen::Index i = 0; i < k; ++i) {
    const HoldingContact& c = contacts[static_cast<std::size_t>(i)];
    const double normal_force = c.force.norm();
    const Eigen::Vector3d n = normal_force > 0.0 ? Eigen::Vector3d(c.force / normal_force) : Eigen::Vector3d::UnitZ();
    // Any two unit vectors orthogonal to n span the cone's base; the answer does not depend on them.
    const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    Eigen::Matrix<double, 3, 2> basis;
    basis << t1, t2;
    bases.push_back(basis);
    const Eigen::Vector3d r = (c.point - centre_of_gravity) * scale;
    b.head<3>() -= c.force;
    b.tail<3>() -= r.cross(c.force);
    limit[i] = std::max(c.mu, 0.0) * normal_force;
    for (int j = 0; j < 2; ++j) {
      const Eigen::Vector3d t = basis.col(j);
      a.block<3, 1>(0, 2 * i + j) = t * limit[i];
      a.block<3, 1>(3, 2 * i + j) = r.cross(t) * limit[i];
    }
  }
  // y = t / (μN): minimise |y|² subject to A y = b.
  const Eigen::VectorXd y = a.completeOrthogonalDecomposition().solve(b);
  result.residual = (a * y - b).norm();
  for (Eigen::Index i = 0; i < k; ++i) result.friction_ratio = std::max(result.friction_ratio, y.segment<2>(2 * i).norm());
  const double tolerance = 1e-6 * std::max(weight.norm(), 1e-9);
  if (result.residual > tolerance) {
    result.reason = "the contact and friction forces cannot balance the weight (unbalanced " +
                    std::to_string(result.residual) + " N)";
    return result;
  }
  if (result.friction_ratio > 1.0) {
    result.reason = "balancing the weight needs friction forces outside the friction cones (" +
                    std::to_string(result.friction_ratio) + " times the cone)";
    return result;
  }
  result.holds = true;
  return result;
}

}  // namespace srps::control
