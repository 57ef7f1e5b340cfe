#pragma once

#include "grasping/evaluation/contact.hpp"
#include "modeling/geometry/fingertip_contact.hpp"

#include <Eigen/Geometry>

#include <array>
#include <optional>

namespace srps::grasping {

// The Y-shaped grasp star of §4 (Fig. 2): three rays from the centre C; where each leaves the
// object (its farthest crossing) is a contact, pushed along the inward eq. (1) normal there.
struct GraspStar {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 3> directions;  // unit; CP, CQ, CR
};

// A star whose three arms lie in the plane with normal `plane_normal`, 120° apart, the first
// along `first` (projected into that plane).
GraspStar regularStar(const Eigen::Vector3d& centre, const Eigen::Vector3d& plane_normal,
                      const Eigen::Vector3d& first);

// The normal of the plane the three arms lie in on average (unit), or nullopt for a degenerate
// star.
std::optional<Eigen::Vector3d> meanPlaneNormal(const GraspStar& star);

// The contacts the star's arms make with the surface, or nullopt when an arm does not meet it
// (C outside the object, or a ray through a hole). The grasp's star centre is C and its torque
// reference `centre_of_mass`.
std::optional<Grasp> castStar(const modeling::ContactSurface& surface, const GraspStar& star,
                              double mu, const Eigen::Vector3d& centre_of_mass);

}  // namespace srps::grasping
