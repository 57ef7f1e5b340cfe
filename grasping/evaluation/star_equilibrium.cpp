#include "grasping/evaluation/star_equilibrium.hpp"

#include <algorithm>
#include <cmath>

namespace srps::grasping {

namespace {
// Round-off allowance on the eq. (4) inequalities and the coplanarity determinant of unit vectors.
constexpr double kSlack = 1e-9;
}  // namespace

std::optional<StarEquilibrium> checkStarEquilibrium(const Grasp& grasp) {
  if (grasp.contacts.size() != 3 || !grasp.star_centre) return std::nullopt;
  StarEquilibrium check;
  Eigen::Vector3d e[3];
  bool directions = true;
  for (int i = 0; i < 3; ++i) {
    // The fingertip pushes from its contact towards C.
    const Eigen::Vector3d d =
        *grasp.star_centre - grasp.contacts[static_cast<std::size_t>(i)].position;
    directions = directions && d.norm() > 1e-12 && d.allFinite();
    e[i] = directions ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d::Zero();
  }
  check.balanced = directions;
  check.within_friction_cones = directions;
  for (int i = 0; i < 3; ++i) {
    const double term = e[i].dot(e[(i + 1) % 3] + e[(i + 2) % 3]);
    check.balance_terms.push_back(term);
    check.balanced = check.balanced && term <= kSlack;
    const Contact& contact = grasp.contacts[static_cast<std::size_t>(i)];
    const double angle = std::acos(std::clamp(e[i].dot(contact.normal.normalized()), -1.0, 1.0));
    check.cone_angles.push_back(angle);
    check.cone_limits.push_back(std::atan(contact.mu));
    check.within_friction_cones =
        check.within_friction_cones && angle <= std::atan(contact.mu) + kSlack;
  }
  check.coplanar = directions && std::abs(e[0].dot(e[1].cross(e[2]))) <= 1e-6;
  return check;
}

}  // namespace srps::grasping
