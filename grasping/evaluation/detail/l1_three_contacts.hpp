#pragma once

#include "grasping/evaluation/detail/epsilon_result.hpp"
#include "grasping/evaluation/wrench.hpp"

#include <optional>
#include <vector>

namespace srps::grasping {

// Exact ε of the L1 grasp wrench space (eq. 7) of three contacts without a general hull.
// `primitive[i]` holds contact i's m primitive wrenches in cone order. Returns nullopt when the
// structure it relies on does not hold (degenerate input), and the caller falls back to the
// one-call hull.
std::optional<EpsilonResult> l1ThreeContactEpsilon(
    const std::vector<std::vector<Wrench>>& primitive);

}  // namespace srps::grasping
