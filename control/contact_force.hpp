#pragma once

#include "modeling/geometry/fingertip_contact.hpp"

#include <Eigen/Core>

#include <optional>

namespace srps::control {

// The contact material of eq. (2) (Maekawa and Hollerbach's nonlinear spring–damper).
struct ContactMaterial {
  double stiffness = 2000.0;  // Kc, N/m^0.5: the force is Kc·√depth at rest
  double damping = 0.0;       // Bc, N·s/m^1.5
};

// Eq. (2): F = −(Kc + Bc·dp/dt)·√|p|·s, the force the fingertip exerts on the object. p is the
// penetration vector (along s, pointing into the object), s the outward unit surface normal of
// eq. (1), dp/dt the rate at which the depth |p| grows (m/s). F points along −s, into the
// object. A contact can only push: when a fast withdrawal makes Kc + Bc·dp/dt negative, the
// force is zero, not a pull.
Eigen::Vector3d contactForce(const Eigen::Vector3d& penetration, const Eigen::Vector3d& normal,
                             double penetration_rate, const ContactMaterial& material);

// One fingertip against one object, in the object's frame.
struct FingertipForce {
  modeling::FingertipContact contact;  // triangle, surface point, s, p, depth
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
};

// The fingertip sphere against the surface (ContactSurface::touch: the nearest triangle, p
// along its eq. (1) normal) and eq. (2) at that penetration; dp/dt = (depth − previous_depth)
// / dt when dt > 0, else 0 (at rest). nullopt when the sphere does not touch.
std::optional<FingertipForce> fingertipForce(const modeling::ContactSurface& surface,
                                             const modeling::FingertipSphere& fingertip,
                                             const ContactMaterial& material,
                                             double previous_depth = 0.0, double dt = 0.0);

}  // namespace srps::control
