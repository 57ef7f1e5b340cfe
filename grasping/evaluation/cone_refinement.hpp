#pragma once

#include "grasping/evaluation/contact.hpp"
#include "grasping/evaluation/wrench_space.hpp"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace srps::grasping {

// ε of the true circular friction cones. The true wrench space is the limit of the DESIGN.md
// primitive wrenches as m → ∞: contact i contributes the disc D_i = conv{(n + μ u(θ)) / √(1 + μ²)}
// of unit forces on its cone's boundary circle (u(θ) = cos θ t1 + sin θ t2), combined by eq. (7)
// (L1) or eq. (8) (L∞, with {0} per contact). It is not the hull of every unit force inside the
// cone (that spherical cap bulges out to n itself, which no inscribed pyramid ever reaches).
//
// Bounds for one angular partition θ_0 < … < θ_{k−1} of a cone: the inscribed polygon of unit
// primitives at the θ_j lies inside D_i, so its ε is a lower bound; the circumscribed polygon
// whose edges touch the circle at the θ_j has its vertex for the gap (θ_j, θ_{j+1}) of width δ at
// the bisector, (n + μ / cos(δ/2) u((θ_j + θ_{j+1}) / 2)) / √(1 + μ²), contains D_i and gives an
// upper bound (ε is monotone under inclusion of the wrench space). Both errors are O(δ²).

struct ConeRefinementOptions {
  double tolerance = 1e-6;             // stop when upper − lower ≤ tolerance
  int max_primitives = 1024;           // per cone
  std::size_t max_points = 20'000;     // of one hull: Σ k_i for L1, ∏ (k_i + 1) for L∞
  std::size_t max_facets = 3'000'000;  // of one hull, predicted (Qhull: ≈ 0.7 kB each)
  int max_iterations = 1000;
};

enum class ExactConeStatus {
  converged,         // force closure certified and upper − lower ≤ tolerance
  no_force_closure,  // certified: even the circumscribed cones miss force closure, so ε = 0
  undecided,         // a cap was hit while the upper bound has force closure and the lower has not
  not_converged,     // a cap was hit with force closure certified but upper − lower > tolerance
  degenerate,        // the grasp is malformed (`reason` says why)
};

// "converged", "no_force_closure", ...: the status as the grasp files and the Python module
// spell it.
std::string_view statusName(ExactConeStatus status);

struct ExactConeResult {
  ExactConeStatus status = ExactConeStatus::degenerate;
  bool force_closure = false;  // certified: the inscribed (lower) wrench space has force closure
  // The certified interval (each hull's points are scaled by < 1e-8 towards the safe side to
  // keep Qhull working, see the .cpp). upper is infinite when no circumscribed hull was built.
  double lower = 0.0;    // ε of the inscribed polygons, ≤ true ε
  double upper = 0.0;    // ε of the circumscribed polygons, ≥ true ε
  double epsilon = 0.0;  // the estimate: the midpoint when force closure is certified, else 0
  std::vector<int> primitives;  // primitive forces per contact at the end
  int iterations = 0;           // bound evaluations (one lower and one upper hull each)
  double lambda = 0.0;          // the torque scale used
  std::string reason;           // why the grasp is degenerate, or which cap stopped the refinement
};

// ε of the true friction cones to `tolerance`, certified, by §5's incremental scheme: every cone
// starts with three primitive forces, and a cone is refined only where a facet that keeps the
// bounds apart touches it: the angular gap holding the facet normal's support point is bisected.
// Degenerate grasps are reported, never thrown; std::invalid_argument on a non-positive tolerance.
ExactConeResult exactConeEpsilon(const Grasp& grasp, WrenchSpaceKind space,
                                 double tolerance = 1e-6);
ExactConeResult exactConeEpsilon(const Grasp& grasp, WrenchSpaceKind space,
                                 const ConeRefinementOptions& options);

// The certified interval of the true-cone ε at a fixed m.
struct EpsilonBracket {
  double lower = 0.0;  // ε with the m inscribed unit primitives of DESIGN.md
  double upper = 0.0;  // ε with the m circumscribed generators, scaled to the unit-force level
  bool lower_force_closure = false;
  bool upper_force_closure = false;  // false: the true cones certainly miss force closure
  int edges = 0;
  double lambda = 0.0;
  std::string reason;  // why the grasp is degenerate (then both bounds are 0), or which hull failed
                       // (a failed upper hull leaves upper infinite)
};

// lower: the m inscribed unit primitives θ_j = 2πj/m. upper: FrictionCone::circumscribedForces(m),
// n + (μ / cos(π/m)) u(θ_j), divided by √(1 + μ²) — without that factor the bound stays valid but
// is √(1 + μ²) times too loose for every m (see the .cpp). m ≥ 3 (std::invalid_argument otherwise);
// for L∞ the (m + 1)^k points must fit wrenchSpacePoints' limit (std::length_error otherwise).
EpsilonBracket epsilonBracket(const Grasp& grasp, int m, WrenchSpaceKind space);

}  // namespace srps::grasping
