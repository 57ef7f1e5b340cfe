#pragma once

#include "modeling/geometry/fingertip_contact.hpp"
#include "modeling/geometry/shapes.hpp"

#include <optional>

namespace srps::control {

// Where a rigid hand part (a phalanx capsule, the palm) that has stopped at an object touches
// it, in the object's frame: the surface point nearest the part and the outward direction from
// that point towards the part (the part pushes along its opposite).
struct RigidTouch {
  modeling::ClosestPoint surface;
  Eigen::Vector3d outward = Eigen::Vector3d::UnitZ();
};

// Nearest to a capsule's axis a–b (its radius does not move the nearest point): the surface's
// closest point to axis points `spacing` apart, the nearest kept.
std::optional<RigidTouch> touchOfSegment(const modeling::ContactSurface& surface,
                                         const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                         double spacing = 0.0005);

// Nearest to the face of `box` whose outward normal is the box's +z axis (the palm's grasping
// face), sampled on a grid `spacing` apart; the face pushes along its normal, so `outward` is
// the face's normal turned back.
std::optional<RigidTouch> touchOfBoxFace(const modeling::ContactSurface& surface,
                                         const modeling::OrientedBox& box, double spacing = 0.002);

}  // namespace srps::control
