#pragma once

#include "control/checker.hpp"
#include "control/program.hpp"
#include "control/program_compiler.hpp"
#include "modeling/robots/robot_model.hpp"
#include "modeling/world/scene.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace srps::app {

// The whole text of an SRPS program file; a file that cannot be read throws, naming it.
std::string readProgramText(const std::string& path);

// What the checker knows in a scene: its robot (base and palm tool), hand, objects and the
// simulator's start configuration, so that it judges reachability as a run will meet it.
control::CheckContext checkContextFor(const modeling::Scene& scene,
                                      const modeling::RobotModel& robot);

// Parses and checks the program for the scene, printing errors and warnings on stderr as
// file:line:col (the file named `shown_as` when given); nullopt when there are errors.
std::optional<control::Program> parseAndCheck(const std::string& path, const modeling::Scene& scene,
                                              const modeling::RobotModel& robot,
                                              const std::string& shown_as = "");

// The planners' options of `srps compile` and `srps run`.
struct ProgramPlanning {
  std::uint64_t seed = 1;
  double plan_time = 5.0;  // s per GOIN leg
};
void addPlanningOptions(CLI::App& command, ProgramPlanning& planning);

// Compiles a checked program in the scene on a simulator of its own (control::compileProgram).
control::CompileResult compileInScene(const control::Program& program, const modeling::Scene& scene,
                                      const ProgramPlanning& planning);

}  // namespace srps::app
