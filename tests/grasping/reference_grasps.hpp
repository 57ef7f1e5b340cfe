#pragma once

#include "grasping/evaluation/contact.hpp"

#include <cmath>
#include <numbers>

namespace srps::grasping::test {

// The equator grasp: three contacts 120° apart on the equator of a unit sphere, pushing towards
// its centre (the centre of mass), λ = 1. At μ = 0.5 and m = 8 its L1 ε is 0.246795: this
// project's own regression value (the one-call Qhull evaluation when it was first written,
// agreed on since by the facet enumeration and the exact-cone bracket), not a published number.
inline Grasp equatorGrasp(double mu) {
  Grasp grasp;
  for (int i = 0; i < 3; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 3.0;
    const Eigen::Vector3d p(std::cos(a), std::sin(a), 0.0);
    grasp.contacts.push_back({p, -p, mu});
  }
  grasp.lambda = 1.0;
  return grasp;
}

}  // namespace srps::grasping::test
