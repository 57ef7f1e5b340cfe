#include "grasping/evaluation/cone_refinement.hpp"

#include "grasping/evaluation/detail/contact_wrenches.hpp"
#include "grasping/evaluation/detail/convex_hull.hpp"
#include "grasping/evaluation/detail/friction_cone.hpp"
#include "grasping/evaluation/grasp_quality.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <utility>

namespace srps::grasping {

std::string_view statusName(ExactConeStatus status) {
  switch (status) {
    case ExactConeStatus::converged:
      return "converged";
    case ExactConeStatus::no_force_closure:
      return "no_force_closure";
    case ExactConeStatus::undecided:
      return "undecided";
    case ExactConeStatus::not_converged:
      return "not_converged";
    case ExactConeStatus::degenerate:
      return "degenerate";
  }
  return "unknown";
}

// Why lower ≤ true ≤ upper holds with the unit-force normalisation of DESIGN.md.
//
// Contact i's true set is the disc D_i of the header: it lies in the plane f·n = c with
// c = 1/√(1 + μ²) and has radius cμ about c n.
// * Lower: the primitives c (n + μ u(θ_j)) are points of D_i's rim, so their polygon is inside D_i.
// * Upper: the lines x·u(θ_j) = μ touch the circle of radius μ at the θ_j; consecutive ones meet
//   on the gap's bisector at radius μ / cos(δ_j/2) (every gap δ_j < π), so the polygon of those
//   meeting points holds the radius-μ circle, and c times it holds D_i.
// Each per-contact set of the lower bound is inside D_i and D_i is inside each set of the upper
// bound. The L1 hull of a union and the L∞ hull of a Minkowski sum of {0} ∪ set grow with the
// sets, and so does ε (a ball about the origin inside the smaller space is inside the larger).
//
// The circumscribed generators as they are often written, n + (μ / cos(π/m)) u(θ_j), leave the
// factor c out. They still bound ε from above: with s = 1/c > 1 they are s times a polygon P
// holding D_i, and a hull that holds s·P and 0 holds P (L∞ always has 0; L1 has it when it has
// force closure, and when it has none the halfspace through 0 that holds s·P holds P and D_i too,
// so the true ε is 0). But they sit at f·n = 1 instead of c: for a common μ the whole space is
// exactly √(1 + μ²) times the tight one (11.8 % at μ = 0.5) at every m, so the gap never closes and
// no tolerance is ever certified. Both bounds here carry c. (Under the other reading of "true
// cone", the hull of every unit force inside the cone, the unscaled pyramid truncated at f·n = 1
// would be the natural upper bound, but the inscribed primitives, which never reach n, would not
// converge to that either.)

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// A point set counts as flat when its smallest singular value is this small relative to its
// largest: then its hull certainly has no interior, rather than Qhull having failed on it.
constexpr double kFlatRatio = 1e-12;

// convexHull6's fixed options merge nearly coplanar facets, and on these inputs (each contact's
// points in one 2-plane, L∞'s parallelograms, bisection making exactly symmetric subsets) Qhull
// at times stops with a topology error ("wide merge due to dupridge"): on the equator grasp from
// about 280 L1 points on, and on some L∞ spaces of 64 points. Which input it accepts is erratic,
// so the hull is tried with these joggles in turn, each scaling every point about the origin by
// its own random factor within that relative size: inwards for a lower bound, outwards for an
// upper one. Inwards, a point stays inside conv(set ∪ {0}), which lies in the true space whenever
// the scaled set has force closure (its hull then holds 0 strictly, and so does the unscaled
// one's). Outwards, the scaled hull holds the unscaled one whenever it holds 0, and a halfspace
// through 0 that holds the scaled points holds the unscaled ones, so "no force closure" stays
// certain. Either way the bound stays certified and moves by at most that relative size.
constexpr std::array<double, 4> kJoggles = {1e-8, 0.0, 1e-10, 1e-6};

// One contact's cone with its current angular partition. A frictionless contact has one force, n.
struct ConeState {
  FrictionCone cone;
  Eigen::Vector3d arm;         // p − c
  double scale;                // 1/√(1 + μ²)
  std::vector<double> angles;  // sorted in [0, 2π), empty when μ = 0

  int forceCount() const { return angles.empty() ? 1 : static_cast<int>(angles.size()); }
  double gapEnd(std::size_t j) const {
    return j + 1 < angles.size() ? angles[j + 1] : angles[0] + kTwoPi;
  }
  Eigen::Vector3d rimForce(double theta, double radius) const {
    const TangentBasis& b = cone.basis();
    return scale * (cone.normal() + radius * (std::cos(theta) * b.t1 + std::sin(theta) * b.t2));
  }
};

// Contact i's share of the support function in the wrench direction d: since d·w(f) = g·f with
// g = d_f + λ d_τ × (p − c), each set's support is its largest g·f.
struct ConeSupport {
  double exact = 0.0;          // the disc D_i: c (g·n + μ |g_t|)
  double inscribed = 0.0;      // the lower polygon: its vertex nearest the support angle
  double circumscribed = 0.0;  // the upper polygon: the vertex of the gap holding that angle
  int gap = -1;                // that gap; −1 when every rim point supports d alike
};

ConeSupport supportOf(const ConeState& s, const Wrench& d, double lambda) {
  const Eigen::Vector3d g = d.head<3>() + lambda * d.tail<3>().cross(s.arm);
  const double along = g.dot(s.cone.normal());
  ConeSupport support;
  support.exact = support.inscribed = support.circumscribed = s.scale * along;
  if (s.angles.empty()) return support;
  const double a = g.dot(s.cone.basis().t1), b = g.dot(s.cone.basis().t2);
  const double tangential = std::hypot(a, b), mu = s.cone.mu();
  support.exact += s.scale * mu * tangential;
  support.inscribed = support.circumscribed = support.exact;
  if (tangential == 0.0) return support;
  double theta = std::atan2(b, a);
  if (theta < 0.0) theta += kTwoPi;
  const auto next = std::upper_bound(s.angles.begin(), s.angles.end(), theta);
  const std::size_t j = next == s.angles.begin()
                            ? s.angles.size() - 1
                            : static_cast<std::size_t>(next - s.angles.begin()) - 1;
  if (theta < s.angles[j]) theta += kTwoPi;  // the gap that wraps past 2π
  const double gap = s.gapEnd(j) - s.angles[j];
  const double nearest = std::min(theta - s.angles[j], s.gapEnd(j) - theta);
  support.inscribed = s.scale * (along + mu * tangential * std::cos(nearest));
  support.circumscribed =
      s.scale *
      (along + mu * tangential * std::cos(theta - s.angles[j] - 0.5 * gap) / std::cos(0.5 * gap));
  support.gap = static_cast<int>(j);
  return support;
}

std::vector<std::vector<Wrench>> boundSets(const std::vector<ConeState>& cones,
                                           const Eigen::Vector3d& centre, double lambda,
                                           bool upper) {
  std::vector<std::vector<Wrench>> sets;
  sets.reserve(cones.size());
  for (const ConeState& s : cones) {
    std::vector<Wrench> own;
    const Eigen::Vector3d p = centre + s.arm;
    if (s.angles.empty()) own.push_back(contactWrench(p, centre, lambda, s.cone.normal()));
    for (std::size_t j = 0; j < s.angles.size(); ++j) {
      const double gap = s.gapEnd(j) - s.angles[j];
      const Eigen::Vector3d f =
          upper ? s.rimForce(s.angles[j] + 0.5 * gap, s.cone.mu() / std::cos(0.5 * gap))
                : s.rimForce(s.angles[j], s.cone.mu());
      own.push_back(contactWrench(p, centre, lambda, f));
    }
    sets.push_back(std::move(own));
  }
  return sets;
}

double pointCount(const std::vector<ConeState>& cones, WrenchSpaceKind space) {
  double count = space == WrenchSpaceKind::l1 ? 0.0 : 1.0;
  for (const ConeState& s : cones)
    count = space == WrenchSpaceKind::l1 ? count + s.forceCount() : count * (s.forceCount() + 1);
  return count;
}

bool isFlat(const std::vector<Wrench>& points) {
  if (points.size() < 7) return true;
  Wrench mean = Wrench::Zero();
  for (const Wrench& w : points) mean += w;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix<double, Eigen::Dynamic, 6> centred(static_cast<Eigen::Index>(points.size()), 6);
  for (std::size_t k = 0; k < points.size(); ++k)
    centred.row(static_cast<Eigen::Index>(k)) = (points[k] - mean).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix<double, Eigen::Dynamic, 6>> svd(centred);
  return svd.singularValues()(5) <= kFlatRatio * svd.singularValues()(0);
}

// One bound's wrench space: its ε and the facets the refinement follows.
struct BoundHull {
  bool ok = false;
  bool flat = false;      // certified: the points span less than R⁶
  double distance = 0.0;  // signed distance of the nearest facet; ≤ 0 when the origin is not inside
  std::size_t weakest = 0;  // that facet's index
  std::vector<HullFacet> facets;
  std::string message;  // Qhull's reason when it failed
};

BoundHull hullOf(std::vector<Wrench> points, double joggle) {
  std::mt19937_64 random(0x5eedc0ffee);  // fixed: the same grasp gives the same bounds
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (Wrench& w : points) w *= 1.0 + joggle * unit(random);
  ConvexHull6 hull = convexHull6(points, false);
  BoundHull bound;
  if (hull.status != ConvexHull6::Status::ok || hull.facets.empty()) {
    bound.flat = isFlat(points);
    bound.message = hull.message;
    return bound;
  }
  bound.ok = true;
  bound.facets = std::move(hull.facets);
  bound.distance = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < bound.facets.size(); ++f)
    if (-bound.facets[f].offset < bound.distance)
      bound.distance = -bound.facets[f].offset, bound.weakest = f;
  return bound;
}

// The one place where the refinement evaluates a bound: the points and hull of
// evaluateWrenchesOneCall(sets, space, false), but keeping every facet, because following only
// the weakest one, as §5 does, is far too slow here. Measured on the equator grasp (L1, to 1e-6):
// many facets of the lower bound lie almost as near as the weakest, so refining for the weakest
// facet alone left the gap at 1e-4 after 80 hulls (120 s), and doubling its cones grows the hull
// like m³ (12 s at m = 96, gap 1.5e-4). A faster evaluator can take this place if it reports the
// facets nearer than a given distance, with their normals.
BoundHull evaluateBound(const std::vector<std::vector<Wrench>>& sets, WrenchSpaceKind space,
                        bool upper) {
  // ConeRefinementOptions::max_points is the limit here, not wrenchSpacePoints' own.
  const WrenchSpacePoints points =
      wrenchSpacePoints(sets, space, std::numeric_limits<std::size_t>::max());
  const double sign = upper ? 1.0 : -1.0;
  BoundHull bound;
  for (double joggle : kJoggles) {
    bound = hullOf(points.points, sign * joggle);
    if (bound.ok || bound.flat) break;
  }
  return bound;
}

// The bracket needs no facets: ε alone, through the one-call evaluator (a faster dispatcher can
// take its place here).
GraspQuality evaluateSets(const std::vector<std::vector<Wrench>>& sets, WrenchSpaceKind space) {
  return evaluateWrenchesOneCall(sets, space, false);
}

}  // namespace

ExactConeResult exactConeEpsilon(const Grasp& grasp, WrenchSpaceKind space, double tolerance) {
  ConeRefinementOptions options;
  options.tolerance = tolerance;
  return exactConeEpsilon(grasp, space, options);
}

ExactConeResult exactConeEpsilon(const Grasp& grasp, WrenchSpaceKind space,
                                 const ConeRefinementOptions& options) {
  if (!(options.tolerance > 0.0) || options.max_primitives < 3 || options.max_iterations < 1)
    throw std::invalid_argument(
        "exact cone epsilon: tolerance must be positive, max_primitives at least 3 and "
        "max_iterations at least 1");
  ExactConeResult result;
  result.reason = degeneracyOf(grasp);
  if (!result.reason.empty()) return result;
  result.lambda = torqueScale(grasp);

  // §5: "in the beginning ... each friction cone is represented only by three primitive contact
  // wrenches": the DESIGN.md primitives for m = 3.
  std::vector<ConeState> cones;
  for (const Contact& c : grasp.contacts) {
    ConeState s{FrictionCone(c.normal, c.mu),
                c.position - grasp.centre_of_mass,
                1.0 / std::sqrt(1.0 + c.mu * c.mu),
                {}};
    if (c.mu > 0.0) s.angles = {0.0, kTwoPi / 3.0, 2.0 * kTwoPi / 3.0};
    cones.push_back(std::move(s));
  }
  const std::size_t k = cones.size();
  result.upper = std::numeric_limits<double>::infinity();  // until a circumscribed hull exists
  const auto stop = [&](ExactConeStatus status, std::string reason) {
    result.status = status;
    result.reason = std::move(reason);
    result.force_closure = result.lower > 0.0;
    result.epsilon = result.force_closure ? 0.5 * (result.lower + result.upper) : 0.0;
    for (const ConeState& s : cones) result.primitives.push_back(s.forceCount());
    return result;
  };
  const auto capped = [&](std::string why) {
    return stop(result.lower > 0.0 ? ExactConeStatus::not_converged : ExactConeStatus::undecided,
                std::move(why));
  };

  // A cone's gap is bisected for a direction only when its two polygons differ there by more than
  // this share of the tolerance: L1 takes the largest contact's support, L∞ adds all k of them.
  const double worth =
      options.tolerance / (space == WrenchSpaceKind::l1 ? 4.0 : 4.0 * static_cast<double>(k));
  double predicted_facets = 0.0;  // of the next hull, from the last one's count
  for (;;) {
    if (result.iterations == options.max_iterations)
      return capped("stopped after " + std::to_string(result.iterations) + " iterations");
    if (pointCount(cones, space) > static_cast<double>(options.max_points))
      return capped("the next hull would have more than " + std::to_string(options.max_points) +
                    " points");
    if (predicted_facets > static_cast<double>(options.max_facets))
      return capped("the next hull would have about " +
                    std::to_string(static_cast<long long>(predicted_facets)) + " facets (limit " +
                    std::to_string(options.max_facets) + ")");
    ++result.iterations;

    // The upper bound first: when even the circumscribed cones miss force closure, the true ones
    // do too (their wrench space is inside), and ε = 0 with no refinement at all.
    const BoundHull up =
        evaluateBound(boundSets(cones, grasp.centre_of_mass, result.lambda, true), space, true);
    if (up.flat || (up.ok && up.distance <= kStrictlyInside)) {
      result.lower = result.upper = 0.0;
      return stop(ExactConeStatus::no_force_closure,
                  up.flat ? "the circumscribed wrench space is flat"
                          : "the circumscribed cones miss force closure");
    }
    if (!up.ok) return capped("Qhull failed on the upper bound: " + up.message);
    const BoundHull low =
        evaluateBound(boundSets(cones, grasp.centre_of_mass, result.lambda, false), space, false);
    if (!low.ok && !low.flat) return capped("Qhull failed on the lower bound: " + low.message);
    // Bisection nests the polygons, so both bounds are monotone; min/max only absorb round-off.
    result.upper = std::min(result.upper, up.distance);
    if (low.ok && low.distance > kStrictlyInside)
      result.lower = std::max(result.lower, low.distance);
    if (result.lower > 0.0 && result.upper - result.lower <= options.tolerance)
      return stop(ExactConeStatus::converged, {});

    // §5 supplements the cones spanning the weakest surface. Here, per facet normal d: bisect the
    // gap holding each cone's support angle where the cone's two polygons still differ. In L1 a
    // cone whose circumscribed support lies below the inscribed level cannot move either bound in
    // d, whether it spans the facet or not; in L∞ only the positive parts of the supports count.
    // Until the lower bound has force closure the question is whether the true cones have it,
    // and a difference of a quarter of the upper bound can still decide it.
    const double threshold = result.lower > 0.0 ? worth : std::min(worth, 0.25 * result.upper);
    std::vector<std::vector<char>> marked(k);
    for (std::size_t i = 0; i < k; ++i) marked[i].assign(cones[i].angles.size(), 0);
    bool any = false;
    std::vector<ConeSupport> supports(k);
    const auto refineAlong = [&](const Wrench& d) {
      double level = -std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < k; ++i) {
        supports[i] = supportOf(cones[i], d, result.lambda);
        level = std::max(level, supports[i].inscribed);
      }
      for (std::size_t i = 0; i < k; ++i) {
        const ConeSupport& s = supports[i];
        if (s.gap < 0) continue;
        const double differ = space == WrenchSpaceKind::l1
                                  ? (s.circumscribed > level ? s.circumscribed - s.inscribed : 0.0)
                                  : std::max(0.0, s.circumscribed) - std::max(0.0, s.inscribed);
        if (differ > threshold) marked[i][static_cast<std::size_t>(s.gap)] = 1, any = true;
      }
    };
    // Every lower facet nearer than the upper bound holds the lower bound down (with 3-fold
    // symmetry there are dozens almost as near as the weakest); the upper's weakest facet is
    // where the upper bound is decided.
    if (low.ok) {
      const double target = result.upper - 0.5 * options.tolerance;
      for (const HullFacet& f : low.facets)
        if (-f.offset < target) refineAlong(f.normal);
    }
    refineAlong(up.facets[up.weakest].normal);
    if (!low.ok || !any) {
      // A lower hull still flat has no facet to follow, and round-off can hide every difference
      // (the weakest lower facet alone always has one above `threshold` otherwise): refine
      // everywhere.
      for (auto& m : marked) std::fill(m.begin(), m.end(), 1);
    }

    double growth = 1.0;
    for (std::size_t i = 0; i < k; ++i) {
      const auto added = std::count(marked[i].begin(), marked[i].end(), 1);
      if (cones[i].forceCount() + added > options.max_primitives)
        return capped("contact " + std::to_string(i) + " would need more than " +
                      std::to_string(options.max_primitives) + " primitive forces");
      growth *= static_cast<double>(cones[i].forceCount() + added) / cones[i].forceCount();
    }
    // Three contacts' hulls have about one facet per triple of polygon edges.
    predicted_facets = static_cast<double>(std::max(up.facets.size(), low.facets.size())) * growth;
    for (std::size_t i = 0; i < k; ++i) {
      ConeState& s = cones[i];
      std::vector<double> mids;
      for (std::size_t j = 0; j < s.angles.size(); ++j)
        if (marked[i][j]) {
          const double mid = 0.5 * (s.angles[j] + s.gapEnd(j));
          mids.push_back(mid >= kTwoPi ? mid - kTwoPi : mid);
        }
      s.angles.insert(s.angles.end(), mids.begin(), mids.end());
      std::sort(s.angles.begin(), s.angles.end());
    }
  }
}

EpsilonBracket epsilonBracket(const Grasp& grasp, int m, WrenchSpaceKind space) {
  if (m < 3)
    throw std::invalid_argument("epsilon bracket: a circumscribed pyramid needs at least 3 edges");
  EpsilonBracket bracket;
  bracket.edges = m;
  bracket.reason = degeneracyOf(grasp);
  if (!bracket.reason.empty()) return bracket;
  bracket.lambda = torqueScale(grasp);

  std::vector<std::vector<Wrench>> lower, upper;
  for (const Contact& c : grasp.contacts) {
    const FrictionCone cone(c.normal, c.mu);
    std::vector<Eigen::Vector3d> inscribed = cone.inscribedForces(m),
                                 circumscribed = cone.circumscribedForces(m);
    if (c.mu == 0.0) inscribed.resize(1), circumscribed.resize(1);  // m copies of n: the same hull
    const double scale = 1.0 / std::sqrt(1.0 + c.mu * c.mu);
    std::vector<Wrench> in, out;
    for (const Eigen::Vector3d& f : inscribed)
      in.push_back(contactWrench(c.position, grasp.centre_of_mass, bracket.lambda, f));
    for (const Eigen::Vector3d& f : circumscribed)
      out.push_back(contactWrench(c.position, grasp.centre_of_mass, bracket.lambda, scale * f));
    lower.push_back(std::move(in));
    upper.push_back(std::move(out));
  }
  const GraspQuality low = evaluateSets(lower, space);
  const GraspQuality up = evaluateSets(upper, space);
  bracket.lower_force_closure = low.force_closure;
  bracket.lower = low.epsilon;
  bracket.upper_force_closure = up.force_closure;
  bracket.upper = up.epsilon;
  if (!up.degenerate.empty() && !isFlat(wrenchSpacePoints(upper, space).points)) {
    // Qhull failed on a full-dimensional set: nothing is known from above.
    bracket.upper = std::numeric_limits<double>::infinity();
    bracket.reason = "upper bound: " + up.degenerate;
  } else if (!low.degenerate.empty() && up.force_closure) {
    bracket.reason = "lower bound: " + low.degenerate;
  }
  return bracket;
}

}  // namespace srps::grasping
