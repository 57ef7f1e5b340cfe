// The paper's Table 1 (§5): the L1 grasp wrench space of three contacts with m = 3 … 16 primitive
// wrenches each, timed for the one-call Qhull baseline (BM_L1OneCall, hull_measures = false) and
// for the facet-pattern enumeration (BM_L1ThreeContact), side by side, on the equator
// grasp and on a generic asymmetric one. Run by hand, e.g.
//   <build>/bin/l1_eval_bench --benchmark_filter=BM_L1 --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true
#include "grasping/evaluation/detail/contact_wrenches.hpp"
#include "grasping/evaluation/detail/l1_three_contacts.hpp"
#include "grasping/evaluation/grasp_quality.hpp"

#include "tests/grasping/reference_grasps.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

namespace srps::grasping {
namespace {

Grasp equatorGrasp() { return test::equatorGrasp(0.5); }

// No symmetry at all: tilted normals and an off-centre reference point (force closure for m ≥ 4,
// ε ≈ 0.06; the hull has 208 facets at m = 8 and 1466 at m = 16).
Grasp genericGrasp() {
  Grasp grasp;
  grasp.contacts = {{{0.92, 0.14, 0.31}, {-0.81, -0.22, -0.54}, 0.6},
                    {{-0.37, 0.83, -0.12}, {0.45, -0.86, 0.24}, 0.6},
                    {{-0.48, -0.71, 0.22}, {0.38, 0.91, -0.17}, 0.6}};
  grasp.centre_of_mass = {0.03, -0.05, 0.02};
  return normalizedGrasp(grasp);
}

std::vector<std::vector<Wrench>> wrenchesOf(const Grasp& grasp, int m) {
  return primitiveWrenches(grasp, m, torqueScale(grasp));
}

// The results are kept whole for DoNotOptimize: GCC 12 can garble a lone double passed to its
// "+m,r" constraint (benchmark 1.7.1), which showed as a nonsense ε counter.
void BM_L1OneCall(benchmark::State& state, Grasp (*make)()) {
  const auto primitive = wrenchesOf(make(), static_cast<int>(state.range(0)));
  GraspQuality quality;
  for (auto _ : state) {
    quality = evaluateWrenchesOneCall(primitive, WrenchSpaceKind::l1, false);
    benchmark::DoNotOptimize(quality);
  }
  state.counters["epsilon"] = quality.epsilon;
}

void BM_L1ThreeContact(benchmark::State& state, Grasp (*make)()) {
  const auto primitive = wrenchesOf(make(), static_cast<int>(state.range(0)));
  std::optional<EpsilonResult> result;
  for (auto _ : state) {
    result = l1ThreeContactEpsilon(primitive);
    benchmark::DoNotOptimize(result);
  }
  state.counters["epsilon"] = result ? result->epsilon : -1.0;  // −1: structure not recognised
}

void tableOneSizes(benchmark::internal::Benchmark* b) {
  for (const int m : {3, 4, 6, 8, 12, 16}) b->Arg(m);
  b->Unit(benchmark::kMicrosecond);
}

BENCHMARK_CAPTURE(BM_L1OneCall, equator, equatorGrasp)->Apply(tableOneSizes);
BENCHMARK_CAPTURE(BM_L1ThreeContact, equator, equatorGrasp)->Apply(tableOneSizes);
BENCHMARK_CAPTURE(BM_L1OneCall, generic, genericGrasp)->Apply(tableOneSizes);
BENCHMARK_CAPTURE(BM_L1ThreeContact, generic, genericGrasp)->Apply(tableOneSizes);

}  // namespace
}  // namespace srps::grasping
