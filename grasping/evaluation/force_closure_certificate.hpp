#pragma once

#include "grasping/evaluation/contact.hpp"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace srps::grasping {

// A proof that a grasp is force closure under the evaluator's model (point contacts, each
// friction cone linearised by the m-sided inscribed pyramid of eq. 5), found without the 6-D
// wrench-space hull: contact forces f_i strictly inside their pyramids with Σ G_i f_i = 0 (no net
// force or torque). With the contacts not on one line, G maps R^{3k} onto R^6, so the cone of
// the grasp's wrenches holds a ball about the origin: force closure. A grasp without such forces
// may still be force closure; only the evaluator says it is not.
struct ForceClosureCertificate {
  std::vector<Eigen::Vector3d> forces;  // per contact, in equilibrium, of unit size in total
  // The smallest distance of a force from its pyramid's faces, relative to the forces' size:
  // how much every force can turn and stay in its cone.
  double margin = 0.0;
};

// Tries the forces of equilibrium nearest `trial_forces` (one per contact, pointing into the
// object, their sizes the guess of how hard each contact pushes). nullopt when those forces
// leave a pyramid, or when the contacts lie on one line.
std::optional<ForceClosureCertificate> certifyForceClosure(
    const std::vector<Contact>& contacts, const std::vector<Eigen::Vector3d>& trial_forces, int m);

// The trial of a force-directed grasp (§4, the grasp star): every fingertip pushes from its
// contact towards the star centre C. Sizes balance the pushes, as three forces through one point
// in a plane do when each is in proportion to the sine of the angle between the other two.
std::optional<ForceClosureCertificate> certifyStarForceClosure(const std::vector<Contact>& contacts,
                                                               const Eigen::Vector3d& star_centre,
                                                               int m);

}  // namespace srps::grasping
