#pragma once

#include <Eigen/Core>

#include <array>
#include <optional>

namespace srps::grasping {

// Where a grasp star's centre C can be for three given contacts (§4's compensation "moving C"):
// three forces in equilibrium meet in one point, lie in the contacts' plane and push from each
// contact towards a point inside their triangle. Each force must also stay within `half_angle` of
// its contact's inward normal. In the plane, that cone leaves a wedge at each contact: the
// in-plane directions d with angle(d, m) ≤ γ, where m is the normal's projection, at β from the
// normal, and cos(half_angle) = cos β cos γ. The centre returned is the point of the plane nearest
// the three normals' lines (least squares), where the forces follow the normals best, when it lies
// inside the triangle clipped by the wedges; otherwise, on the way from the region's area centroid
// towards it, 70 % of the way to the region's border (a margin for the seats). nullopt when the
// wedges do not meet inside the triangle (or a normal leaves the plane by more than the
// half-angle, or the contacts are on one line).
std::optional<Eigen::Vector3d> centreWithinCones(
    const std::array<Eigen::Vector3d, 3>& points,
    const std::array<Eigen::Vector3d, 3>& inward_normals, double half_angle);

}  // namespace srps::grasping
