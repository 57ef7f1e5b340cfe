#pragma once

#include "control/program.hpp"

#include "modeling/robots/hand_model.hpp"
#include "modeling/robots/puma560.hpp"

#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

namespace srps::control {

// An object of the scene that FRAME ... = OBJECT and GRASPIN may name.
struct SceneObject {
  std::string name;
  Eigen::Isometry3d world_T_object = Eigen::Isometry3d::Identity();
};

// The postures GRASP knows by name until the hand description supplies its own: a tripod of
// fingertips, a cylindrical wrap, a spherical power grasp and a hook.
std::vector<std::string> defaultHandPostures();

// What the checker knows of the world before anything moves.
struct CheckContext {
  // Joint limits, kinematics, base and tool: Cartesian targets are tool poses, solved by its IK.
  modeling::Puma560 robot = modeling::Puma560();
  // The scene's objects, or nullopt when no scene is given: object names are then allowed but
  // unchecked, and Cartesian targets in frames that follow objects are not checked (each such
  // place gets a note).
  std::optional<std::vector<SceneObject>> objects;
  std::vector<std::string> postures = defaultHandPostures();
  // The hand whose joint limits `H` postures must respect; unchecked when absent.
  std::optional<modeling::HandModel> hand;
  // The arm's joints when the program starts; unknown by default, so the first straight-line
  // move has no known start and only its end is checked.
  std::optional<modeling::PumaJoints> start;
  // A GOS whose start and end are known is checked for reachability at this many points
  // between them (the end itself is always checked).
  int straight_line_samples = 32;
};

// The checks run before anything moves, in program order: names known and LOADed before use,
// positions and postures used as what they are, joint values within the arm's limits, frame
// stack never popped when empty, forces, widths and friction coefficients in range, TOUCH
// segments that exist on the hand, Cartesian targets (and GOS paths) the IK can reach with the
// frame stack applied. Duplicate definitions and frames left on the stack are warnings.
// Never throws for any program.
std::vector<Diagnostic> checkProgram(const Program& program, const CheckContext& context = {});

}  // namespace srps::control
