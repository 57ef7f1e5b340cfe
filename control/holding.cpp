#include "control/holding.hpp"

#include "control/detail/nonnegative_least_squares.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <numbers>

namespace srps::control {
namespace {

// Torques are scaled by 1 / the grasp's size so that both halves of a residual are forces.
double torqueScale(const std::vector<HoldingContact>& contacts,
                   const Eigen::Vector3d& centre_of_gravity) {
  double size = 0.0;
  for (const HoldingContact& c : contacts)
    size = std::max(size, (c.point - centre_of_gravity).norm());
  return size > 0.0 ? 1.0 / size : 1.0;
}

// Test 1: the fingertips' simulated normal forces with the least weighted friction forces.
HoldingResult fingertipTest(const std::vector<HoldingContact>& contacts,
                            const Eigen::Vector3d& centre_of_gravity,
                            const Eigen::Vector3d& weight) {
  HoldingResult result;
  const double scale = torqueScale(contacts, centre_of_gravity);
  const auto k = static_cast<Eigen::Index>(contacts.size());
  Eigen::MatrixXd a(6, 2 * k);
  Eigen::Matrix<double, 6, 1> b;
  b.head<3>() = -weight;
  b.tail<3>().setZero();
  for (Eigen::Index i = 0; i < k; ++i) {
    const HoldingContact& c = contacts[static_cast<std::size_t>(i)];
    const double normal_force = c.force.norm();
    const Eigen::Vector3d n =
        normal_force > 0.0 ? Eigen::Vector3d(c.force / normal_force) : Eigen::Vector3d::UnitZ();
    // Any two unit vectors orthogonal to n span the cone's base; the answer does not depend on
    // them.
    const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    const Eigen::Vector3d r = (c.point - centre_of_gravity) * scale;
    b.head<3>() -= c.force;
    b.tail<3>() -= r.cross(c.force);
    const double limit = std::max(c.mu, 0.0) * normal_force;
    for (int j = 0; j < 2; ++j) {
      const Eigen::Vector3d t = j == 0 ? t1 : t2;
      a.block<3, 1>(0, 2 * i + j) = t * limit;
      a.block<3, 1>(3, 2 * i + j) = r.cross(t) * limit;
    }
  }
  // y = t / (μN): minimise |y|² subject to A y = b.
  const Eigen::VectorXd y = a.completeOrthogonalDecomposition().solve(b);
  result.residual = (a * y - b).norm();
  for (Eigen::Index i = 0; i < k; ++i)
    result.friction_ratio = std::max(result.friction_ratio, y.segment<2>(2 * i).norm());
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

// Test 2: every contact's force a non-negative combination of its inscribed pyramid's edges.
HoldingResult everyContactTest(const std::vector<HoldingContact>& contacts,
                               const Eigen::Vector3d& centre_of_gravity,
                               const Eigen::Vector3d& weight) {
  constexpr int kEdges = 16;
  const double scale = torqueScale(contacts, centre_of_gravity);
  std::vector<Eigen::Vector3d> normals;
  Eigen::Index rows = 6, columns = 0;
  for (const HoldingContact& c : contacts) {
    normals.push_back(c.rigid ? c.normal.normalized()
                              : (c.force.norm() > 0.0 ? Eigen::Vector3d(c.force.normalized())
                                                      : Eigen::Vector3d::UnitZ()));
    columns += kEdges;
    if (!c.rigid || std::isfinite(c.max_normal_force)) ++rows;
    if (c.rigid && std::isfinite(c.max_normal_force)) ++columns;  // its slack
  }
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(rows, columns);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(rows);
  b.head<3>() = -weight;
  Eigen::Index row = 6, column = 0;
  std::vector<Eigen::Index> first_column;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const HoldingContact& c = contacts[i];
    const Eigen::Vector3d& n = normals[i];
    const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    const Eigen::Vector3d r = (c.point - centre_of_gravity) * scale;
    first_column.push_back(column);
    const double mu = std::max(c.mu, 0.0);
    for (int j = 0; j < kEdges; ++j) {
      const double theta = 2.0 * std::numbers::pi * j / kEdges;
      const Eigen::Vector3d g =
          n + mu * (std::cos(theta) * t1 + std::sin(theta) * t2);  // normal part 1
      a.block<3, 1>(0, column + j) = g;
      a.block<3, 1>(3, column + j) = r.cross(g);
    }
    if (!c.rigid) {
      a.block(row, column, 1, kEdges).setOnes();
      b[row++] = c.force.norm();
    } else if (std::isfinite(c.max_normal_force)) {
      a.block(row, column, 1, kEdges).setOnes();
      a(row, column + kEdges) = 1.0;  // slack
      b[row++] = std::max(c.max_normal_force, 0.0);
    }
    column += kEdges + (c.rigid && std::isfinite(c.max_normal_force) ? 1 : 0);
  }
  const NonnegativeLeastSquares solution = solveNonnegativeLeastSquares(a, b);
  HoldingResult result;
  result.residual = solution.residual;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (int j = 0; j < kEdges; ++j)
      f += solution.x[first_column[i] + j] * a.block<3, 1>(0, first_column[i] + j);
    const double normal = f.dot(normals[i]);
    const double tangential = (f - normal * normals[i]).norm();
    if (normal > 0.0 && contacts[i].mu > 0.0)
      result.friction_ratio =
          std::max(result.friction_ratio, tangential / (contacts[i].mu * normal));
  }
  result.holds = solution.residual <= 1e-6 * std::max(weight.norm(), 1e-9);
  if (!result.holds)
    result.reason =
        "the forces of every contact, phalanges and palm included, cannot balance the weight "
        "within "
        "their friction cones (unbalanced " +
        std::to_string(solution.residual) + " N)";
  return result;
}

}  // namespace

HoldingResult checkHolding(const std::vector<HoldingContact>& contacts,
                           const Eigen::Vector3d& centre_of_gravity, double mass,
                           const Eigen::Vector3d& gravity) {
  const Eigen::Vector3d weight = mass * gravity;
  if (contacts.empty()) {
    HoldingResult result;
    result.reason = "nothing touches the object";
    result.residual = weight.norm();
    return result;
  }
  std::vector<HoldingContact> fingertips;
  std::copy_if(contacts.begin(), contacts.end(), std::back_inserter(fingertips),
               [](const HoldingContact& c) { return !c.rigid; });
  HoldingResult by_fingertips;
  if (!fingertips.empty()) by_fingertips = fingertipTest(fingertips, centre_of_gravity, weight);
  if (by_fingertips.holds || fingertips.size() == contacts.size()) return by_fingertips;
  HoldingResult by_every_contact = everyContactTest(contacts, centre_of_gravity, weight);
  by_every_contact.needs_rigid_contacts = by_every_contact.holds;
  return by_every_contact;
}

}  // namespace srps::control
