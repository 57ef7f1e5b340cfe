// ε of the L∞ grasp wrench space (eq. 8): the one-call hull of all (m+1)^k Minkowski sums against
// the hull grown by support sums (grasping/evaluation/detail/linf_incremental.*), on the same
// grasps in the same binary. Run by hand, e.g.
//   <build>/bin/linf_eval_bench --benchmark_filter='BM_Linf(OneCall|Incremental)/8'
// (Results are kept in objects, not doubles: this Google Benchmark's DoNotOptimize may hand a
// double in a general register back garbled under GCC -O3.)
// The "sums" counter is how many of the (m+1)^k sums ("of") the incremental hull was given.
#include "grasping/evaluation/detail/contact_wrenches.hpp"
#include "grasping/evaluation/detail/linf_incremental.hpp"
#include "grasping/evaluation/grasp_quality.hpp"

#include "tests/grasping/reference_grasps.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

namespace srps::grasping {
namespace {

using Primitive = std::vector<std::vector<Wrench>>;

using test::equatorGrasp;

// The first force-closure grasp (at m = 3) from a fixed seed: `contacts` points anywhere on a
// sphere of radius 0.7 with normals near the inward ones and μ in [0.3, 1]. No symmetry.
Grasp randomForceClosureGrasp(int contacts, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto direction = [&] {
    return Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
  };
  for (;;) {
    Grasp grasp;
    grasp.centre_of_mass = Eigen::Vector3d(0.05, -0.02, 0.03);
    for (int i = 0; i < contacts; ++i) {
      const Eigen::Vector3d p = direction();
      grasp.contacts.push_back(
          {0.7 * p, (-p + 0.2 * direction()).normalized(), 0.3 + 0.7 * unit(rng)});
    }
    const auto result = linfIncrementalEpsilon(primitiveWrenches(grasp, 3, torqueScale(grasp)));
    if (result && result->force_closure) return grasp;
  }
}

Primitive primitiveOf(const Grasp& grasp, int m) {
  return primitiveWrenches(grasp, m, torqueScale(grasp));
}

double sumCount(const Primitive& primitive) {
  double count = 1.0;
  for (const auto& own : primitive) count *= static_cast<double>(own.size() + 1);
  return count;
}

void runOneCall(benchmark::State& state, const Grasp& grasp) {
  const Primitive primitive = primitiveOf(grasp, static_cast<int>(state.range(0)));
  GraspQuality last;
  for (auto _ : state) {
    last = evaluateWrenchesOneCall(primitive, WrenchSpaceKind::linf, false);
    benchmark::DoNotOptimize(last);
  }
  state.counters["eps"] = last.epsilon;
  state.counters["sums"] = sumCount(primitive);
  state.counters["of"] = sumCount(primitive);
}

void runIncremental(benchmark::State& state, const Grasp& grasp) {
  const Primitive primitive = primitiveOf(grasp, static_cast<int>(state.range(0)));
  LinfIncrementalStats stats;
  std::optional<EpsilonResult> last;
  for (auto _ : state) {
    last = linfIncrementalEpsilon(primitive, &stats);
    benchmark::DoNotOptimize(last);
  }
  if (!last) {
    state.SkipWithError("the incremental hull refused the grasp");
    return;
  }
  state.counters["eps"] = last->epsilon;
  state.counters["sums"] = static_cast<double>(stats.sums);
  state.counters["of"] = sumCount(primitive);
}

const Grasp& equator() {
  static const Grasp grasp = equatorGrasp(0.5);
  return grasp;
}
const Grasp& generic() {
  static const Grasp grasp = randomForceClosureGrasp(3, 2024u);
  return grasp;
}
const Grasp& twoContacts() {
  static const Grasp grasp = [] {
    Grasp g = randomForceClosureGrasp(3, 7u);
    g.contacts.pop_back();
    return g;
  }();
  return grasp;
}
const Grasp& fiveContacts() {
  static const Grasp grasp = randomForceClosureGrasp(5, 5555u);
  return grasp;
}
const Grasp& fourContacts() {
  static const Grasp grasp = randomForceClosureGrasp(4, 4242u);
  return grasp;
}

void BM_LinfOneCall(benchmark::State& state) { runOneCall(state, equator()); }
void BM_LinfIncremental(benchmark::State& state) { runIncremental(state, equator()); }
void BM_LinfOneCallGeneric(benchmark::State& state) { runOneCall(state, generic()); }
void BM_LinfIncrementalGeneric(benchmark::State& state) { runIncremental(state, generic()); }
// Two point contacts never span R⁶ (no torque about the line through them): the incremental
// method refuses at once and the dispatcher falls back; this measures the cost of refusing.
void BM_LinfOneCallTwoContacts(benchmark::State& state) { runOneCall(state, twoContacts()); }
void BM_LinfRefusalTwoContacts(benchmark::State& state) {
  const Primitive primitive = primitiveOf(twoContacts(), static_cast<int>(state.range(0)));
  std::optional<EpsilonResult> last;
  for (auto _ : state) {
    last = linfIncrementalEpsilon(primitive);
    benchmark::DoNotOptimize(last);
  }
  if (last) state.SkipWithError("two point contacts should be refused");
}
void BM_LinfOneCallFiveContacts(benchmark::State& state) { runOneCall(state, fiveContacts()); }
void BM_LinfIncrementalFiveContacts(benchmark::State& state) {
  runIncremental(state, fiveContacts());
}
void BM_LinfOneCallFourContacts(benchmark::State& state) { runOneCall(state, fourContacts()); }
void BM_LinfIncrementalFourContacts(benchmark::State& state) {
  runIncremental(state, fourContacts());
}

BENCHMARK(BM_LinfOneCall)->Arg(3)->Arg(4)->Arg(6)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LinfIncremental)->Arg(3)->Arg(4)->Arg(6)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LinfOneCallGeneric)->Arg(3)->Arg(4)->Arg(6)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LinfIncrementalGeneric)->Arg(3)->Arg(4)->Arg(6)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LinfOneCallFourContacts)->Arg(3)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LinfIncrementalFourContacts)->Arg(3)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LinfOneCallFiveContacts)->Arg(3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LinfIncrementalFiveContacts)->Arg(3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LinfOneCallTwoContacts)->Arg(3)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LinfRefusalTwoContacts)->Arg(3)->Arg(8)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace srps::grasping
