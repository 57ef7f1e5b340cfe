#include "grasping/evaluation/detail/contact_wrenches.hpp"

#include "grasping/evaluation/detail/friction_cone.hpp"

#include <algorithm>

namespace srps::grasping {

double torqueScale(const Grasp& grasp) {
  if (grasp.lambda) return *grasp.lambda;
  double reach = 0.0;
  for (const Contact& contact : grasp.contacts)
    reach = std::max(reach, (contact.position - grasp.centre_of_mass).norm());
  return reach > 0.0 ? 1.0 / reach : 1.0;
}

std::vector<std::vector<Wrench>> primitiveWrenches(const Grasp& grasp, int m, double lambda) {
  std::vector<std::vector<Wrench>> wrenches;
  wrenches.reserve(grasp.contacts.size());
  for (const Contact& contact : grasp.contacts) {
    const FrictionCone cone(contact.normal, contact.mu);
    std::vector<Wrench> own;
    own.reserve(static_cast<std::size_t>(m));
    for (const Eigen::Vector3d& f : cone.inscribedForces(m))
      own.push_back(contactWrench(contact.position, grasp.centre_of_mass, lambda, f));
    wrenches.push_back(std::move(own));
  }
  return wrenches;
}

}  // namespace srps::grasping
