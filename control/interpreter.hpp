#pragma once

#include "control/program.hpp"
#include "control/simulator.hpp"

#include "modeling/robots/hand_model.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace srps::control {

// The hand postures GRASP knows by name (defaultHandPostures()), in radians for a hand with
// three fingers: nullopt for a name that is not one of them.
std::optional<modeling::HandConfiguration> namedHandPosture(const std::string& name,
                                                            const modeling::HandModel& hand);

// What `GRASP posture [FORCE ...] [TOUCH ...]` asks of the simulator, the posture resolved to
// `target`: the force limits (one for every finger, or one each; default_force without FORCE),
// the segments TOUCH allows (all without it) and whether the fingers are meant to touch.
GraspRequest graspRequestFor(const GraspCommand& command, const modeling::HandConfiguration& target,
                             double default_force);

// A run-time error or warning, at the statement that caused it.
struct RunMessage {
  SourceLocation location;
  std::string command;  // "GO", "GRASP", ...
  std::string message;
};

// "pick.srps:12:5: GOS: collision between F1.3 and table at J ... (deg)"; warnings have
// "warning: " after the position.
std::string formatRunError(const RunMessage& error);
std::string formatRunWarning(const RunMessage& warning);

struct RunResult {
  std::optional<RunMessage> error;  // the first error: the program stops there
  std::vector<RunMessage> warnings;
  int statements_run = 0;
  // The low-level lines each high-level statement was replaced by and ran as, by the index of
  // the statement in the program (with an expander only).
  std::map<std::size_t, std::vector<Statement>> expansions;
  bool ok() const { return !error; }
};

// A GOIN target as the interpreter resolved it where the GOIN runs: joint values, or the palm's
// pose in the world with the frame stack applied.
struct ResolvedTarget {
  std::optional<modeling::PumaJoints> joints;
  std::optional<Eigen::Isometry3d> world_T_palm;
  std::string described;  // "target 'place'", "VIA target", with its frame
  int column = 0;
};

// What a high-level statement becomes: the low-level lines to run in its place, or why there are
// none. `column` places the error (0: the statement's keyword).
struct Expansion {
  std::vector<Statement> statements;
  std::optional<std::string> error;
  int column = 0;
};

// The planners behind GOIN and GRASPIN, called where the statement runs with the simulator in
// the state the program has brought it to. The interpreter then runs the lines returned, so the
// expansion is checked by the same simulation as any other line.
class HighLevelExpander {
 public:
  virtual ~HighLevelExpander() = default;
  // `legs`: the VIA targets in order, then the target.
  virtual Expansion goin(const GoinCommand& command, const std::vector<ResolvedTarget>& legs,
                         Simulator& simulator) = 0;
  virtual Expansion graspin(const GraspinCommand& command, Simulator& simulator) = 0;
};

// Runs a checked program on the simulator (docs/srps-language.md, "Running"): LOAD, the FRAME
// stack (object frames at the object's pose when FRAME runs), GO, GOS, GRASP with FORCE and
// TOUCH, PINCH, SNAP, GRIP and OPEN. GOIN and GRASPIN are handed to `expander` and the lines it
// returns run in their place; without one they are errors. Stops at the first error, which
// names the line, the command and what went wrong.
RunResult runProgram(const Program& program, Simulator& simulator,
                     HighLevelExpander* expander = nullptr);

}  // namespace srps::control
