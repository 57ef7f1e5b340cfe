#include "control/graspin_expansion.hpp"

#include "control/goin_expansion.hpp"
#include "control/lexer.hpp"

#include "grasping/scene_grasp_planning.hpp"
#include "modeling/robots/finger_ik.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace srps::control {
namespace {

// The hand posture that puts each fingertip `offset` out from its seat along the seat's approach
// (negative: inside the surface), with the palm at world_T_palm; nullopt when a finger cannot.
std::optional<modeling::HandConfiguration> fingertipsOffset(const modeling::HandModel& hand,
                                                            const grasping::PlannedGrasp& grasp, double offset) {
  const Eigen::Isometry3d palm_T_world = grasp.hand.world_T_palm.inverse();
  modeling::FingerIkOptions ik;
  ik.classify_failures = false;
  modeling::HandConfiguration posture;
  for (std::size_t k = 0; k < hand.fingerCount() && k < grasp.seats.size(); ++k) {
    const grasping::FingertipSeat& seat = grasp.seats[k];
    const Eigen::Vector3d tip = palm_T_world * (seat.centre - offset * seat.approach);
    const modeling::FingerIkResult solved = modeling::solveFingerIk(hand, k, tip, palm_T_world.linear() * seat.approach, ik);
    if (solved.status != modeling::FingerIkStatus::reached) return std::nullopt;
    posture.fingers.push_back(solved.q);
  }
  return posture;
}

// The first offset of `offsets` the fingers reach.
std::optional<modeling::HandConfiguration> firstReached(const modeling::HandModel& hand, const grasping::PlannedGrasp& grasp,
                                                        std::initializer_list<double> offsets) {
  for (double offset : offsets)
    if (auto posture = fingertipsOffset(hand, grasp, offset)) return posture;
  return std::nullopt;
}

// A hand posture as the SRPS text holds it (degrees, Quantity::fromSi), and the radians it runs as.
HandPosture handPosture(const modeling::HandConfiguration& configuration, modeling::HandConfiguration& as_written) {
  HandPosture posture;
  as_written = configuration;
  for (std::size_t f = 0; f < configuration.fingers.size() && f < 3; ++f)
    for (int k = 0; k < 4; ++k) {
      Arg<Angle>& q = posture.q[4 * f + static_cast<std::size_t>(k)];
      q.value = Angle::fromSi(configuration.fingers[f][k]);
      as_written.fingers[f][k] = q.value.si();
    }
  return posture;
}

modeling::PumaJoints asWritten(const modeling::PumaJoints& q) { return JointPosition::fromRadians(q).radians(); }

Statement gosJ(const modeling::PumaJoints& q) {
  GosCommand gos;
  gos.target.value = JointPosition::fromRadians(q);
  return gos;
}

Statement graspH(const HandPosture& posture, std::optional<double> force) {
  GraspCommand grasp;
  grasp.posture.value = posture;
  if (force) {
    grasp.force = Arg<double>{*force, 0};
    for (const char* tip : {"F1.3", "F2.3", "F3.3"}) grasp.touch.push_back(Arg<std::string>{tip, 0});
  }
  return grasp;
}

enum class Stage { passed, pre_grasp, no_path, approach, closing, not_held, orientation, lift };

struct Attempt {
  Stage stage = Stage::passed;
  std::vector<Statement> statements;
};

class GraspTrial {
 public:
  GraspTrial(Simulator& simulator, std::size_t object, const GraspinOptions& options, double force)
      : sim_(simulator), object_(object), options_(options), force_(force) {}

  // Runs one grasp from the simulator's state; the caller restores it.
  Attempt run(const modeling::PumaJoints& q_pre, const modeling::PumaJoints& q_grasp, const modeling::HandConfiguration& preshape,
              const modeling::HandConfiguration& closing, std::uint64_t seed) {
    Attempt attempt;
    const auto fail = [&](Stage stage) {
      attempt.stage = stage;
      attempt.statements.clear();
      return attempt;
    };
    // A proven path to the pre-grasp configuration, run.
    PathPlanningOptions path = options_.path;
    path.seed = seed;
    const PathPlanResult planned = planArmPath(sim_.armWorld(), sim_.arm(), {q_pre}, path);
    if (planned.status != PathStatus::found) return fail(Stage::no_path);
    std::vector<modeling::PumaJoints> written;
    std::vector<Statement> go = goLines(planned.waypoints, SourceLocation{}, &written);
    written.front() = sim_.arm();
    if (!certifyArmMotion(sim_.armWorld(), written, path.certificate).proven()) return fail(Stage::no_path);
    for (std::size_t i = 1; i < written.size(); ++i)
      if (sim_.moveJoints(written[i])) return fail(Stage::no_path);
    attempt.statements = std::move(go);

    // The fingers preshaped clear of the object, as `GRASP H ...` runs it.
    modeling::HandConfiguration preshape_written;
    const HandPosture preshape_text = handPosture(preshape, preshape_written);
    GraspRequest open_request;
    open_request.target = preshape_written;
    open_request.max_force = sim_.options().default_force;
    open_request.allowed.fill(true);
    open_request.expect_contact = false;
    std::vector<std::string> warnings;
    if (sim_.grasp(open_request, warnings)) return fail(Stage::pre_grasp);
    attempt.statements.push_back(graspH(preshape_text, std::nullopt));

    // The straight approach, as `GOS J q_grasp` runs it, proven free.
    if (sim_.moveStraight(sim_.robot().world_T_palm(q_grasp))) return fail(Stage::approach);
    if (!certifyArmMotion(sim_.armWorld(), sim_.lastMotion(), path.certificate).proven()) return fail(Stage::approach);
    attempt.statements.push_back(gosJ(q_grasp));

    // Closing onto the contacts, fingertips only, at most FORCE.
    modeling::HandConfiguration closing_written;
    const HandPosture closing_text = handPosture(closing, closing_written);
    GraspRequest close_request;
    close_request.target = closing_written;
    close_request.max_force = force_;
    close_request.allowed.fill(false);
    for (std::size_t f = 0; f < 3; ++f) close_request.allowed[1 + 3 * f + 2] = true;
    close_request.expect_contact = true;
    if (sim_.grasp(close_request, warnings)) return fail(Stage::closing);
    if (sim_.heldObject() != object_) return fail(Stage::not_held);
    attempt.statements.push_back(graspH(closing_text, force_));

    ArmWorld carrying = sim_.armWorld();
    if (carrying.tilt) {
      const Eigen::Vector3d axis = sim_.robot().world_T_palm(sim_.arm()).linear() * carrying.tilt->palm_axis;
      if (std::acos(std::clamp(axis.dot(carrying.tilt->up), -1.0, 1.0)) > carrying.tilt->max_angle) return fail(Stage::orientation);
    }
    // The lift: straight up with the object. It starts resting on its support, so that pair is
    // left out of the proof; a pure translation upwards takes every point of it away from the
    // support plane.
    Eigen::Isometry3d lifted = sim_.robot().world_T_palm(sim_.arm());
    lifted.translation() += options_.lift * carrying.support_up;
    const modeling::Puma560& arm = sim_.robot().arm();
    const modeling::NearestIkResult ik = arm.nearestSolution(arm.flangePoseFor(lifted), sim_.arm());
    if (!ik.solution) return fail(Stage::lift);
    const modeling::PumaJoints q_lift = asWritten(ik.solution->q);
    if (sim_.moveStraight(sim_.robot().world_T_palm(q_lift))) return fail(Stage::lift);
    if (carrying.carried) carrying.carried->ignore_support = true;
    if (!certifyArmMotion(carrying, sim_.lastMotion(), path.certificate).proven()) return fail(Stage::lift);
    if (sim_.heldObject() != object_) return fail(Stage::not_held);
    attempt.statements.push_back(gosJ(q_lift));
    return attempt;
  }

 private:
  Simulator& sim_;
  std::size_t object_;
  const GraspinOptions& options_;
  double force_;
};

void count(GraspinTally& tally, Stage stage) {
  switch (stage) {
    case Stage::passed:
      break;
    case Stage::pre_grasp:
      ++tally.pre_grasp;
      break;
    case Stage::no_path:
      ++tally.no_path;
      break;
    case Stage::approach:
      ++tally.approach;
      break;
    case Stage::closing:
      ++tally.closing;
      break;
    case Stage::not_held:
      ++tally.not_held;
      break;
    case Stage::orientation:
      ++tally.orientation;
      break;
    case Stage::lift:
      ++tally.lift;
      break;
  }
}

}  // namespace

std::string GraspinTally::summary() const {
  std::string text = "of " + std::to_string(planned) + " grasps planned, ";
  const std::pair<std::size_t, const char*> parts[] = {
      {no_arm_solution, "had no arm IK solution within the joint limits"},
      {pre_grasp, "had no collision-free pre-grasp configuration or preshape"},
      {no_path, "had no proven path to the pre-grasp configuration"},
      {approach, "failed on the straight approach"},
      {closing, "failed closing the fingers"},
      {not_held, "did not hold the object"},
      {orientation, "left the object outside its orientation constraint"},
      {lift, "failed on the lift"}};
  bool first = true;
  for (const auto& [n, what] : parts) {
    if (n == 0) continue;
    text += (first ? "" : ", ") + std::to_string(n) + " " + what;
    first = false;
  }
  return text + " (a grasp counts at the last step reached with its best arm solution)";
}

Expansion expandGraspin(const GraspinCommand& command, Simulator& simulator, const GraspinOptions& options,
                        GraspinTally* tally_out) {
  Expansion expansion;
  GraspinTally tally;
  const modeling::Scene& scene = simulator.scene();
  std::optional<std::size_t> index;
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (equalsIgnoreCase(scene.objects[i].name, command.object.value)) index = i;
  if (!index) {
    expansion.error = "the scene has no object '" + command.object.value + "'";
    expansion.column = command.object.column;
    return expansion;
  }
  if (const auto held = simulator.heldObject()) {
    expansion.error = "the hand already holds '" + scene.objects[*held].name + "': OPEN it first";
    return expansion;
  }
  const modeling::SceneObject& object = scene.objects[*index];
  modeling::Mesh mesh = object.mesh;
  for (auto& v : mesh.vertices) v = simulator.objectPose(*index) * v;
  std::vector<Eigen::Isometry3d> poses;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) poses.push_back(simulator.objectPose(i));

  grasping::GraspPlanningOptions planning;
  planning.mu = command.mu ? command.mu->value : object.mu;
  planning.count = options.grasps;
  planning.seed = options.seed;
  grasping::GraspSurroundings surroundings;
  surroundings.scene = &scene;
  surroundings.object = *index;
  surroundings.object_poses = &poses;
  const modeling::HandModel& hand = simulator.robot().hand();
  const grasping::MeshGraspPlan plan =
      grasping::planGraspsOnWorldMesh(std::move(mesh), "object '" + object.name + "'", hand, planning, surroundings);
  if (plan.plan.grasps.empty()) {
    expansion.error = "the grasp planner found no grasp of '" + object.name + "': " + plan.no_grasps_reason;
    expansion.column = command.object.column;
    return expansion;
  }

  const double force = command.force ? command.force->value : options.default_force;
  const modeling::Puma560& arm = simulator.robot().arm();
  const Simulator::Snapshot start = simulator.snapshot();
  GraspTrial trial(simulator, *index, options, force);
  std::uint64_t attempt_seed = options.seed;
  for (const grasping::PlannedGrasp& grasp : plan.plan.grasps) {
    ++tally.planned;
    const auto preshape = firstReached(hand, grasp, {options.preshape_clearance, 0.5 * options.preshape_clearance});
    const modeling::HandConfiguration closing =
        firstReached(hand, grasp, {-options.press_depth, -0.5 * options.press_depth}).value_or(grasp.hand.configuration);
    const std::vector<modeling::PumaJoints> arm_solutions = palmPoseConfigurations(arm, grasp.hand.world_T_palm, simulator.arm());
    if (arm_solutions.empty()) {
      ++tally.no_arm_solution;
      continue;
    }
    if (!preshape) {
      ++tally.pre_grasp;
      continue;
    }
    Stage furthest = Stage::pre_grasp;
    for (const modeling::PumaJoints& solution : arm_solutions) {
      const modeling::PumaJoints q_grasp = asWritten(solution);
      const Eigen::Isometry3d pre_pose = grasp.hand.world_T_palm * Eigen::Translation3d(0.0, 0.0, -options.standoff);
      const modeling::NearestIkResult pre = arm.nearestSolution(arm.flangePoseFor(pre_pose), q_grasp);
      if (!pre.solution || pre.solution->configuration != arm.nearestSolution(arm.flangePoseFor(grasp.hand.world_T_palm), q_grasp).solution->configuration)
        continue;
      const modeling::PumaJoints q_pre = asWritten(pre.solution->q);
      ArmWorld preshaped = simulator.armWorld();
      preshaped.hand = *preshape;
      if (armCollision(preshaped, q_pre) || armCollision(preshaped, q_grasp)) continue;
      const Attempt attempt = trial.run(q_pre, q_grasp, *preshape, closing, attempt_seed++);
      simulator.restore(start);
      if (attempt.stage == Stage::passed) {
        expansion.statements = attempt.statements;
        if (tally_out) *tally_out = tally;
        return expansion;
      }
      if (static_cast<int>(attempt.stage) > static_cast<int>(furthest)) furthest = attempt.stage;
    }
    count(tally, furthest);
  }
  if (tally_out) *tally_out = tally;
  expansion.error = "no grasp of '" + object.name + "' passed every step: " + tally.summary();
  return expansion;
}

}  // namespace srps::control
