#pragma once

#include "control/checker.hpp"
#include "control/program.hpp"
#include "control/program_compiler.hpp"
#include "modeling/robots/robot_model.hpp"
#include "modeling/world/scene.hpp"

#include <string>

namespace srps::control {

// A program meets a scene the same way in every caller (the commands, the Python module): the
// checker judges it against the scene's robot, objects and the simulator's start, the compiler
// runs it on a simulator of the scene's robot, and what runs is the compiled text read back.

// What the checker knows in a scene: its robot (base and palm tool), hand, objects and the
// simulator's start configuration, so that it judges reachability as a run will meet it.
CheckContext checkContextFor(const modeling::Scene& scene, const modeling::RobotModel& robot);

// Compiles a checked program on a simulator of its own of the scene and its robot
// (modeling::robotForScene).
CompileResult compileInScene(const Program& program, const modeling::Scene& scene,
                             const CompileOptions& options = {});

// The low-level program a successful compilation prints as (printCompiledProgram), parsed back
// under the name `source`: the program a run executes, exactly as `srps compile` writes it.
// Throws std::logic_error if the printed text does not parse, which would be a printer bug.
Program compiledProgramText(const Program& program, const CompileResult& compiled,
                            const std::string& source);

}  // namespace srps::control
