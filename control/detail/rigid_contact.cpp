#include "control/detail/rigid_contact.hpp"

#include <algorithm>
#include <cmath>

namespace srps::control {

std::optional<RigidTouch> touchOfSegment(const modeling::ContactSurface& surface,
                                         const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                         double spacing) {
  const int gaps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
  std::optional<RigidTouch> best;
  for (int k = 0; k <= gaps; ++k) {
    const Eigen::Vector3d axis_point = a + (b - a) * (static_cast<double>(k) / gaps);
    const auto closest = surface.caster().closestPoint(axis_point);
    if (!closest || (best && closest->distance >= best->surface.distance)) continue;
    const Eigen::Vector3d towards = axis_point - closest->point;
    if (!(towards.norm() > 0.0)) continue;  // the axis on the surface: no direction to push in
    best = RigidTouch{*closest, towards.normalized()};
  }
  return best;
}

std::optional<RigidTouch> touchOfBoxFace(const modeling::ContactSurface& surface,
                                         const modeling::OrientedBox& box, double spacing) {
  const Eigen::Vector3d& h = box.half_extents;
  const int nx = std::max(1, static_cast<int>(std::ceil(2.0 * h.x() / spacing)));
  const int ny = std::max(1, static_cast<int>(std::ceil(2.0 * h.y() / spacing)));
  const Eigen::Vector3d face_normal = box.world_T_box.linear().col(2);
  std::optional<RigidTouch> best;
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j) {
      const Eigen::Vector3d local(-h.x() + 2.0 * h.x() * i / nx, -h.y() + 2.0 * h.y() * j / ny,
                                  h.z());
      const auto closest = surface.caster().closestPoint(box.world_T_box * local);
      if (closest && (!best || closest->distance < best->surface.distance))
        best = RigidTouch{*closest, -face_normal};
    }
  return best;
}

}  // namespace srps::control
