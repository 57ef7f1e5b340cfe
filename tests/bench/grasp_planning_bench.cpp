// Grasp planning speed against its goals, side by side in one process on bunny00 (scaled to 10 cm)
// and the YCB meshes of ../shared/data:
//   BM_PlanTenGrasps      time to the first 10 ranked force-closure grasps the hand can take
//                         (goal ≤ 0.3 s on one core); counters per second: `grasps` returned,
//                         `force_closure` candidates evaluated (before deduplication and
//                         placement).
//   BM_RandomTriples      the baseline: three random surface points (area-weighted), eq. (1)
//                         normals, evaluated (L1, m = 8), nothing else in the loop; counter per
//                         second: `force_closure`.
//   BM_RandomTriplesSeated the same carried as far as the star search's stars go: force-closure
//                         triples also seated and checked; `criteria` per second (fingertips 3 cm
//                         apart, contacts 4 mm from sharp edges).
//   BM_RandomTriplesCertified the baseline with the certificate in place of the evaluation:
//                         triples proved force closure with the normals as trial forces, those it
//                         cannot prove dropped; `certified` per second. About as fast as the
//                         evaluation, so the ratio is not the evaluator's cost.
//   BM_StarSearch         the planner's contact stage alone (Algorithm 2, §4): a start on a face
//                         picked by area, a random roll, the annealed star with the planner's
//                         options, its seated contacts proved force closure by the certificate
//                         with the pushes towards C, or else evaluated (L1, m = 8); counters per
//                         second: `starts`, `candidates`, `certified` and `force_closure` (stars
//                         whose seated contacts close; they meet criteria a, c and the span by
//                         construction), against BM_RandomTriples' `force_closure` and
//                         BM_RandomTriplesSeated's `criteria`.
//   BM_StarFamilies       the same, and for every force-closure star its family (starFamily:
//                         stars turned and shifted a step or more from it, and the choices of its
//                         contact regions, each a grasp of its own), its members proved or
//                         evaluated the same way and counted in `force_closure`; `members` per
//                         second; recentre:0|1 without and with the family's recentring (the
//                         default). The planner refines over the moved stars and, of the regions'
//                         choices, over the single moves and their best combination only.
//   BM_PairedRate         the ratio of families (the default options) against the baseline;
//                         each iteration gives the two 20 ms of CPU time in turn, so that the
//                         host's drift over the run falls on both alike; counters:
//                         `baseline_fc_per_s`, `families_fc_per_s` and their `ratio`; regions:0
//                         the moved stars alone, regions:1 with the contact regions' choices.
//   BM_PrepareObject      the per-object set-up `srps plan` does before planning (surface BVH and
//                         normals, collision BVH), not part of the planner's time.
// Run by hand (the host's speed drifts: compare within one run of interleaved repetitions):
//   <build>/bin/grasping_bench --benchmark_filter='Plan|Random|Star|Prepare'
//   --benchmark_min_time=0.5
//       --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
//       --benchmark_report_aggregates_only=true
#include "grasping/evaluation/force_closure_certificate.hpp"
#include "grasping/evaluation/grasp_evaluator.hpp"
#include "grasping/planning/fingertip_seat.hpp"
#include "grasping/planning/grasp_planner.hpp"
#include "grasping/planning/star_family.hpp"
#include "grasping/planning/star_search.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "modeling/geometry/sharp_edges.hpp"
#include "modeling/geometry/vertex_normals.hpp"
#include "tests/grasping/planning_scene.hpp"
#include "tests/support/test_data.hpp"

#include <benchmark/benchmark.h>

#include <time.h>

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
    for (const char* name :
         {"YcbBanana", "YcbCrackerBox", "YcbMustardBottle", "YcbPowerDrill", "YcbTomatoSoupCan"}) {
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
  options.refine_over_family = state.range(0) != 0;
  std::uint64_t seed = 1;
  std::size_t grasps = 0, force_closure = 0;
  double corners = 0.0, stars = 0.0, evaluation = 0.0, placement = 0.0, total = 0.0, epsilon = 0.0,
         refinement = 0.0, regions = 0.0;
  std::size_t refined = 0;
  for (auto _ : state) {
    options.seed = seed++;
    const GraspPlan plan = scene.plan(options);
    grasps += plan.grasps.size();
    force_closure += plan.statistics.force_closure;
    corners += plan.statistics.corner_seconds;
    stars += plan.statistics.star_seconds;
    evaluation += plan.statistics.evaluation_seconds;
    placement += plan.statistics.placement_seconds;
    total += plan.statistics.seconds;
    refinement += plan.statistics.refinement_seconds;
    regions += plan.statistics.region_seconds;
    refined += plan.statistics.refined;
    for (const PlannedGrasp& g : plan.grasps) epsilon += g.quality.epsilon;
    benchmark::DoNotOptimize(plan);
  }
  state.counters["grasps"] =
      benchmark::Counter(static_cast<double>(grasps), benchmark::Counter::kIsRate);
  // Where a plan's time goes, as shares of it.
  if (total > 0.0) {
    state.counters["corner_share"] = corners / total;
    state.counters["star_share"] = stars / total;
    state.counters["evaluation_share"] = evaluation / total;
    state.counters["placement_share"] = placement / total;
    state.counters["refinement_share"] = refinement / total;
    state.counters["region_share"] = regions / total;
  }
  if (grasps > 0) state.counters["mean_epsilon"] = epsilon / static_cast<double>(grasps);
  state.counters["refined"] =
      benchmark::Counter(static_cast<double>(refined), benchmark::Counter::kAvgIterations);
  state.counters["force_closure"] =
      benchmark::Counter(static_cast<double>(force_closure), benchmark::Counter::kIsRate);
}

// Three random surface points, area-weighted, with their eq. (1) normals.
class RandomTriples {
 public:
  explicit RandomTriples(const PlanningScene& scene) : scene_(scene), mesh_(scene.surface->mesh()) {
    std::vector<double> areas;
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t)
      areas.push_back(mesh_.areaNormal(t).norm());
    face_ = std::discrete_distribution<int>(areas.begin(), areas.end());
  }

  Grasp next() {
    Grasp grasp;
    grasp.centre_of_mass = scene_.centre_of_gravity;
    for (int k = 0; k < 3; ++k) {
      const auto t = static_cast<std::size_t>(face_(random_));
      double a = unit_(random_), b = unit_(random_);
      if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;
      const Eigen::Vector3d weights(1.0 - a - b, a, b);
      const Eigen::Vector3d p = weights[0] * mesh_.corner(t, 0) + weights[1] * mesh_.corner(t, 1) +
                                weights[2] * mesh_.corner(t, 2);
      const Eigen::Vector3d s = modeling::interpolatedNormal(mesh_, scene_.surface->cornerNormals(),
                                                             static_cast<int>(t), weights);
      grasp.contacts.push_back({p, -s, 0.5});
    }
    return grasp;
  }

 private:
  const PlanningScene& scene_;
  const modeling::Mesh& mesh_;
  std::discrete_distribution<int> face_;
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
  std::mt19937_64 random_{1};
};

EvaluationOptions rankingEvaluation() {
  return grasping::rankingEvaluation(GraspPlanningOptions{}.friction_edges);
}

// The baseline as it stands: sample, evaluate, nothing else in the loop.
class BaselineSampler {
 public:
  explicit BaselineSampler(const PlanningScene& scene) : triples_(scene) {}

  // One triple; whether it closes.
  bool next() {
    const GraspQuality quality = evaluateGrasp(triples_.next(), evaluation_);
    benchmark::DoNotOptimize(quality);
    return quality.force_closure;
  }

 private:
  RandomTriples triples_;
  EvaluationOptions evaluation_ = rankingEvaluation();
};

void randomTriples(benchmark::State& state, const BenchMesh& entry) {
  BaselineSampler baseline(sceneOf(entry));
  std::size_t force_closure = 0;
  for (auto _ : state) force_closure += baseline.next();
  state.counters["force_closure"] =
      benchmark::Counter(static_cast<double>(force_closure), benchmark::Counter::kIsRate);
}

// The baseline carried as far as the star search's stars go: the force-closure triples also
// seated and checked against the criteria (not given to the hand: the stars are not either).
void randomTriplesSeated(benchmark::State& state, const BenchMesh& entry) {
  const PlanningScene& scene = sceneOf(entry);
  const modeling::Mesh& mesh = scene.surface->mesh();
  RandomTriples triples(scene);
  const EvaluationOptions evaluation = rankingEvaluation();
  SeatOptions seat_options;
  seat_options.tip_radius = scene.hand.tipRadius();
  const StarSearchOptions criteria;
  const modeling::SharpEdges sharp_edges(mesh, modeling::analyzeTopology(mesh),
                                         modeling::ContactSurface::kDefaultCreaseAngle,
                                         criteria.min_edge_distance);
  std::size_t force_closure = 0, meeting_criteria = 0;
  for (auto _ : state) {
    const Grasp grasp = triples.next();
    const GraspQuality quality = evaluateGrasp(grasp, evaluation);
    benchmark::DoNotOptimize(quality);
    if (!quality.force_closure) continue;
    ++force_closure;
    std::vector<FingertipSeat> seats;
    for (const Contact& contact : grasp.contacts)
      if (auto seat = seatOnContact(*scene.surface, contact, seat_options))
        seats.push_back(std::move(*seat));
    if (seats.size() != 3) continue;
    bool meets = true;
    for (std::size_t i = 0; i < 3; ++i) {
      meets = meets &&
              (seats[i].centre - seats[(i + 1) % 3].centre).norm() >= criteria.min_tip_separation;
      meets = meets && sharp_edges.distanceToNearest(seats[i].contacts.front().position,
                                                     criteria.min_edge_distance) >=
                           criteria.min_edge_distance;
    }
    meeting_criteria += meets;
  }
  state.counters["force_closure"] =
      benchmark::Counter(static_cast<double>(force_closure), benchmark::Counter::kIsRate);
  state.counters["criteria"] =
      benchmark::Counter(static_cast<double>(meeting_criteria), benchmark::Counter::kIsRate);
}

// The baseline with the certificate in place of the evaluation: random triples proved force
// closure with the normals as trial forces; those it cannot prove are dropped.
void randomTriplesCertified(benchmark::State& state, const BenchMesh& entry) {
  RandomTriples triples(sceneOf(entry));
  const int m = GraspPlanningOptions{}.friction_edges;
  std::size_t certified = 0;
  for (auto _ : state) {
    const Grasp grasp = triples.next();
    std::vector<Eigen::Vector3d> normals;
    for (const Contact& c : grasp.contacts) normals.push_back(c.normal);
    const auto certificate = certifyForceClosure(grasp.contacts, normals, m);
    benchmark::DoNotOptimize(certificate);
    certified += certificate.has_value();
  }
  state.counters["certified"] =
      benchmark::Counter(static_cast<double>(certified), benchmark::Counter::kIsRate);
}

// Stars (and with `families`, their families) whose seated contacts close: proved by the star's own
// forces where the certificate can, evaluated where not.
class StarSampler {
 public:
  StarSampler(const PlanningScene& scene, bool families, bool recentre,
              int region_steps = GraspPlanningOptions{}.family.region_steps)
      : scene_(scene),
        problem_(scene.problem()),
        star_options_(starSearchOptions(problem_, planningOptions(scene))),
        sharp_edges_(sharpEdgesFor(scene.surface->mesh(),
                                   modeling::analyzeTopology(scene.surface->mesh()),
                                   star_options_)),
        search_(*scene.surface, sharp_edges_, scene.centre_of_gravity, star_options_),
        families_(families) {
    const std::vector<double> weights = starStartWeights(scene.surface->mesh(), star_options_);
    face_ = std::discrete_distribution<int>(weights.begin(), weights.end());
    family_options_.recentre = recentre;
    family_options_.region_steps = region_steps;
  }

  // One start: its star and, when it closes, its family; the force-closure grasps among them.
  std::size_t next() {
    ++starts;
    const int triangle = face_(random_);
    const auto start = search_.startAtFace(triangle, roll_(random_));
    if (!start) return 0;
    const auto found = search_.anneal(*start, random_);
    if (!found) return 0;
    ++candidates;
    if (!closes(*found)) return 0;
    std::size_t force_closure = 1;
    if (!families_) return force_closure;
    for (const StarGrasp& member : starFamily(search_, *found, family_options_)) {
      ++members;
      force_closure += closes(member);
    }
    return force_closure;
  }

  std::size_t starts = 0, candidates = 0, certified = 0, members = 0;

 private:
  static GraspPlanningOptions planningOptions(const PlanningScene& scene) {
    GraspPlanningOptions options;
    options.support_z = scene.support_z;
    return options;
  }

  bool closes(const StarGrasp& found) {
    Grasp grasp;
    grasp.centre_of_mass = scene_.centre_of_gravity;
    grasp.star_centre = found.star.centre;
    for (const FingertipSeat& seat : found.seats)
      grasp.contacts.insert(grasp.contacts.end(), seat.contacts.begin(), seat.contacts.end());
    if (certifyStarForceClosure(grasp.contacts, found.star.centre, evaluation_.edges)) {
      ++certified;
      return true;
    }
    const GraspQuality quality = evaluateGrasp(grasp, evaluation_);
    benchmark::DoNotOptimize(quality);
    return quality.force_closure;
  }

  const PlanningScene& scene_;
  GraspPlanningProblem problem_;
  StarSearchOptions star_options_;
  modeling::SharpEdges sharp_edges_;
  StarSearch search_;
  bool families_;
  StarFamilyOptions family_options_ = GraspPlanningOptions{}.family;
  EvaluationOptions evaluation_ = rankingEvaluation();
  std::discrete_distribution<int> face_;
  std::uniform_real_distribution<double> roll_{0.0, 2.0 * std::numbers::pi};
  std::mt19937_64 random_{1};
};

void starSearch(benchmark::State& state, const BenchMesh& entry, bool families) {
  StarSampler stars(sceneOf(entry), families,
                    families ? state.range(0) != 0 : GraspPlanningOptions{}.family.recentre);
  std::size_t force_closure = 0;
  for (auto _ : state) force_closure += stars.next();
  const auto rate = [](std::size_t count) {
    return benchmark::Counter(static_cast<double>(count), benchmark::Counter::kIsRate);
  };
  state.counters["starts"] = rate(stars.starts);
  state.counters["candidates"] = rate(stars.candidates);
  state.counters["certified"] = rate(stars.certified);
  state.counters["force_closure"] = rate(force_closure);
  if (families) state.counters["members"] = rate(stars.members);
}

// The families' rate over the baseline's in the same run, measured so that the host's drift falls
// on both sides alike: each iteration gives the baseline and the families (the default options)
// one slice of CPU time each, in turn, and their rates come from their own slices.
void pairedRate(benchmark::State& state, const BenchMesh& entry) {
  BaselineSampler baseline(sceneOf(entry));
  StarSampler families(sceneOf(entry), true, GraspPlanningOptions{}.family.recentre,
                       static_cast<int>(state.range(0)));
  constexpr double kSlice = 0.02;  // s of CPU time per side and iteration
  const auto cpuSeconds = [] {
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
  };
  // Each side runs until its slice is used up, so a side's time is its whole calls.
  const auto runSlice = [&](auto& sampler, std::size_t& found, double& seconds) {
    const double begin = cpuSeconds();
    double now = begin;
    while (now - begin < kSlice) {
      found += sampler.next();
      now = cpuSeconds();
    }
    seconds += now - begin;
  };
  std::size_t baseline_found = 0, family_found = 0;
  double baseline_seconds = 0.0, family_seconds = 0.0;
  for (auto _ : state) {
    runSlice(baseline, baseline_found, baseline_seconds);
    runSlice(families, family_found, family_seconds);
  }
  const double baseline_rate = static_cast<double>(baseline_found) / baseline_seconds;
  const double family_rate = static_cast<double>(family_found) / family_seconds;
  state.counters["baseline_fc_per_s"] = baseline_rate;
  state.counters["families_fc_per_s"] = family_rate;
  state.counters["ratio"] = family_rate / baseline_rate;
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
        ->ArgName("refine")
        ->Arg(0)
        ->Arg(1)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_RandomTriples/" + entry.name).c_str(), randomTriples, entry)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_RandomTriplesSeated/" + entry.name).c_str(),
                                 randomTriplesSeated, entry)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_RandomTriplesCertified/" + entry.name).c_str(),
                                 randomTriplesCertified, entry)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_StarSearch/" + entry.name).c_str(), starSearch, entry, false)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_StarFamilies/" + entry.name).c_str(), starSearch, entry, true)
        ->ArgName("recentre")
        ->Arg(0)
        ->Arg(1)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("BM_PairedRate/" + entry.name).c_str(), pairedRate, entry)
        ->ArgName("regions")
        ->Arg(0)
        ->Arg(GraspPlanningOptions{}.family.region_steps)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_PrepareObject/" + entry.name).c_str(), prepareObject, entry)
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
}  // namespace srps::grasping
