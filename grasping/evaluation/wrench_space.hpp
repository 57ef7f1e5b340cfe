#pragma once

#include "grasping/evaluation/wrench.hpp"

#include <vector>

namespace srps::grasping {

// How the contacts share the unit of force (§5).
enum class WrenchSpaceKind {
  l1,    // eq. (7): the hull of the union of all primitive wrenches — one unit force in total
  linf,  // eq. (8): the hull of the Minkowski sum of {0} ∪ W_i — up to a unit force per contact
};

// The points whose convex hull is the grasp wrench space, with, for each point, which contacts
// contribute a non-zero wrench to it.
struct WrenchSpacePoints {
  std::vector<Wrench> points;
  std::vector<std::vector<int>> contacts_of_point;
};

// L∞ has (m + 1)^k points for k contacts; `max_points` guards against a request that would not
// fit in memory (std::length_error names the count).
WrenchSpacePoints wrenchSpacePoints(const std::vector<std::vector<Wrench>>& primitive,
                                    WrenchSpaceKind kind, std::size_t max_points = 5'000'000);

}  // namespace srps::grasping
