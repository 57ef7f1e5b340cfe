#pragma once

#include "modeling/geometry/mesh.hpp"

#include <Eigen/Core>

namespace srps::perception {

// Small closed meshes for pictures of grasps and robots, drawn with renderOverlay.

// A contact marker: a ball of `radius` around the contact point (an icosphere, 320 triangles).
modeling::Mesh makeContactMarker(const Eigen::Vector3d& point, double radius);

// The friction cone of a contact as a closed cone of `segments` sides: apex at `point`, axis
// along −`inward_normal` (out of the object, on the finger's side, so that it is visible), half
// angle atan(mu), `height` along the axis. Its lines through the apex are the lines of action of
// the forces the contact can transmit (DESIGN.md: n points into the object). Throws
// std::invalid_argument for a zero normal, mu < 0, a non-positive height or fewer than 3 segments.
modeling::Mesh makeFrictionCone(const Eigen::Vector3d& point, const Eigen::Vector3d& inward_normal,
                                double mu, double height, int segments = 24);

// A capsule (a cylinder of `radius` between a and b with half-sphere caps), for robot links and
// fingers drawn as simple solids. `segments` around the axis, rings per cap = segments / 4.
// A closed cylinder of `radius` and `length` centred at the origin along z, `segments` sides
// (the frame of modeling::Cylinder).
modeling::Mesh makeCylinder(double radius, double length, int segments = 24);

modeling::Mesh makeCapsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                           int segments = 16);

}  // namespace srps::perception
