#pragma once

#include "control/program.hpp"
#include "control/simulator.hpp"

#include "modeling/robots/hand_model.hpp"

#include <optional>
#include <string>
#include <vector>

namespace srps::control {

// The hand postures GRASP knows by name (defaultHandPostures()), in radians for a hand with
// three fingers: nullopt for a name that is not one of them.
std::optional<modeling::HandConfiguration> namedHandPosture(const std::string& name, const modeling::HandModel& hand);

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
  bool ok() const { return !error; }
};

// Runs a checked, low-level program on the simulator (docs/srps-language.md, "Running"):
// LOAD, the FRAME stack (object frames at the object's pose when FRAME runs), GO, GOS, GRASP
// with FORCE and TOUCH, PINCH, SNAP, GRIP and OPEN. GOIN and GRASPIN are errors here: the
// planners expand them first. Stops at the first error, which names the line, the command and
// what went wrong.
RunResult runProgram(const Program& program, Simulator& simulator);

}  // namespace srps::control
