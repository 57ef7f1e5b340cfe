// GRASPIN end to end on each YCB object standing on a table (tests/control/ycb_table_scene.hpp):
// grasp planning with the PUMA's reachability, IK, the proven path to the pre-grasp, the
// simulated preshape, approach, closing, holding and lift, as `srps compile` runs it on
// `GRASPIN ycb FORCE 20`. Goal: median ≤ 1 s per object. Needs the shared data set ($SRPS_DATA or
// ../shared/data); the banana, on which the grasp planner finds no grasp, reports its time to
// that answer.
#include "tests/control/ycb_table_scene.hpp"

#include "control/parser.hpp"
#include "control/program_compiler.hpp"
#include "tests/support/test_data.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace srps;

void BM_Graspin(benchmark::State& state, control::test::YcbObject object) {
  const auto data = test::sharedDataDir();
  if (!data || !std::filesystem::exists(*data / "ycb_meshes" / object.file)) {
    state.SkipWithError("the shared data set's ycb_meshes are not there");
    return;
  }
  const modeling::Scene scene =
      control::test::ycbOnTable(*data / "ycb_meshes" / object.file, object.mass);
  const control::ParseResult program =
      control::parseProgram("GRASPIN ycb FORCE 20\n", "graspin.srps");
  bool held = false;
  for (auto _ : state) {
    control::Simulator simulator(scene, control::test::shippedRobot());
    const control::CompileResult compiled = control::compileProgram(program.program, simulator);
    held = compiled.ok();
    benchmark::DoNotOptimize(compiled);
  }
  state.counters["held"] = held ? 1.0 : 0.0;
}

BENCHMARK_CAPTURE(BM_Graspin, YcbBanana, control::test::kYcbObjects[0])
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);
BENCHMARK_CAPTURE(BM_Graspin, YcbCrackerBox, control::test::kYcbObjects[1])
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);
BENCHMARK_CAPTURE(BM_Graspin, YcbMustardBottle, control::test::kYcbObjects[2])
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);
BENCHMARK_CAPTURE(BM_Graspin, YcbPowerDrill, control::test::kYcbObjects[3])
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);
BENCHMARK_CAPTURE(BM_Graspin, YcbTomatoSoupCan, control::test::kYcbObjects[4])
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);

}  // namespace
