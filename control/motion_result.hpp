#pragma once

#include "modeling/robots/puma560.hpp"
#include "modeling/world/robot_collision.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace srps::control {

// How a simulated motion (GO, GOS, GRASP, OPEN, or the check of the start) ended.
enum class MotionStatus {
  completed,
  collision,           // two bodies met (`bodies`); the arm stopped before the step
  disallowed_contact,  // a finger touched what it may not: a segment TOUCH excludes, or a face the
                       // scene marks untouchable (`bodies`: the segment and the object)
  unreachable,         // a straight line left the arm's workspace
  singularity,         // a straight line passes a singularity or cannot be followed continuously
  invalid_request,     // what was asked does not fit this robot (a posture of another hand)
};

// "completed", "collision", ...
std::string_view statusName(MotionStatus status);

// The outcome of one simulated motion, a value rather than an exception: collisions and
// unreachable targets are what offline checking exists to find.
struct [[nodiscard]] MotionResult {
  MotionStatus status = MotionStatus::completed;
  // What happened, as a run reports it after "file:line:col: GOS: " (empty when completed), e.g.
  // "collision between F1.3 and table at J (...) deg (left/up/no flip)".
  std::string message;
  std::optional<modeling::CollisionPair> bodies;  // with collision and disallowed_contact
  // The arm where the motion ended: its target when completed, else the last configuration it
  // reached before what stopped it.
  modeling::PumaJoints configuration = modeling::PumaJoints::Zero();

  bool ok() const { return status == MotionStatus::completed; }
};

}  // namespace srps::control
