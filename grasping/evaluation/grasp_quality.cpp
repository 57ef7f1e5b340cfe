#include "grasping/evaluation/grasp_quality.hpp"

#include "grasping/evaluation/detail/contact_wrenches.hpp"
#include "grasping/evaluation/detail/convex_hull.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace srps::grasping {

std::string degeneracyOf(const Grasp& grasp) {
  if (grasp.contacts.empty()) return "the grasp has no contacts";
  if (!grasp.centre_of_mass.allFinite()) return "the centre of mass is not finite";
  if (grasp.lambda && !(std::isfinite(*grasp.lambda) && *grasp.lambda > 0.0))
    return "lambda must be positive and finite";
  for (std::size_t i = 0; i < grasp.contacts.size(); ++i) {
    const Contact& c = grasp.contacts[i];
    const std::string name = "contact " + std::to_string(i);
    if (!c.position.allFinite()) return name + " has a non-finite position";
    if (!c.normal.allFinite() || c.normal.norm() < 1e-12)
      return name + " has a zero or non-finite normal";
    if (std::abs(c.normal.norm() - 1.0) > 1e-9)
      return name + " has a normal that is not unit length";
    if (!std::isfinite(c.mu) || c.mu < 0.0)
      return name + " has a negative or non-finite friction coefficient";
  }
  return {};
}

Grasp normalizedGrasp(const Grasp& grasp) {
  Grasp out = grasp;
  for (Contact& c : out.contacts) {
    const double length = c.normal.norm();
    if (std::isfinite(length) && length >= 1e-12) c.normal /= length;
  }
  return out;
}

GraspQuality evaluateWrenchesOneCall(const std::vector<std::vector<Wrench>>& primitive,
                                     WrenchSpaceKind space_kind, bool hull_measures) {
  GraspQuality quality;
  const WrenchSpacePoints space = wrenchSpacePoints(primitive, space_kind);
  const ConvexHull6 hull = convexHull6(space.points, hull_measures);
  if (hull.status != ConvexHull6::Status::ok) {
    quality.degenerate = "the wrench space is not full-dimensional: " + hull.message;
    return quality;
  }
  if (hull_measures) {
    quality.volume = hull.volume;
    quality.facets = hull.facets.size();
  }
  double nearest = std::numeric_limits<double>::infinity();
  const HullFacet* weakest = nullptr;
  for (const HullFacet& facet : hull.facets)
    if (-facet.offset < nearest) nearest = -facet.offset, weakest = &facet;
  if (weakest) {
    std::set<int> contacts;
    for (int v : weakest->vertices)
      for (int c : space.contacts_of_point[static_cast<std::size_t>(v)]) contacts.insert(c);
    quality.weakest_contacts.assign(contacts.begin(), contacts.end());
  }
  quality.force_closure = nearest > kStrictlyInside;
  quality.epsilon = quality.force_closure ? nearest : 0.0;
  return quality;
}

GraspQuality evaluateGraspOneCall(const Grasp& grasp, const EvaluationOptions& options) {
  const std::string degenerate = degeneracyOf(grasp);
  if (!degenerate.empty()) {
    GraspQuality quality;
    quality.degenerate = degenerate;
    return quality;
  }
  const double lambda = torqueScale(grasp);
  GraspQuality quality = evaluateWrenchesOneCall(primitiveWrenches(grasp, options.edges, lambda),
                                                 options.space, options.hull_measures);
  quality.lambda = lambda;
  return quality;
}

}  // namespace srps::grasping
