// FK + the full collision check of the PUMA 560 and the hand against a 20-body scene (goal
// ≤ 20 µs per configuration): a table, 9 obstacle boxes and cylinders, 10 object
// meshes (blocks and icospheres) spread over the workspace, random configurations within the
// joint limits (seeded). Also the narrow-phase-only cost for reference: every world body
// against every robot body with no bounds culling.
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/robots/hand_description.hpp"
#include "modeling/robots/robot_description.hpp"
#include "modeling/robots/robot_model.hpp"
#include "modeling/world/robot_collision.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

namespace {

using namespace srps::modeling;

struct Fixture {
  RobotModel robot;
  CollisionWorld world;
  std::vector<PumaJoints> configurations;
  std::vector<PumaJoints> free_configurations;  // the collision-free ones: every pair is tested
  HandConfiguration hand;
};

Fixture& fixture() {
  static Fixture* f = [] {
    const std::filesystem::path root = SRPS_SOURCE_DIR;
    const RobotDescription d = loadRobotDescription(root / "data/robots/puma560.yaml");
    auto* fx = new Fixture{
        RobotModel(d.chain, d.link_radii, loadHandModel(root / "data/robots/hand.yaml")),
        {},
        {},
        {},
        {}};
    fx->world.addHalfSpace("floor", HalfSpace{Eigen::Vector3d::UnitZ(), -0.7});
    std::mt19937 random(20);
    std::uniform_real_distribution<double> angle(0.0, 2.0 * 3.14159265358979323846),
        radius(0.5, 1.0), height(-0.6, 0.6);
    for (int i = 0; i < 19; ++i) {
      const double a = angle(random), r = radius(random);
      const Eigen::Vector3d at(r * std::cos(a), r * std::sin(a), height(random));
      if (i < 5) {
        OrientedBox box;
        box.world_T_box.translation() = at;
        box.half_extents = Eigen::Vector3d(0.05, 0.08, 0.1);
        fx->world.addBox("box" + std::to_string(i), box);
      } else if (i < 9) {
        Cylinder c;
        c.world_T_cylinder.translation() = at;
        c.radius = 0.04;
        c.length = 0.3;
        fx->world.addCylinder("post" + std::to_string(i), c);
      } else if (i < 14) {
        fx->world.addMesh("block" + std::to_string(i),
                          makeBox(at, at + Eigen::Vector3d(0.05, 0.05, 0.1)));
      } else {
        fx->world.addMesh("ball" + std::to_string(i), makeIcosphere(at, 0.04, 3));
      }
    }
    const DhChain& chain = fx->robot.arm().chain();
    for (int k = 0; k < 1024; ++k) {
      PumaJoints q;
      for (int i = 0; i < 6; ++i) {
        const DhJoint& j = chain.joint(static_cast<std::size_t>(i));
        q[i] = std::uniform_real_distribution<double>(j.q_min, j.q_max)(random);
      }
      fx->configurations.push_back(q);
    }
    fx->hand = fx->robot.hand().openConfiguration();
    RobotCollisionChecker checker(fx->robot, fx->world);
    for (const PumaJoints& q : fx->configurations)
      if (!checker.check(q, fx->hand, {})) fx->free_configurations.push_back(q);
    return fx;
  }();
  return *f;
}

void BM_FkAndFullCollisionCheck(benchmark::State& state) {
  Fixture& f = fixture();
  RobotCollisionChecker checker(f.robot, f.world);
  std::size_t k = 0, collisions = 0;
  for (auto _ : state) {
    auto result = checker.check(f.configurations[k++ & 1023], f.hand, {});
    collisions += result.has_value();
    benchmark::DoNotOptimize(result);
  }
  state.counters["colliding_fraction"] =
      static_cast<double>(collisions) / static_cast<double>(state.iterations());
  state.counters["world_bodies"] = static_cast<double>(f.world.size());
}
BENCHMARK(BM_FkAndFullCollisionCheck)->Unit(benchmark::kMicrosecond);

// Only collision-free configurations: no early exit, the worst case of a motion's checks.
void BM_FkAndFullCollisionCheckFree(benchmark::State& state) {
  Fixture& f = fixture();
  RobotCollisionChecker checker(f.robot, f.world);
  std::size_t k = 0;
  for (auto _ : state) {
    auto result =
        checker.check(f.free_configurations[k++ % f.free_configurations.size()], f.hand, {});
    benchmark::DoNotOptimize(result);
  }
  state.counters["configurations"] = static_cast<double>(f.free_configurations.size());
}
BENCHMARK(BM_FkAndFullCollisionCheckFree)->Unit(benchmark::kMicrosecond);

// Baseline in the same run: FK, then FCL for every (robot body, world body) pair.
void BM_FkAndEveryPairNarrowPhase(benchmark::State& state) {
  Fixture& f = fixture();
  std::vector<RobotBody> bodies;
  std::size_t k = 0;
  for (auto _ : state) {
    f.robot.bodies(f.configurations[k++ & 1023], f.hand, bodies);
    int hits = 0;
    for (const RobotBody& b : bodies)
      for (std::size_t w = 0; w < f.world.size(); ++w) hits += f.world.overlaps(b.shape, w);
    benchmark::DoNotOptimize(hits);
  }
}
BENCHMARK(BM_FkAndEveryPairNarrowPhase)->Unit(benchmark::kMicrosecond);

}  // namespace
