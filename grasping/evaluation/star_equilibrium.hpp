#pragma once

#include "grasping/evaluation/contact.hpp"

#include <optional>
#include <vector>

namespace srps::grasping {

// §5's static-equilibrium conditions for a grasp whose fingertip forces all pass through the
// star centre C (Yoshikawa and Nagai): a) zero moment holds by construction, b) zero total force
// holds iff the unit force directions e_i satisfy eq. (4), c) each force lies in its friction
// cone.
struct StarEquilibrium {
  bool balanced = false;  // eq. (4): e_iᵀ(e_j + e_k) ≤ 0 for every i
  bool within_friction_cones = false;
  bool coplanar = false;              // three forces through one point can only cancel in a plane
  std::vector<double> balance_terms;  // e_iᵀ(e_j + e_k), per contact
  std::vector<double> cone_angles;    // angle between e_i and the contact normal, radians
  std::vector<double> cone_limits;    // atan(μ_i)
  bool holds() const { return balanced && within_friction_cones && coplanar; }
};

// Only for three contacts with a star centre; nullopt otherwise. A contact at the star centre
// has no force direction and fails the test.
std::optional<StarEquilibrium> checkStarEquilibrium(const Grasp& grasp);

}  // namespace srps::grasping
