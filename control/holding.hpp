#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace srps::control {

// A contact pushing on the held object: where, with what force (eq. 2, on the object), and the
// friction coefficient there.
struct HoldingContact {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  double mu = 0.5;
};

struct HoldingResult {
  bool holds = false;
  // The largest |tangential force| / (μ·normal force) over the contacts of the friction forces
  // found; ≤ 1 when every force is inside its cone.
  double friction_ratio = 0.0;
  // |the wrench left unbalanced| (N, and N·m scaled by 1 / the grasp's size) by those forces.
  double residual = 0.0;
  std::string reason;  // why not, when it does not hold
};

// Holding (§3): whether the contact forces, with friction forces added inside each contact's
// Coulomb cone, can balance the weight mass·gravity acting at the centre of gravity. The normal
// forces are the simulated ones (eq. 2 at the current penetrations) and stay as they are; the
// unknowns are the tangential friction forces, 2 per contact. They are found as the solution of
// the six equilibrium equations (force and torque about the centre of gravity) that minimises
// Σ (|t_i| / (μ_i N_i))²: the weighted minimum-norm solution of a linear system, computed with
// a complete orthogonal decomposition. The object is held when that solution balances the
// wrench (residual ≤ 1e-6 of the weight) and every |t_i| ≤ μ_i N_i. This is a sufficient test:
// another friction distribution could satisfy the cones when this one does not, so the answer
// errs on "does not hold".
HoldingResult checkHolding(const std::vector<HoldingContact>& contacts, const Eigen::Vector3d& centre_of_gravity,
                           double mass, const Eigen::Vector3d& gravity = Eigen::Vector3d(0.0, 0.0, -9.81));

}  // namespace srps::control
