// Arm path planning: srps::control::planArmPath (the straight motion when it is proven free, else
// seeded RRTConnect with motions checked every 200 mm of robot motion, PathSimplifier, every
// segment proven free, proven-motion replanning when a proof fails) against a baseline run in the
// same process on the same queries: plain OMPL RRTConnect in the 6-D RealVectorStateSpace of the
// PUMA 560's joint limits, the same collision checker as validity (RobotCollisionChecker::check
// with the arm world's fixed hand posture, what armCollision checks), OMPL's default
// DiscreteMotionValidator at its default resolution (0.01 of the space's maximum extent, about
// 0.14 rad of joint motion here) and OMPL's default simplifier run to convergence
// (PathSimplifier::simplifyMax, which ends in B-spline smoothing).
//
// Goals: 0 colliding paths among planArmPath's under the fine re-check below (its motions are
// proven, not sampled), success on at least 99 % of the feasible queries, median time with the
// proofs and simplification at most 2 ms, path length within 10 % of the baseline's simplified
// length.
//
// Scenes: three, each the table of tests/control/simulation_support.hpp (top at z = −0.3 m, with
// its block) and 12 obstacles, 6 boxes (edges 5–15 cm) and 6 cylinders (diameter and length
// 5–15 cm), turned at random and centred 0.35–0.85 m from the base's z axis at z −0.25 to
// 0.6 m (std::mt19937, seeded per scene). Queries: 100 in all (34, 33, 33), start and goal
// uniform within the joint limits (std::mt19937, seeded per scene), kept when both are free
// (armCollision) and the query is feasible: a long baseline run (5 s, another seed) returned a
// path that passes the fine re-check, or failing that planArmPath with another seed and 5 s
// found one (its paths are proven). Pairs with neither are dropped and counted.
//
// Per planner, over the feasible queries: success rate; median and 90th percentile wall time of
// one query (planning and simplification, for ours also the proofs: statistics.seconds), a
// failure counting the time it took to give up; the share of returned paths that collide when
// every segment is re-checked by the collision checker alone at configurations at most 0.5 mm of
// robot motion apart (RobotModel::displacementBound; test::fineCollision), and the share of
// queries answered with a path that passes it; the median joint-space length (sum of the
// segments' Euclidean lengths, rad) and, for ours, the median ratio of our length to the
// baseline's on the queries both solved (also on those alone where ours was not the straight
// motion), with how many were straight motions (statistics.direct) and how many needed the
// proven-motion replanning (statistics.fallback). Failed queries are listed with their seeds,
// joint values and the clearance of their ends. Both planners get 2 s per query; ours also keeps
// its default bound of 20,000 iterations. An end may be free yet nearer an obstacle than the
// certificate's 1 mm margin: no motion to it can then be proven, and ours fails that query.
//
// BM_PlannerChoice/<planner>: planArmPath with each of its OMPL planners on the same queries
// (success, median and 90th percentile time, median length), reported beside the default,
// RRTConnect. LazyPRMstar optimises until its time or its iterations run out, so its time is the
// budget and its success depends on the machine's speed.
//
// Google Benchmark times each case (one iteration runs every query once); the figures are its
// counters (success and colliding_pct in %, times in ms), and the same figures are printed as
// one table when the program ends: build/bin/path_planning_bench. Seeding: every query's
// baseline RRTConnect, sampler and simplifier and planArmPath's RRTConnect have their own seeds
// (the query's index + 1); BiTRRT and LazyPRMstar draw from OMPL's process-wide sequence, seeded
// once at start, so their figures repeat only with the same cases run in the same order.
#include "control/path_planner.hpp"
#include "control/simulator.hpp"
#include "modeling/world/robot_collision.hpp"
#include "tests/control/arm_motion_support.hpp"
#include "tests/control/simulation_support.hpp"

#include <benchmark/benchmark.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using srps::control::ArmWorld;
using srps::control::PathPlanner;
using srps::modeling::PumaJoints;

using Clock = std::chrono::steady_clock;

constexpr double kPi = 3.14159265358979323846;
constexpr double kPlanTime = 2.0;     // s per query, both planners
constexpr double kWitnessTime = 5.0;  // s, the long runs that decide feasibility
constexpr double kFineStep = 0.0005;  // m of robot motion between re-checked configurations
constexpr int kSceneCount = 3;
constexpr int kQueryCount = 100;
constexpr int kDrawsPerScene = 5000;  // candidate pairs at most, so that a bad scene cannot hang
constexpr std::uint_fast32_t kOmplSeed = 20261223;
constexpr std::uint64_t kWitnessSeed = 100000;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Distinct, well-mixed seeds for the generators of one run (splitmix64); OMPL refuses zero.
std::uint_fast32_t derivedSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z =
      seed * 0x9E3779B97F4A7C15ULL + stream * 0xD1B54A32D192ED03ULL + 0x2545F4914F6CDD1DULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  const auto folded = static_cast<std::uint_fast32_t>(z & 0xFFFFFFFFu);
  return folded == 0 ? 1 : folded;
}

double pathLength(const std::vector<PumaJoints>& path) {
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) length += (path[i + 1] - path[i]).norm();
  return length;
}

double median(std::vector<double> values) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// Nearest rank.
double percentile(std::vector<double> values, double p) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

std::string jointsText(const PumaJoints& q) {
  std::string text = "[";
  for (int i = 0; i < 6; ++i) {
    char value[32];
    std::snprintf(value, sizeof value, "%s%.17g", i == 0 ? "" : ", ", q[i]);
    text += value;
  }
  return text + "]";
}

// ---------------------------------------------------------------------------------------------
// The baseline: plain OMPL, with local seeds only so that each query repeats on its own.

PumaJoints jointsOf(const ob::State* state) {
  const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  PumaJoints q;
  for (int i = 0; i < 6; ++i) q[i] = values[i];
  return q;
}

void setJoints(ob::State* state, const PumaJoints& q) {
  auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  for (int i = 0; i < 6; ++i) values[i] = q[i];
}

class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class SeededRrtConnect : public og::RRTConnect {
 public:
  SeededRrtConnect(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed)
      : og::RRTConnect(si) {
    rng_.setLocalSeed(seed);
  }
};

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed)
      : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

struct BaselinePath {
  bool solved = false;
  std::vector<PumaJoints> waypoints;
  double seconds = 0.0;
};

BaselinePath planBaseline(const ArmWorld& arm, const PumaJoints& start, const PumaJoints& goal,
                          double time_limit, std::uint64_t seed) {
  const Clock::time_point began = Clock::now();
  const srps::modeling::DhChain& chain = arm.robot->arm().chain();
  auto space = std::make_shared<ob::RealVectorStateSpace>(6);
  ob::RealVectorBounds bounds(6);
  for (unsigned i = 0; i < 6; ++i) {
    bounds.setLow(i, chain.joint(i).q_min);
    bounds.setHigh(i, chain.joint(i).q_max);
  }
  space->setBounds(bounds);
  auto samplers = std::make_shared<std::uint64_t>(0);
  space->setStateSamplerAllocator([seed, samplers](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(s, derivedSeed(seed, 10 + (*samplers)++));
  });

  srps::modeling::RobotCollisionChecker checker(*arm.robot, *arm.world, arm.support, arm.support_up,
                                                arm.support_height);
  srps::modeling::CollisionQuery query;
  query.hand_may_touch = arm.hand_may_touch;
  auto si = std::make_shared<ob::SpaceInformation>(space);
  const ob::StateSpace* bounded = space.get();
  si->setStateValidityChecker([&checker, &query, &arm, bounded](const ob::State* state) {
    return bounded->satisfiesBounds(state) && !checker.check(jointsOf(state), arm.hand, query);
  });
  si->setup();  // the default DiscreteMotionValidator at the default resolution

  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start_state(space), goal_state(space);
  setJoints(start_state.get(), start);
  setJoints(goal_state.get(), goal);
  problem->setStartAndGoalStates(start_state, goal_state);
  auto planner = std::make_shared<SeededRrtConnect>(si, derivedSeed(seed, 1));
  planner->setProblemDefinition(problem);
  planner->setup();

  BaselinePath result;
  const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(time_limit));
  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    og::PathGeometric path = *problem->getSolutionPath()->as<og::PathGeometric>();
    SeededSimplifier simplifier(si, derivedSeed(seed, 2));
    simplifier.simplifyMax(path);
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
      result.waypoints.push_back(jointsOf(path.getState(i)));
    result.solved = true;
  }
  result.seconds = secondsSince(began);
  return result;
}

// ---------------------------------------------------------------------------------------------
// Scenes and queries.

srps::modeling::Scene clutteredScene(int index) {
  srps::modeling::Scene scene = srps::control::test::tableAndBlock();
  std::mt19937 random(static_cast<std::uint_fast32_t>(1000 + index));
  std::uniform_real_distribution<double> angle(-kPi, kPi), radius(0.35, 0.85), height(-0.25, 0.6),
      size(0.05, 0.15), unit(-1.0, 1.0);
  for (int k = 0; k < 12; ++k) {
    Eigen::Isometry3d world_T_shape = Eigen::Isometry3d::Identity();
    const double a = angle(random), r = radius(random);
    world_T_shape.translation() = Eigen::Vector3d(r * std::cos(a), r * std::sin(a), height(random));
    Eigen::Vector3d axis(unit(random), unit(random), unit(random));
    if (axis.norm() < 1e-6) axis = Eigen::Vector3d::UnitZ();
    world_T_shape.linear() = Eigen::AngleAxisd(angle(random), axis.normalized()).toRotationMatrix();
    srps::modeling::Obstacle obstacle;
    if (k % 2 == 0) {
      srps::modeling::OrientedBox box;
      box.world_T_box = world_T_shape;
      box.half_extents = 0.5 * Eigen::Vector3d(size(random), size(random), size(random));
      obstacle.name = "box" + std::to_string(k);
      obstacle.shape = box;
    } else {
      srps::modeling::Cylinder cylinder;
      cylinder.world_T_cylinder = world_T_shape;
      cylinder.radius = 0.5 * size(random);
      cylinder.length = size(random);
      obstacle.name = "cylinder" + std::to_string(k);
      obstacle.shape = cylinder;
    }
    scene.obstacles.push_back(obstacle);
  }
  return scene;
}

struct Query {
  int scene = 0;
  int index = 0;  // 0..99; the timed runs' seed is index + 1
  int draw = 0;   // the candidate pair's number in its scene's sequence
  PumaJoints start = PumaJoints::Zero();
  PumaJoints goal = PumaJoints::Zero();
  bool baseline_witness = false;  // feasible by the long baseline run (else by our planner's)
};

struct Fixture {
  std::vector<std::unique_ptr<srps::control::Simulator>> simulators;
  std::vector<ArmWorld> arms;
  std::vector<Query> queries;
  int candidates = 0;  // pairs drawn
  int free_pairs = 0;  // both ends free
  std::vector<std::string> dropped;
  double seconds = 0.0;
};

Fixture& fixture() {
  static Fixture* f = [] {
    // Before any OMPL generator exists: BiTRRT and LazyPRMstar draw from this sequence.
    ompl::RNG::setSeed(kOmplSeed);
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const Clock::time_point began = Clock::now();
    auto* fx = new Fixture;
    const srps::modeling::RobotModel robot = srps::control::test::shippedRobot();
    for (int s = 0; s < kSceneCount; ++s) {
      fx->simulators.push_back(
          std::make_unique<srps::control::Simulator>(clutteredScene(s), robot));
      fx->arms.push_back(fx->simulators.back()->armWorld());
    }
    const srps::modeling::DhChain& chain = robot.arm().chain();
    for (int s = 0; s < kSceneCount; ++s) {
      const ArmWorld& arm = fx->arms[static_cast<std::size_t>(s)];
      const int quota = kQueryCount / kSceneCount + (s < kQueryCount % kSceneCount ? 1 : 0);
      std::mt19937 random(static_cast<std::uint_fast32_t>(2000 + s));
      int found = 0;
      for (int draw = 0; draw < kDrawsPerScene && found < quota; ++draw) {
        std::array<PumaJoints, 2> ends;
        for (PumaJoints& q : ends)
          for (int i = 0; i < 6; ++i) {
            const srps::modeling::DhJoint& j = chain.joint(static_cast<std::size_t>(i));
            q[i] = std::uniform_real_distribution<double>(j.q_min, j.q_max)(random);
          }
        ++fx->candidates;
        if (srps::control::armCollision(arm, ends[0]) || srps::control::armCollision(arm, ends[1]))
          continue;
        ++fx->free_pairs;
        Query query;
        query.scene = s;
        query.index = static_cast<int>(fx->queries.size());
        query.draw = draw;
        query.start = ends[0];
        query.goal = ends[1];
        const std::uint64_t witness_seed =
            kWitnessSeed + static_cast<std::uint64_t>(fx->candidates);
        const BaselinePath witness =
            planBaseline(arm, query.start, query.goal, kWitnessTime, witness_seed);
        query.baseline_witness = witness.solved && !srps::control::test::fineCollision(
                                                       arm, witness.waypoints, kFineStep);
        if (!query.baseline_witness) {
          srps::control::PathPlanningOptions options;
          options.plan_time = kWitnessTime;
          options.seed = witness_seed;
          if (srps::control::planArmPath(arm, query.start, {query.goal}, options).status !=
              srps::control::PathStatus::found) {
            fx->dropped.push_back("scene " + std::to_string(s) + " draw " + std::to_string(draw) +
                                  ": start " + jointsText(query.start) + " goal " +
                                  jointsText(query.goal));
            continue;
          }
        }
        fx->queries.push_back(query);
        ++found;
      }
    }
    fx->seconds = secondsSince(began);
    return fx;
  }();
  return *f;
}

// ---------------------------------------------------------------------------------------------
// Runs and figures.

struct Outcome {
  bool solved = false;
  double seconds = 0.0;
  std::vector<PumaJoints> waypoints;
  std::optional<std::string> collision;  // the fine re-check's verdict, when it was made
  bool direct = false;
  bool fallback = false;
  // planArmPath's own split of `seconds` (zero for the baseline).
  double planning_seconds = 0.0;
  double simplification_seconds = 0.0;
  double certification_seconds = 0.0;
};

struct Figures {
  std::string name;
  std::vector<Outcome> outcomes;
  bool rechecked = false;
  int solved = 0;
  int colliding = 0;
  int direct = 0;
  int fallback = 0;
  double median_ms = 0.0;
  double p90_ms = 0.0;
  double median_length = 0.0;
  // Ours against the baseline: on every query both solved, and on those where ours was not the
  // straight motion (most straight motions are the baseline's path too, ratio 1).
  double length_ratio = std::nan("");
  double planned_length_ratio = std::nan("");
};

Figures summarise(std::string name, std::vector<Outcome> outcomes, bool rechecked) {
  Figures f;
  f.name = std::move(name);
  f.rechecked = rechecked;
  std::vector<double> ms, lengths;
  for (const Outcome& o : outcomes) {
    ms.push_back(1e3 * o.seconds);
    if (!o.solved) continue;
    ++f.solved;
    f.colliding += o.collision.has_value();
    f.direct += o.direct;
    f.fallback += o.fallback;
    lengths.push_back(pathLength(o.waypoints));
  }
  f.median_ms = median(ms);
  f.p90_ms = percentile(ms, 0.9);
  f.median_length = median(lengths);
  f.outcomes = std::move(outcomes);
  return f;
}

void compareLengths(Figures& ours, const Figures& baseline) {
  std::vector<double> all, planned;
  for (std::size_t k = 0; k < ours.outcomes.size() && k < baseline.outcomes.size(); ++k) {
    const Outcome &a = ours.outcomes[k], &b = baseline.outcomes[k];
    if (!a.solved || !b.solved) continue;
    const double ratio = pathLength(a.waypoints) / pathLength(b.waypoints);
    all.push_back(ratio);
    if (!a.direct) planned.push_back(ratio);
  }
  ours.length_ratio = median(all);
  ours.planned_length_ratio = median(planned);
}

double percentOf(int part, std::size_t whole) {
  return whole == 0 ? std::nan("") : 100.0 * part / static_cast<double>(whole);
}

// The least clearance of a configuration (m), for the failures' lines: below the certificate's
// margin, no motion to or from it can be proven free.
double clearanceAt(const ArmWorld& arm, const PumaJoints& q) {
  return srps::control::certifyArmMotion(arm, {q}).least_clearance;
}

std::string queryText(const Query& q) {
  const ArmWorld& arm = fixture().arms[static_cast<std::size_t>(q.scene)];
  char text[200];
  std::snprintf(text, sizeof text,
                "query %d (scene %d, draw %d, seed %d; feasible by %s; clearance at least %.2f mm "
                "at the start, %.2f mm at the goal)",
                q.index, q.scene, q.draw, q.index + 1,
                q.baseline_witness ? "the long baseline run" : "our long run",
                1e3 * clearanceAt(arm, q.start), 1e3 * clearanceAt(arm, q.goal));
  return text;
}

// The figures of every case that ran, printed as one table when the program ends.
class Report {
 public:
  ~Report() {
    if (rows_.empty()) return;
    const Fixture& f = fixture();
    std::printf(
        "\nArm path planning: %zu feasible queries over %d scenes (table, block and 12 "
        "obstacles each), %.0f s per query\n",
        f.queries.size(), kSceneCount, kPlanTime);
    std::size_t by_baseline = 0;
    for (const Query& q : f.queries) by_baseline += q.baseline_witness;
    std::printf(
        "queries: %d pairs drawn, %d with both ends free, %zu dropped as not shown "
        "feasible; feasible by the long baseline run %zu, by our long run %zu (%.1f s to "
        "build)\n\n",
        f.candidates, f.free_pairs, f.dropped.size(), by_baseline, f.queries.size() - by_baseline,
        f.seconds);
    std::printf("%-26s %8s %8s %9s %8s %9s %8s %7s %9s %6s %8s\n", "planner", "success", "free",
                "median ms", "p90 ms", "colliding", "median L", "L ratio", "L ratio*", "direct",
                "fallback");
    for (const std::string& key : order_) {
      const auto it = rows_.find(key);
      if (it == rows_.end()) continue;
      const Figures& r = it->second;
      const std::size_t n = r.outcomes.size();
      char free[32] = "-", colliding[32] = "-", ratio[32] = "-", planned_ratio[32] = "-",
           direct[32] = "-", fallback[32] = "-";
      if (r.rechecked) {
        std::snprintf(free, sizeof free, "%.1f %%", percentOf(r.solved - r.colliding, n));
        std::snprintf(colliding, sizeof colliding, "%.1f %%",
                      percentOf(r.colliding, static_cast<std::size_t>(r.solved)));
      }
      if (!std::isnan(r.length_ratio)) std::snprintf(ratio, sizeof ratio, "%.3f", r.length_ratio);
      if (!std::isnan(r.planned_length_ratio))
        std::snprintf(planned_ratio, sizeof planned_ratio, "%.3f", r.planned_length_ratio);
      if (key != "baseline") {
        std::snprintf(direct, sizeof direct, "%d", r.direct);
        std::snprintf(fallback, sizeof fallback, "%d", r.fallback);
      }
      std::printf("%-26s %6.1f %% %8s %9.1f %8.1f %9s %8.3f %7s %9s %6s %8s\n", r.name.c_str(),
                  percentOf(r.solved, n), free, r.median_ms, r.p90_ms, colliding, r.median_length,
                  ratio, planned_ratio, direct, fallback);
    }
    std::printf(
        "\nsuccess: a path returned, over the feasible queries; free: a path returned "
        "that passes the re-check; times over all\nqueries (a failure counts until it gave "
        "up); colliding: share of the returned paths hit at 0.5 mm steps; L: joint-space\n"
        "length (rad); L ratio: ours / baseline, median over the queries both solved "
        "(L ratio*: those where ours was not the\nstraight motion)\n\n");
    for (const std::string& key : order_) {
      const auto it = rows_.find(key);
      if (it == rows_.end()) continue;
      const Figures& r = it->second;
      std::size_t slowest = 0;
      std::string colliding, fallback;
      for (std::size_t k = 0; k < r.outcomes.size(); ++k) {
        const Outcome& o = r.outcomes[k];
        const Query& q = f.queries[k];
        if (o.seconds > r.outcomes[slowest].seconds) slowest = k;
        if (o.collision) colliding += (colliding.empty() ? "" : ", ") + std::to_string(q.index);
        if (o.fallback) fallback += (fallback.empty() ? "" : ", ") + std::to_string(q.index);
        if (!o.solved)
          std::printf("%s: no path for %s in %.2f s: start %s goal %s\n", r.name.c_str(),
                      queryText(q).c_str(), o.seconds, jointsText(q.start).c_str(),
                      jointsText(q.goal).c_str());
      }
      if (!colliding.empty())
        std::printf("%s: returned paths that collide, queries %s\n", r.name.c_str(),
                    colliding.c_str());
      if (!fallback.empty())
        std::printf("%s: planned again with proven motions, queries %s\n", r.name.c_str(),
                    fallback.c_str());
      double planning = 0.0, simplification = 0.0, certification = 0.0;
      for (const Outcome& o : r.outcomes) {
        planning += o.planning_seconds;
        simplification += o.simplification_seconds;
        certification += o.certification_seconds;
      }
      if (planning + simplification + certification > 0.0 && !r.outcomes.empty()) {
        const double n = static_cast<double>(r.outcomes.size());
        std::printf("%s: mean ms per query: OMPL planning %.2f, simplification %.2f, proofs %.2f\n",
                    r.name.c_str(), 1e3 * planning / n, 1e3 * simplification / n,
                    1e3 * certification / n);
      }
      if (!r.outcomes.empty())
        std::printf("%s: slowest %s, %.2f s, %s\n", r.name.c_str(),
                    queryText(f.queries[slowest]).c_str(), r.outcomes[slowest].seconds,
                    r.outcomes[slowest].solved ? "solved" : "not solved");
    }
    for (const std::string& d : f.dropped)
      std::printf("dropped, not shown feasible: %s\n", d.c_str());
    std::fflush(stdout);
  }

  void add(const std::string& key, Figures figures) { rows_[key] = std::move(figures); }
  const Figures* find(const std::string& key) const {
    const auto it = rows_.find(key);
    return it == rows_.end() ? nullptr : &it->second;
  }

 private:
  std::vector<std::string> order_{"baseline", "ours", "RRTConnect", "BiTRRT", "LazyPRMstar"};
  std::map<std::string, Figures> rows_;
};

Report report;

void setCounters(benchmark::State& state, const Figures& f) {
  state.counters["success"] = percentOf(f.solved, f.outcomes.size());
  state.counters["median_ms"] = f.median_ms;
  state.counters["p90_ms"] = f.p90_ms;
  state.counters["queries"] = static_cast<double>(f.outcomes.size());
}

Outcome runOurs(const Query& q, PathPlanner planner) {
  srps::control::PathPlanningOptions options;
  options.planner = planner;
  options.plan_time = kPlanTime;
  options.seed = static_cast<std::uint64_t>(q.index) + 1;
  const srps::control::PathPlanResult result = srps::control::planArmPath(
      fixture().arms[static_cast<std::size_t>(q.scene)], q.start, {q.goal}, options);
  Outcome o;
  o.solved = result.status == srps::control::PathStatus::found;
  o.seconds = result.statistics.seconds;
  o.waypoints = result.waypoints;
  o.direct = result.statistics.direct;
  o.fallback = result.statistics.fallback;
  o.planning_seconds = result.statistics.planning_seconds;
  o.simplification_seconds = result.statistics.simplification_seconds;
  o.certification_seconds = result.statistics.certification_seconds;
  return o;
}

Outcome runBaseline(const Query& q) {
  const BaselinePath path =
      planBaseline(fixture().arms[static_cast<std::size_t>(q.scene)], q.start, q.goal, kPlanTime,
                   static_cast<std::uint64_t>(q.index) + 1);
  Outcome o;
  o.solved = path.solved;
  o.seconds = path.seconds;
  o.waypoints = path.waypoints;
  return o;
}

enum class Method { baseline, ours };

void BM_PathQueries(benchmark::State& state, Method method) {
  const Fixture& f = fixture();
  std::vector<Outcome> outcomes;
  for (auto _ : state) {
    outcomes.clear();
    for (const Query& q : f.queries)
      outcomes.push_back(method == Method::ours ? runOurs(q, PathPlanner::rrt_connect)
                                                : runBaseline(q));
    benchmark::DoNotOptimize(outcomes.data());
  }
  // The re-check is not part of the timing.
  for (std::size_t k = 0; k < outcomes.size(); ++k)
    if (outcomes[k].solved)
      outcomes[k].collision = srps::control::test::fineCollision(
          f.arms[static_cast<std::size_t>(f.queries[k].scene)], outcomes[k].waypoints, kFineStep);
  const std::string key = method == Method::ours ? "ours" : "baseline";
  Figures figures =
      summarise(method == Method::ours ? "ours (planArmPath)" : "baseline (OMPL RRTConnect)",
                std::move(outcomes), true);
  setCounters(state, figures);
  state.counters["colliding_pct"] =
      percentOf(figures.colliding, static_cast<std::size_t>(figures.solved));
  state.counters["median_length"] = figures.median_length;
  if (method == Method::ours) {
    if (const Figures* baseline = report.find("baseline")) {
      compareLengths(figures, *baseline);
      state.counters["length_ratio"] = figures.length_ratio;
      state.counters["length_ratio_planned"] = figures.planned_length_ratio;
    }
    state.counters["direct"] = figures.direct;
    state.counters["fallback"] = figures.fallback;
  }
  report.add(key, std::move(figures));
}
BENCHMARK_CAPTURE(BM_PathQueries, baseline, Method::baseline)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_PathQueries, ours, Method::ours)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_PlannerChoice(benchmark::State& state, PathPlanner planner) {
  const Fixture& f = fixture();
  std::vector<Outcome> outcomes;
  for (auto _ : state) {
    outcomes.clear();
    for (const Query& q : f.queries) outcomes.push_back(runOurs(q, planner));
    benchmark::DoNotOptimize(outcomes.data());
  }
  const std::string name = srps::control::toString(planner);
  Figures figures = summarise("planArmPath " + name, std::move(outcomes), false);
  setCounters(state, figures);
  state.counters["median_length"] = figures.median_length;
  report.add(name, std::move(figures));
}
BENCHMARK_CAPTURE(BM_PlannerChoice, RRTConnect, PathPlanner::rrt_connect)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_PlannerChoice, BiTRRT, PathPlanner::bitrrt)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_PlannerChoice, LazyPRMstar, PathPlanner::lazy_prm_star)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
