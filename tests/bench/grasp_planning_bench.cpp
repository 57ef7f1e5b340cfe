// Grasp planning speed (issue goals), side by side in one process on bunny00 (scaled to 10 cm)
// and the YCB meshes of ../shared/data:
//   BM_PlanTenGrasps      time to the first 10 ranked force-closure grasps the hand can take
//                         (goal ≤ 0.3 s on one core); counters per second: `grasps` returned,
//                         `force_closure` candidates evaluated (before deduplication and placement).
//   BM_RandomTriples      the baseline: three random surface points (area-weighted), eq. (1)
//                         normals, evaluated (L1, m = 8); counters per second: `force_closure`,
//                         `criteria` (also seated fingertips 3 cm apart, contacts 4 mm from sharp
//                         edges, as the planner's candidates are) and `hand_placed` (also taken by
//                         the hand, as the planner's grasps are).
//   BM_StarSearch         the planner's contact stage alone (Algorithm 2, §4): a start on a face
//                         picked by area, a random roll, the annealed star with the planner's
//                         options, its seated contacts evaluated (L1, m = 8); counters per second:
//                         `starts` and `force_closure` (stars whose seated contacts close; they
//                         meet criteria a, c and the span by construction), against
//                         BM_RandomTriples' `force_closure` and `criteria`.
//   BM_PrepareObject      the per-object set-up `srps plan` does before planning (surface BVH and
//                         normals, collision BVH), not part of the planner's time.
// Run by hand:
//   <build>/bin/grasping_bench --benchmark_filter='Plan|Random|Star|Prepare' --benchmark_min_time=2
#include "grasping/fingertip_seat.hpp"
#include "grasping/grasp_evaluator.hpp"
#include "grasping/grasp_planner.hpp"
#include "grasping/palm_placement.hpp"
#include "grasping/star_search.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "modeling/geometry/sharp_edges.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/vertex_normals.hpp"
#include "tests/grasping/planning_scene.hpp"
#include "tests/support/test_data.hpp"

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <string>

namespace srps::grasping {
namespace {

using test::PlanningScene;

struct BenchMesh {
  std::string name;
  modeling::Mesh mesh;
};

std::vector<BenchMesh> benchMeshes() {
  std::vector<BenchMesh> meshes;
  if (const auto bunny = srps::test::cgalMesh("bunny00.off"))
    meshes.push_back({"bunny00", test::scaledTo(modeling::loadMesh(*bunny), 0.1)});
  if (const auto data = srps::test::sharedDataDir())
    for (const char* name : {"YcbBanana", "YcbCrackerBox", "YcbMustardBottle", "YcbPowerDrill", "YcbTomatoSoupCan"}) {
      const auto path = *data / "ycb_meshes" / (std::string(name) + ".obj");
      if (std::filesystem::exists(path)) meshes.push_back({name, modeling::loadMesh(path)});
    }
  return meshes;
}

const PlanningScene& sceneOf(const BenchMesh& entry) {
  static std::map<std::string, std::unique_ptr<PlanningScene>> scenes;
  auto& scene = scenes[entry.name];
  if (!scene) scene = std::make_unique<PlanningScene>(entry.mesh);
  return *scene;
}

void planTenGrasps(benchmark::State& state, const BenchMesh& entry) {
  const PlanningScene& scene = sceneOf(entry);
  GraspPlanningOptions options;
  options.count = 10;
  std::uint64_t seed = 1;
  std::size_t grasps = 0, force_closure = 0;
  for (auto _ : state) {
    options.seed = seed++;
    const GraspPlan plan = scene.plan(options);
    grasps += plan.grasps.size();
    force_closure += plan.statistics.force_closure;
    benchmark::DoNotOptimize(plan);
  }
  state.counters["grasps"] = benchmark::Counter(static_cast<double>(grasps), benchmark::Counter::kIsRate);
  state.counters["force_closure"] = benchmark::Counter(static_cast<double>(force_closure), benchmark::Counter::kIsRate);
}

void randomTriples(benchmark::State& state, const BenchMesh& entry) {
  const PlanningScene& scene = sceneOf(entry);
  const modeling::Mesh& mesh = scene.surface->mesh();
  std::vector<double> areas;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) areas.push_back(mesh.areaNormal(t).norm());
  std::discrete_distribution<int> face(areas.begin(), areas.end());
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::mt19937_64 random(1);
  EvaluationOptions evaluation;
  evaluation.hull_measures = false;
  SeatOptions seat_options;
  seat_options.tip_radius = scene.hand.tipRadius();
  const StarSearchOptions criteria;
  const modeling::SharpEdges sharp_edges(mesh, modeling::analyzeTopology(mesh), modeling::ContactSurface::kDefaultCreaseAngle,
                                         criteria.min_edge_distance);
  std::size_t force_closure = 0, meeting_criteria = 0, placed = 0;
  for (auto _ : state) {
    Grasp grasp;
    grasp.centre_of_mass = scene.centre_of_gravity;
    for (int k = 0; k < 3; ++k) {
      const int t = face(random);
      double a = unit(random), b = unit(random);
      if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;
      const Eigen::Vector3d weights(1.0 - a - b, a, b);
      const Eigen::Vector3d p = weights[0] * mesh.corner(static_cast<std::size_t>(t), 0) +
                                weights[1] * mesh.corner(static_cast<std::size_t>(t), 1) +
                                weights[2] * mesh.corner(static_cast<std::size_t>(t), 2);
      const Eigen::Vector3d s = modeling::interpolatedNormal(mesh, scene.surface->cornerNormals(), t, weights);
      grasp.contacts.push_back({p, -s, 0.5});
    }
    const GraspQuality quality = evaluateGrasp(grasp, evaluation);
    benchmark::DoNotOptimize(quality);
    if (!quality.force_closure) continue;
    ++force_closure;
    std::vector<FingertipSeat> seats;
    for (const Contact& contact : grasp.contacts)
      if (auto seat = seatOnContact(*scene.surface, contact, seat_options)) seats.push_back(std::move(*seat));
    if (seats.size() != 3) continue;
    bool meets = true;
    for (std::size_t i = 0; i < 3; ++i) {
      meets = meets && (seats[i].centre - seats[(i + 1) % 3].centre).norm() >= criteria.min_tip_separation;
      meets = meets && sharp_edges.distanceToNearest(seats[i].contacts.front().position, criteria.min_edge_distance) >=
                           criteria.min_edge_distance;
    }
    if (!meets) continue;
    ++meeting_criteria;
    if (placeHand(scene.hand, scene.world, scene.object_body, seats)) ++placed;
  }
  state.counters["force_closure"] = benchmark::Counter(static_cast<double>(force_closure), benchmark::Counter::kIsRate);
  state.counters["criteria"] = benchmark::Counter(static_cast<double>(meeting_criteria), benchmark::Counter::kIsRate);
  state.counters["hand_placed"] = benchmark::Counter(static_cast<double>(placed), benchmark::Counter::kIsRate);
}

void starSearch(benchmark::State& state, const BenchMesh& entry) {
  const PlanningScene& scene = sceneOf(entry);
  GraspPlanningOptions options;
  options.support_z = scene.support_z;
  const GraspPlanningProblem problem = scene.problem();
  const modeling::Mesh& mesh = scene.surface->mesh();
  const StarSearchOptions star_options = starSearchOptions(problem, options);
  const modeling::SharpEdges sharp_edges = sharpEdgesFor(mesh, modeling::analyzeTopology(mesh), star_options);
  const StarSearch search(*scene.surface, sharp_edges, scene.centre_of_gravity, star_options);
  const std::vector<double> weights = starStartWeights(mesh, star_options);
  std::discrete_distribution<int> face(weights.begin(), weights.end());
  std::uniform_real_distribution<double> roll(0.0, 2.0 * std::numbers::pi);
  std::mt19937_64 random(1);
  EvaluationOptions evaluation;
  evaluation.edges = options.friction_edges;
  evaluation.space = WrenchSpaceKind::l1;
  evaluation.hull_measures = false;
  std::size_t starts = 0, candidates = 0, force_closure = 0;
  for (auto _ : state) {
    ++starts;
    const int triangle = face(random);
    const auto start = search.startAtFace(triangle, roll(random));
    if (!start) continue;
    const auto found = search.anneal(*start, random);
    if (!found) continue;
    ++candidates;
    Grasp grasp;
    grasp.centre_of_mass = scene.centre_of_gravity;
    grasp.star_centre = found->star.centre;
    for (const FingertipSeat& seat : found->seats)
      grasp.contacts.insert(grasp.contacts.end(), seat.contacts.begin(), seat.contacts.end());
    const GraspQuality quality = evaluateGrasp(grasp, evaluation);
    benchmark::DoNotOptimize(quality);
    if (quality.force_closure) ++force_closure;
  }
  state.counters["starts"] = benchmark::Counter(static_cast<double>(starts), benchmark::Counter::kIsRate);
  state.counters["candidates"] = benchmark::Counter(static_cast<double>(candidates), benchmark::Counter::kIsRate);
  state.counters["force_closure"] = benchmark::Counter(static_cast<double>(force_closure), benchmark::Counter::kIsRate);
}

void prepareObject(benchmark::State& state, const BenchMesh& entry) {
  for (auto _ : state) {
    PlanningScene scene(entry.mesh);
    benchmark::DoNotOptimize(scene);
  }
}

const bool registered = [] {
  static const std::vector<BenchMesh> meshes = benchMeshes();
  for (const BenchMesh& entry : meshes) {
    benchmark::RegisterBenchmark(("BM_PlanTenGrasps/" + entry.name).c_str(), planTenGrasps, entry)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_RandomTriples/" + entry.name).c_str(), randomTriples, entry)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_StarSearch/" + entry.name).c_str(), starSearch, entry)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_PrepareObject/" + entry.name).c_str(), prepareObject, entry)
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
}  // namespace srps::grasping
