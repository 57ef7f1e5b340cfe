#include "grasping/evaluation/grasp_evaluator.hpp"

#include "grasping/evaluation/detail/contact_wrenches.hpp"
#include "grasping/evaluation/detail/l1_three_contacts.hpp"
#include "grasping/evaluation/detail/linf_incremental.hpp"

#include <optional>

namespace srps::grasping {

GraspQuality evaluateWrenches(const std::vector<std::vector<Wrench>>& primitive,
                              WrenchSpaceKind space, bool hull_measures, EpsilonMethod method) {
  if (method == EpsilonMethod::one_call || hull_measures)
    return evaluateWrenchesOneCall(primitive, space, hull_measures);
  std::optional<EpsilonResult> fast;
  if (space == WrenchSpaceKind::l1 && primitive.size() == 3)
    fast = l1ThreeContactEpsilon(primitive);
  if (space == WrenchSpaceKind::linf) fast = linfIncrementalEpsilon(primitive);
  if (!fast) return evaluateWrenchesOneCall(primitive, space, false);
  GraspQuality quality;
  quality.force_closure = fast->force_closure;
  quality.epsilon = fast->epsilon;
  quality.weakest_contacts = fast->weakest_contacts;
  return quality;
}

GraspQuality evaluateGrasp(const Grasp& grasp, const EvaluationOptions& options,
                           EpsilonMethod method) {
  GraspQuality quality;
  quality.degenerate = degeneracyOf(grasp);
  if (!quality.degenerate.empty()) return quality;
  const double lambda = torqueScale(grasp);
  quality = evaluateWrenches(primitiveWrenches(grasp, options.edges, lambda), options.space,
                             options.hull_measures, method);
  quality.lambda = lambda;
  return quality;
}

GraspQuality evaluateFormClosure(const Grasp& grasp) {
  constexpr std::size_t kLeastContacts = 7;
  Grasp frictionless = grasp;
  for (Contact& contact : frictionless.contacts) contact.mu = 0.0;
  GraspQuality quality;
  quality.degenerate = degeneracyOf(frictionless);
  if (!quality.degenerate.empty() || frictionless.contacts.size() < kLeastContacts) return quality;
  EvaluationOptions options;
  options.edges = 1;  // a frictionless cone is its normal
  options.space = WrenchSpaceKind::l1;
  options.hull_measures = false;
  return evaluateGrasp(frictionless, options);
}

}  // namespace srps::grasping
