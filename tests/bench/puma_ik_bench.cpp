// PUMA 560 inverse kinematics, all eight solutions of one flange pose (goal ≤ 2 µs), on
// poses of random configurations within the limits (seeded). Run by hand:
//   <build>/bin/robot_collision_bench --benchmark_filter=Ik --benchmark_repetitions=5
#include "modeling/robots/puma560.hpp"

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace srps::modeling {
namespace {

void BM_PumaIkAllEight(benchmark::State& state) {
  const Puma560 puma;
  std::mt19937 random(560);
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < 1024; ++i) {
    PumaJoints q;
    for (int k = 0; k < 6; ++k) {
      const DhJoint& joint = puma.chain().joint(static_cast<std::size_t>(k));
      q[k] = std::uniform_real_distribution<double>(joint.q_min, joint.q_max)(random);
    }
    poses.push_back(puma.base_T_flange(q));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const IkResult result = puma.inverseKinematics(poses[i++ & 1023]);
    benchmark::DoNotOptimize(result);
  }
}
BENCHMARK(BM_PumaIkAllEight);

}  // namespace
}  // namespace srps::modeling
