#pragma once

#include "grasping/evaluation/contact.hpp"

#include <Eigen/Geometry>

#include <vector>

namespace srps::grasping {

// Orthonormal tangents of a contact, fixed by the design so that other programs reproduce the
// same primitive forces: a is the world axis along which n has its smallest absolute component
// (ties to the lower index), t1 = normalize(n × a), t2 = n × t1.
struct TangentBasis {
  Eigen::Vector3d t1, t2;
};
TangentBasis tangentBasis(const Eigen::Vector3d& normal);

// The friction cone of one contact, linearised by m primitive forces (eq. 5).
class FrictionCone {
 public:
  FrictionCone(const Eigen::Vector3d& normal, double mu);

  const Eigen::Vector3d& normal() const { return normal_; }
  double mu() const { return mu_; }
  const TangentBasis& basis() const { return basis_; }

  // The unit-length edge forces of the inscribed pyramid, θj = 2πj/m + phase:
  // (n + μ (cos θj t1 + sin θj t2)) / √(1 + μ²).
  std::vector<Eigen::Vector3d> inscribedForces(int m, double phase = 0.0) const;

  // Generators n + (μ / cos(π/m)) (cos θj t1 + sin θj t2), not normalised: their pyramid
  // circumscribes the circular cone, so its hull holds every unit force of the true cone.
  std::vector<Eigen::Vector3d> circumscribedForces(int m) const;

  // Whether `force` lies inside the circular cone (the tangential part at most μ times the
  // normal part), up to `slack` radians of the cone's half-angle.
  bool contains(const Eigen::Vector3d& force, double slack = 0.0) const;

 private:
  Eigen::Vector3d normal_;
  double mu_;
  TangentBasis basis_;
};

}  // namespace srps::grasping
