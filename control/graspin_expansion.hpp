#pragma once

#include "control/interpreter.hpp"
#include "control/path_planner.hpp"
#include "control/simulator.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace srps::control {

struct GraspinOptions {
  std::uint64_t seed = 1;
  std::size_t grasps = 16;  // ranked grasps planned and tried in turn
  // m: the pre-grasp palm backed off along its approach, the first that is free of collisions
  std::vector<double> standoffs{0.08, 0.05};
  double preshape_clearance =
      0.02;                     // m: fingertips this far out from their contacts while approaching
  double press_depth = 0.005;   // m: the closing posture's fingertips this far inside the surface
  double lift = 0.1;            // m: straight up with the object, against gravity
  double default_force = 10.0;  // N, without FORCE
  // Contacts lower than this above the support are left out (m): the grasp planner's band,
  // narrower than its default (15 mm) because the hand is placed clear of the support anyway.
  // On the five YCB objects standing on a table, 8 mm takes four, 15 mm three.
  double support_exclusion = 0.008;
  // rad: arm solutions this far from the limits of joints 1–3 are tried first, for every grasp,
  // before the others: an arm left at its waist limit can hardly carry the object on.
  double joint_margin = 0.35;
  PathPlanningOptions path;
};

// Where the tried grasps stopped, for the message when none passes every step.
struct GraspinTally {
  std::size_t planned = 0;
  std::size_t no_arm_solution = 0;  // the palm pose has no PUMA IK solution within the limits
  std::size_t pre_grasp = 0;        // no collision-free pre-grasp configuration or preshape
  std::size_t no_path = 0;          // no proven path to the pre-grasp configuration
  std::size_t approach = 0;         // the straight approach collides or cannot be proven free
  std::size_t closing = 0;      // closing the fingers fails (a collision, a segment not allowed)
  std::size_t not_held = 0;     // the hand does not hold the object
  std::size_t orientation = 0;  // the object starts outside its orientation constraint
  std::size_t lift = 0;         // the lift collides or cannot be proven free
  std::string summary() const;
};

// GRASPIN object [MU m] [FORCE f] (§3–§5): the grasp planner on the object where it stands now,
// with its μ (or MU), centre of gravity, touchable faces, support and surroundings; then for each
// ranked grasp, each of its PUMA IK solutions: a collision-free pre-grasp configuration backed off
// along the approach, a proven path to it from where the arm is (GO J lines), the fingers
// preshaped clear of the object (GRASP H), a straight approach proven free (GOS J), the fingers
// closed onto the planned contacts (GRASP H FORCE f TOUCH F1.3 F2.3 F3.3), the simulator's
// verdict that the hand holds the object, and a straight lift with it proven free (GOS J). The
// first grasp that passes every step is the expansion; the simulator is left as it was.
Expansion expandGraspin(const GraspinCommand& command, Simulator& simulator,
                        const GraspinOptions& options, GraspinTally* tally = nullptr);

}  // namespace srps::control
