// FCL's two narrow-phase solvers on the distance query CollisionWorld::proximity makes: a capsule
// (a phalanx, 8 mm radius, 40 mm long) 1-30 mm from a 5,120-triangle ball (radius 40 mm) and from
// a 12-triangle box. Timed side by side; each run also reports the largest difference between the
// solvers over the poses (µm). The grasp-planning tests measure each solver's error against an
// exact feature-by-feature distance (tests/grasping/planning/planning_fixture.cpp).
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/world/collision_world.hpp"

#include <benchmark/benchmark.h>
#include <fcl/fcl.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

namespace {

using srps::modeling::Mesh;

std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh(const Mesh& mesh) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> triangles;
  for (const auto& t : mesh.triangles)
    triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                           static_cast<std::size_t>(t[2]));
  model->beginModel();
  model->addSubModel(mesh.vertices, triangles);
  model->endModel();
  return model;
}

// Capsule poses around the origin, 1-30 mm from a body that reaches `reach` from it.
std::vector<Eigen::Isometry3d> capsulePoses(double reach) {
  std::mt19937 random(3);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> gap(0.001, 0.03);
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < 256; ++i) {
    const Eigen::Vector3d direction =
        Eigen::Vector3d(normal(random), normal(random), normal(random)).normalized();
    const Eigen::Vector3d axis =
        Eigen::Vector3d(normal(random), normal(random), normal(random)).normalized();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
    pose.translation() = direction * (reach + 0.008 + 0.02 + gap(random));
    poses.push_back(pose);
  }
  return poses;
}

double distance(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b,
                fcl::GJKSolverType solver) {
  fcl::DistanceRequestd request;
  request.gjk_solver_type = solver;
  if (solver == fcl::GST_LIBCCD)
    request.distance_tolerance = srps::modeling::kDistanceTolerance;  // as CollisionWorld asks
  fcl::DistanceResultd result;
  fcl::distance(&a, &b, request, result);
  return result.min_distance;
}

void run(benchmark::State& state, const Mesh& mesh, double reach, fcl::GJKSolverType solver) {
  const fcl::CollisionObjectd body(bvh(mesh));
  const auto capsule = std::make_shared<fcl::Capsuled>(0.008, 0.04);
  const std::vector<Eigen::Isometry3d> poses = capsulePoses(reach);
  double largest_difference = 0.0;
  for (const Eigen::Isometry3d& pose : poses) {
    const fcl::CollisionObjectd probe(capsule, pose);
    largest_difference = std::max(
        largest_difference,
        std::abs(distance(probe, body, fcl::GST_LIBCCD) - distance(probe, body, fcl::GST_INDEP)));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const fcl::CollisionObjectd probe(capsule, poses[i++ % poses.size()]);
    benchmark::DoNotOptimize(distance(probe, body, solver));
  }
  state.counters["solver_difference_um"] = largest_difference * 1e6;
}

const Mesh& ball() {
  static const Mesh mesh = srps::modeling::makeIcosphere(Eigen::Vector3d::Zero(), 0.04, 4);
  return mesh;
}
const Mesh& box() {
  static const Mesh mesh = srps::modeling::makeBox(Eigen::Vector3d(-0.03, -0.03, -0.03),
                                                   Eigen::Vector3d(0.03, 0.03, 0.03));
  return mesh;
}

void BM_CapsuleToBallLibccd(benchmark::State& state) { run(state, ball(), 0.04, fcl::GST_LIBCCD); }
void BM_CapsuleToBallIndep(benchmark::State& state) { run(state, ball(), 0.04, fcl::GST_INDEP); }
void BM_CapsuleToBoxLibccd(benchmark::State& state) { run(state, box(), 0.052, fcl::GST_LIBCCD); }
void BM_CapsuleToBoxIndep(benchmark::State& state) { run(state, box(), 0.052, fcl::GST_INDEP); }
BENCHMARK(BM_CapsuleToBallLibccd);
BENCHMARK(BM_CapsuleToBallIndep);
BENCHMARK(BM_CapsuleToBoxLibccd);
BENCHMARK(BM_CapsuleToBoxIndep);

}  // namespace
