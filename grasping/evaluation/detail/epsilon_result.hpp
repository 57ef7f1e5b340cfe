#pragma once

#include <vector>

namespace srps::grasping {

// What the fast exact ε methods return: the same force closure, ε and weakest-facet contacts as
// the one-call hull, without building the whole hull.
struct EpsilonResult {
  bool force_closure = false;
  double epsilon = 0.0;
  std::vector<int> weakest_contacts;
};

}  // namespace srps::grasping
