#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace srps::control {

// A contact pushing on the held object: where, with what force (eq. 2, on the object), and the
// friction coefficient there. A fingertip's normal force is the simulated one. A phalanx or the
// palm is rigid in the simulation: it stops at the object and can push with any normal force up
// to `max_normal_force` (the finger's force limit; +∞ for the palm, which the arm holds), along
// `normal` (unit, into the object); its `force` is not used.
struct HoldingContact {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  double mu = 0.5;
  bool rigid = false;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double max_normal_force = 0.0;
};

struct HoldingResult {
  bool holds = false;
  // The largest |tangential force| / (μ·normal force) over the contacts of the friction forces
  // found; ≤ 1 when every force is inside its cone.
  double friction_ratio = 0.0;
  // |the wrench left unbalanced| (N, and N·m scaled by 1 / the grasp's size) by those forces.
  double residual = 0.0;
  std::string reason;  // why not, when it does not hold
  // Whether the verdict needed the rigid contacts (phalanges, palm): the fingertips' forces alone
  // do not hold the object, every contact together does.
  bool needs_rigid_contacts = false;
};

// Holding (§3): whether the contact forces, with friction forces added inside each contact's
// Coulomb cone, can balance the weight mass·gravity acting at the centre of gravity. Two
// sufficient tests; the object is held when either passes, so the answer errs on "does not hold".
//
// 1. The fingertips alone. Their normal forces are the simulated ones (eq. 2 at the current
//    penetrations) and stay as they are; the unknowns are the tangential friction forces, 2 per
//    contact, found as the solution of the six equilibrium equations (force and torque about the
//    centre of gravity) that minimises Σ (|t_i| / (μ_i N_i))²: the weighted minimum-norm solution
//    of a linear system (complete orthogonal decomposition). It holds when that solution balances
//    the wrench (residual ≤ 1e-6 of the weight) and every |t_i| ≤ μ_i N_i. Another friction
//    distribution could fit the cones when this one does not.
// 2. Every contact, when some are rigid (a power grasp: phalanges and palm). Each contact's force
//    is a non-negative combination of the 16 edges of the pyramid inscribed in its cone; a
//    fingertip's normal part is its simulated force, a rigid contact's anything up to its
//    maximum. Whether such forces balance the weight is a non-negative least-squares problem
//    (solveNonnegativeLeastSquares, with a slack per bounded contact): held when the residual is
//    ≤ 1e-6 of the weight. The inscribed pyramid is 2 % narrower than the cone.
HoldingResult checkHolding(const std::vector<HoldingContact>& contacts,
                           const Eigen::Vector3d& centre_of_gravity, double mass,
                           const Eigen::Vector3d& gravity = Eigen::Vector3d(0.0, 0.0, -9.81));

}  // namespace srps::control
