#include "control/graspin_expansion.hpp"

#include "control/detail/goin_expansion.hpp"
#include "control/detail/lexer.hpp"
#include "control/holding.hpp"

#include "grasping/planning/scene_grasp_planning.hpp"
#include "modeling/robots/finger_ik.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace srps::control {
namespace {

// The hand posture that puts each fingertip `offset` out from its seat along the seat's approach
// (negative: inside the surface), with the palm at world_T_palm; nullopt when a finger cannot.
std::optional<modeling::HandConfiguration> fingertipsOffset(const modeling::HandModel& hand,
                                                            const grasping::PlannedGrasp& grasp,
                                                            double offset) {
  const Eigen::Isometry3d palm_T_world = grasp.hand.world_T_palm.inverse();
  modeling::FingerIkOptions ik;
  ik.classify_failures = false;
  modeling::HandConfiguration posture;
  for (std::size_t k = 0; k < hand.fingerCount() && k < grasp.seats.size(); ++k) {
    const grasping::FingertipSeat& seat = grasp.seats[k];
    const Eigen::Vector3d tip = palm_T_world * (seat.centre - offset * seat.approach);
    const modeling::FingerIkResult solved =
        modeling::solveFingerIk(hand, k, tip, palm_T_world.linear() * seat.approach, ik);
    if (solved.status != modeling::FingerIkStatus::reached) return std::nullopt;
    posture.fingers.push_back(solved.q);
  }
  return posture;
}

// The first offset of `offsets` the fingers reach.
std::optional<modeling::HandConfiguration> firstReached(const modeling::HandModel& hand,
                                                        const grasping::PlannedGrasp& grasp,
                                                        std::initializer_list<double> offsets) {
  for (double offset : offsets)
    if (auto posture = fingertipsOffset(hand, grasp, offset)) return posture;
  return std::nullopt;
}

// Hand postures to approach a grasp in, most closed first: the fingertips backed out along their
// approach, then the grasp's joints scaled towards the open hand (the fingers straightened).
std::vector<modeling::HandConfiguration> preshapes(const modeling::HandModel& hand,
                                                   const grasping::PlannedGrasp& grasp,
                                                   double clearance) {
  std::vector<modeling::HandConfiguration> out;
  for (const double offset : {clearance, 0.5 * clearance})
    if (auto posture = fingertipsOffset(hand, grasp, offset)) out.push_back(*posture);
  const modeling::HandConfiguration open = hand.openConfiguration();
  for (const double share : {0.75, 0.5, 0.25, 0.0}) {
    modeling::HandConfiguration posture = grasp.hand.configuration;
    for (std::size_t f = 0; f < posture.fingers.size(); ++f)
      posture.fingers[f] = open.fingers[f] + share * (posture.fingers[f] - open.fingers[f]);
    out.push_back(posture);
  }
  return out;
}

// A hand posture as the SRPS text holds it (degrees, Quantity::fromSi), and the radians it runs as.
HandPosture handPosture(const modeling::HandConfiguration& configuration,
                        modeling::HandConfiguration& as_written) {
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

modeling::PumaJoints asWritten(const modeling::PumaJoints& q) {
  return JointPosition::fromRadians(q).radians();
}

Statement gosJ(const modeling::PumaJoints& q) {
  GosCommand gos;
  gos.target.value = JointPosition::fromRadians(q);
  return gos;
}

// GRASP posture, and with per-finger forces, FORCE f1 f2 f3 TOUCH F1.3 F2.3 F3.3.
Statement graspH(const HandPosture& posture, const std::optional<std::array<double, 3>>& forces) {
  GraspCommand grasp;
  grasp.posture.value = posture;
  if (forces) {
    for (const double f : *forces) grasp.force.push_back(Arg<double>{f, 0});
    for (const char* tip : {"F1.3", "F2.3", "F3.3"})
      grasp.touch.push_back(Arg<std::string>{tip, 0});
  }
  return grasp;
}

// How hard each fingertip presses (N), the largest at `force`: the fingertips stop at their
// force limits, so equal limits leave the normal forces of an asymmetric grasp (two fingers on
// one face, one on the other) unbalanced, and friction must carry the difference besides the
// weight. The ratios are chosen on a grid (steps of 0.05, then 0.01 about the best) to need the
// least friction in the holding test (checkHolding's friction ratio) at the planned contacts.
std::array<double, 3> pressingForces(const grasping::PlannedGrasp& grasp,
                                     const Eigen::Vector3d& centre_of_gravity, double mass,
                                     double mu, const Eigen::Vector3d& gravity, double force) {
  const auto ratio = [&](const std::array<double, 3>& forces) {
    std::vector<HoldingContact> contacts;
    for (std::size_t k = 0; k < 3 && k < grasp.seats.size(); ++k) {
      const grasping::FingertipSeat& seat = grasp.seats[k];
      contacts.push_back({seat.contacts.front().position, forces[k] * seat.approach, mu});
    }
    const HoldingResult held = checkHolding(contacts, centre_of_gravity, mass, gravity);
    return held.residual > 1e-6 * std::max(mass * gravity.norm(), 1e-9) ? 1e9 : held.friction_ratio;
  };
  std::array<double, 3> best{force, force, force};
  double best_ratio = ratio(best);
  const auto search = [&](const std::array<double, 3>& around, double step, int span) {
    for (std::size_t top = 0; top < 3; ++top)
      for (int a = -span; a <= span; ++a)
        for (int b = -span; b <= span; ++b) {
          std::array<double, 3> shares{around[0] / force, around[1] / force, around[2] / force};
          const std::size_t u = (top + 1) % 3, v = (top + 2) % 3;
          shares[top] = 1.0;
          shares[u] = std::clamp(shares[u] + a * step, 0.05, 1.0);
          shares[v] = std::clamp(shares[v] + b * step, 0.05, 1.0);
          const std::array<double, 3> forces{std::round(100.0 * force * shares[0]) / 100.0,
                                             std::round(100.0 * force * shares[1]) / 100.0,
                                             std::round(100.0 * force * shares[2]) / 100.0};
          const double r = ratio(forces);
          if (r < best_ratio) {
            best_ratio = r;
            best = forces;
          }
        }
  };
  search({0.525 * force, 0.525 * force, 0.525 * force}, 0.05, 10);
  search(best, 0.01, 5);
  return best;
}

enum class Stage { passed, pre_grasp, no_path, approach, closing, not_held, orientation, lift };

struct Attempt {
  Stage stage = Stage::passed;
  std::vector<Statement> statements;
};

class GraspTrial {
 public:
  GraspTrial(Simulator& simulator, std::size_t object, const GraspinOptions& options, double force,
             double mu)
      : sim_(simulator), object_(object), options_(options), force_(force), mu_(mu) {}

  // Runs one grasp from the simulator's state; the caller restores it.
  Attempt run(const grasping::PlannedGrasp& grasp, const modeling::PumaJoints& q_pre,
              const modeling::PumaJoints& q_grasp, const modeling::HandConfiguration& preshape,
              const modeling::HandConfiguration& closing, std::uint64_t seed) {
    Attempt attempt;
    const auto fail = [&](Stage stage) {
      attempt.stage = stage;
      attempt.statements.clear();
      return attempt;
    };
    // The fingers preshaped clear of the object where the arm is, as `GRASP H ...` runs it, so
    // that the arm travels with the hand in the shape it approaches in.
    modeling::HandConfiguration preshape_written;
    const Statement preshape_line = graspH(handPosture(preshape, preshape_written), std::nullopt);
    std::vector<std::string> warnings;
    if (!sim_.grasp(graspRequestFor(std::get<GraspCommand>(preshape_line), preshape_written,
                                    sim_.options().default_force),
                    warnings)
             .ok())
      return fail(Stage::pre_grasp);

    // A proven path to the pre-grasp configuration, run.
    PathPlanningOptions path = options_.path;
    path.seed = seed;
    const PathPlanResult planned = planArmPath(sim_.armWorld(), sim_.arm(), {q_pre}, path);
    if (planned.status != PathStatus::found) return fail(Stage::no_path);
    std::vector<modeling::PumaJoints> written;
    std::vector<Statement> go = goLines(planned.waypoints, SourceLocation{}, &written);
    written.front() = sim_.arm();
    if (!certifyArmMotion(sim_.armWorld(), written, path.certificate).proven())
      return fail(Stage::no_path);
    for (std::size_t i = 1; i < written.size(); ++i)
      if (!sim_.moveJoints(written[i]).ok()) return fail(Stage::no_path);
    attempt.statements.push_back(preshape_line);
    attempt.statements.insert(attempt.statements.end(), go.begin(), go.end());

    // The straight approach, as `GOS J q_grasp` runs it, proven free.
    if (!sim_.moveStraight(sim_.robot().world_T_palm(q_grasp)).ok()) return fail(Stage::approach);
    if (!certifyArmMotion(sim_.armWorld(), sim_.lastMotion(), path.certificate).proven())
      return fail(Stage::approach);
    attempt.statements.push_back(gosJ(q_grasp));

    // Closing onto the contacts, fingertips only, at most FORCE.
    modeling::HandConfiguration closing_written;
    const modeling::SceneObject& object = sim_.scene().objects[object_];
    const Statement closing_line =
        graspH(handPosture(closing, closing_written),
               pressingForces(grasp, sim_.objectPose(object_) * object.centre_of_gravity,
                              object.mass, mu_, sim_.options().gravity, force_));
    if (!sim_.grasp(graspRequestFor(std::get<GraspCommand>(closing_line), closing_written,
                                    sim_.options().default_force),
                    warnings)
             .ok())
      return fail(Stage::closing);
    if (sim_.heldObject() != object_) return fail(Stage::not_held);
    attempt.statements.push_back(closing_line);

    ArmWorld carrying = sim_.armWorld();
    if (carrying.tilt &&
        tiltFromUp(*carrying.tilt, sim_.robot().world_T_palm(sim_.arm()).linear()) >
            carrying.tilt->max_angle)
      return fail(Stage::orientation);
    // The lift: straight up with the object. It starts resting on its support, so that pair is
    // left out of the proof; a pure translation upwards takes every point of it away from the
    // support plane.
    Eigen::Isometry3d lifted = sim_.robot().world_T_palm(sim_.arm());
    lifted.translation() += options_.lift * carrying.support_up;
    const modeling::Puma560& arm = sim_.robot().arm();
    const modeling::NearestIkResult ik = arm.nearestSolution(arm.flangePoseFor(lifted), sim_.arm());
    if (!ik.solution) return fail(Stage::lift);
    const modeling::PumaJoints q_lift = asWritten(ik.solution->q);
    if (!sim_.moveStraight(sim_.robot().world_T_palm(q_lift)).ok()) return fail(Stage::lift);
    if (carrying.carried) carrying.carried->ignore_support = true;
    if (!certifyArmMotion(carrying, sim_.lastMotion(), path.certificate).proven())
      return fail(Stage::lift);
    if (sim_.heldObject() != object_) return fail(Stage::not_held);
    attempt.statements.push_back(gosJ(q_lift));
    return attempt;
  }

 private:
  Simulator& sim_;
  std::size_t object_;
  const GraspinOptions& options_;
  double force_;
  double mu_;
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

Expansion expandGraspin(const GraspinCommand& command, Simulator& simulator,
                        const GraspinOptions& options, GraspinTally* tally_out) {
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
  planning.support_exclusion = options.support_exclusion;
  const modeling::Puma560& arm = simulator.robot().arm();
  // Only palm poses the arm reaches, with a pre-grasp pose on the same arm branch (the straight
  // approach cannot change branch).
  planning.palm.arm_accepts = [&arm, &options](const Eigen::Isometry3d& world_T_palm) {
    const modeling::IkResult at = arm.inverseKinematics(arm.flangePoseFor(world_T_palm));
    for (const double standoff : options.standoffs) {
      const modeling::IkResult before = arm.inverseKinematics(
          arm.flangePoseFor(world_T_palm * Eigen::Translation3d(0.0, 0.0, -standoff)));
      for (const modeling::IkSolution& a : at.solutions)
        for (const modeling::IkSolution& b : before.solutions)
          if (a.within_limits && b.within_limits && a.configuration == b.configuration) return true;
    }
    return false;
  };
  grasping::GraspSurroundings surroundings;
  surroundings.scene = &scene;
  surroundings.object = *index;
  surroundings.object_poses = &poses;
  const modeling::HandModel& hand = simulator.robot().hand();
  const grasping::MeshGraspPlan plan = grasping::planGraspsOnWorldMesh(
      std::move(mesh), "object '" + object.name + "'", hand, planning, surroundings);
  if (plan.plan.grasps.empty()) {
    expansion.error =
        "the grasp planner found no grasp of '" + object.name + "': " + plan.no_grasps_reason;
    expansion.column = command.object.column;
    return expansion;
  }

  const double force = command.force ? command.force->value : options.default_force;
  const Simulator::Snapshot start = simulator.snapshot();
  GraspTrial trial(simulator, *index, options, force, planning.mu);
  std::uint64_t attempt_seed = options.seed;
  // Per grasp, what its trials need; the arm solutions that keep clear of the limits of joints
  // 1–3 are tried first, for every grasp, then the rest.
  struct Candidate {
    const grasping::PlannedGrasp* grasp = nullptr;
    std::vector<modeling::HandConfiguration> shapes;
    std::optional<modeling::HandConfiguration> closing;
    std::vector<modeling::PumaJoints> arm_solutions;
    Stage furthest = Stage::pre_grasp;
  };
  std::vector<Candidate> candidates;
  for (const grasping::PlannedGrasp& grasp : plan.plan.grasps) {
    ++tally.planned;
    Candidate c;
    c.grasp = &grasp;
    c.shapes = preshapes(hand, grasp, options.preshape_clearance);
    c.closing = firstReached(hand, grasp,
                             {-options.press_depth, -0.6 * options.press_depth,
                              -0.4 * options.press_depth, -0.2 * options.press_depth});
    c.arm_solutions = palmPoseConfigurations(arm, grasp.hand.world_T_palm, simulator.arm());
    if (c.arm_solutions.empty()) {
      ++tally.no_arm_solution;
    } else if (!c.closing) {  // no finger posture presses into the contacts: the fingers would stop
                              // short
      ++tally.closing;
    } else {
      candidates.push_back(std::move(c));
    }
  }
  const auto clearOfLimits = [&](const modeling::PumaJoints& q) {
    for (std::size_t i = 0; i < 3; ++i) {
      const modeling::DhJoint& joint = arm.chain().joint(i);
      if (q[static_cast<int>(i)] - joint.q_min < options.joint_margin ||
          joint.q_max - q[static_cast<int>(i)] < options.joint_margin)
        return false;
    }
    return true;
  };
  for (const bool preferred : {true, false})
    for (Candidate& candidate : candidates) {
      const grasping::PlannedGrasp& grasp = *candidate.grasp;
      for (const modeling::PumaJoints& solution : candidate.arm_solutions) {
        if (clearOfLimits(solution) != preferred) continue;
        const modeling::PumaJoints q_grasp = asWritten(solution);
        // The most closed preshape clear of everything with the palm at the grasp.
        ArmWorld preshaped = simulator.armWorld();
        const auto clear = std::find_if(candidate.shapes.begin(), candidate.shapes.end(),
                                        [&](const modeling::HandConfiguration& shape) {
                                          preshaped.hand = shape;
                                          return !armCollision(preshaped, q_grasp);
                                        });
        if (clear == candidate.shapes.end()) continue;
        preshaped.hand = *clear;
        const modeling::ArmConfiguration branch =
            arm.nearestSolution(arm.flangePoseFor(grasp.hand.world_T_palm), q_grasp)
                .solution->configuration;
        for (const double standoff : options.standoffs) {
          const Eigen::Isometry3d pre_pose =
              grasp.hand.world_T_palm * Eigen::Translation3d(0.0, 0.0, -standoff);
          const modeling::NearestIkResult pre =
              arm.nearestSolution(arm.flangePoseFor(pre_pose), q_grasp);
          if (!pre.solution || pre.solution->configuration != branch) continue;
          const modeling::PumaJoints q_pre = asWritten(pre.solution->q);
          if (armCollision(preshaped, q_pre)) continue;
          const Attempt attempt =
              trial.run(grasp, q_pre, q_grasp, *clear, *candidate.closing, attempt_seed++);
          simulator.restore(start);
          if (attempt.stage == Stage::passed) {
            expansion.statements = attempt.statements;
            if (tally_out) *tally_out = tally;
            return expansion;
          }
          if (static_cast<int>(attempt.stage) > static_cast<int>(candidate.furthest))
            candidate.furthest = attempt.stage;
          break;  // the approach was tried from this standoff: a nearer one meets the same grasp
        }
      }
    }
  for (const Candidate& candidate : candidates) count(tally, candidate.furthest);
  if (tally_out) *tally_out = tally;
  expansion.error = "no grasp of '" + object.name + "' passed every step: " + tally.summary();
  return expansion;
}

}  // namespace srps::control
