#pragma once

#include "grasping/evaluation/grasp_quality.hpp"

namespace srps::grasping {

// Which algorithm computes ε.
enum class EpsilonMethod {
  automatic,  // the fastest exact method for the grasp, falling back to the one-call hull
  one_call,   // one Qhull call on every wrench of the space (the reference)
};

// Evaluates a grasp by §5. With options.hull_measures the whole hull is built (volume and facet
// count need it); otherwise ε comes from the fastest exact method: facet enumeration for L1
// with three contacts, incremental support sums for L∞. Every method gives the one-call ε.
GraspQuality evaluateGrasp(const Grasp& grasp, const EvaluationOptions& options,
                           EpsilonMethod method = EpsilonMethod::automatic);

// The evaluation the planner ranks grasps by: L1 with `friction_edges` per cone, ε alone.
inline EvaluationOptions rankingEvaluation(int friction_edges) {
  EvaluationOptions evaluation;
  evaluation.edges = friction_edges;
  evaluation.space = WrenchSpaceKind::l1;
  evaluation.hull_measures = false;
  return evaluation;
}

// Form closure: whether the contacts hold the object without friction (each pushes only along its
// normal, μ = 0), and the L1 ε of those normal wrenches. It takes at least seven frictionless
// contacts to hold a body in space (Markenscoff, Ni and Papadimitriou 1990), so fewer are not form
// closure without a hull being built.
GraspQuality evaluateFormClosure(const Grasp& grasp);

// The same on given primitive wrenches (contact i's in primitive[i], in cone order).
GraspQuality evaluateWrenches(const std::vector<std::vector<Wrench>>& primitive,
                              WrenchSpaceKind space, bool hull_measures,
                              EpsilonMethod method = EpsilonMethod::automatic);

}  // namespace srps::grasping
