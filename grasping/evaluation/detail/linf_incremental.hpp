#pragma once

#include "grasping/evaluation/detail/epsilon_result.hpp"
#include "grasping/evaluation/wrench.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace srps::grasping {

// Exact ε of the L∞ grasp wrench space (eq. 8: hull of the Minkowski sum of {0} ∪ W_i) from a
// small hull grown by support sums only. `primitive[i]` holds contact i's primitive wrenches.
// Returns nullopt on degenerate input; the caller falls back to the one-call hull.
std::optional<EpsilonResult> linfIncrementalEpsilon(
    const std::vector<std::vector<Wrench>>& primitive);

// The same, also reporting what it cost (for benchmarks and tests).
struct LinfIncrementalStats {
  std::size_t sums = 0;   // Minkowski sums in the final hull, of the (m+1)^k
  std::size_t added = 0;  // of them, support sums added after the starting hull
};
std::optional<EpsilonResult> linfIncrementalEpsilon(
    const std::vector<std::vector<Wrench>>& primitive, LinfIncrementalStats* stats);

}  // namespace srps::grasping
