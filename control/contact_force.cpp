#include "control/contact_force.hpp"

#include <algorithm>
#include <cmath>

namespace srps::control {

Eigen::Vector3d contactForce(const Eigen::Vector3d& penetration, const Eigen::Vector3d& normal,
                             double penetration_rate, const ContactMaterial& material) {
  const double gain = std::max(material.stiffness + material.damping * penetration_rate, 0.0);
  return -gain * std::sqrt(penetration.norm()) * normal;
}

std::optional<FingertipForce> fingertipForce(const modeling::ContactSurface& surface,
                                             const modeling::FingertipSphere& fingertip,
                                             const ContactMaterial& material, double previous_depth,
                                             double dt) {
  const std::optional<modeling::FingertipContact> contact = surface.touch(fingertip);
  if (!contact) return std::nullopt;
  const double rate = dt > 0.0 ? (contact->depth - previous_depth) / dt : 0.0;
  return FingertipForce{*contact,
                        contactForce(contact->penetration, contact->normal, rate, material)};
}

}  // namespace srps::control
