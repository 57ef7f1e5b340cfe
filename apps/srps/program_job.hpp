#pragma once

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

// The compile options of `planning`, for control::compileInScene.
control::CompileOptions compileOptions(const ProgramPlanning& planning);

}  // namespace srps::app
