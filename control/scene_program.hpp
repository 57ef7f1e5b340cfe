#pragma once

#include "control/checker.hpp"
#include "control/interpreter.hpp"
#include "control/program.hpp"
#include "control/program_compiler.hpp"
#include "control/simulator.hpp"
#include "modeling/robots/robot_model.hpp"
#include "modeling/world/scene.hpp"

#include <cstddef>
#include <memory>
#include <optional>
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

// How many of the program's statements are high-level (GOIN, GRASPIN): lines a run compiles first.
std::size_t highLevelLineCount(const Program& program);

// A run of a checked program in a scene, as `srps run` and the Python module make it.
struct SceneRun {
  // Set when the program has high-level lines and their compilation failed: its run, with the
  // error and the warnings. Nothing else ran then, and `simulator` is null.
  std::optional<RunResult> compile_failure;
  RunResult result;
  // The simulator of the scene and its robot the program ran on, as the run left it (the trace,
  // the arm, the objects' poses).
  std::unique_ptr<Simulator> simulator;
  bool ok() const { return !compile_failure && result.ok(); }
};

// Runs `program` on a simulator of the scene and its robot. A program with high-level lines is
// compiled first (compileInScene) and what runs is its compiled text, named `source` + "
// (compiled)" (compiledProgramText): the program `srps compile` writes, so that a run and a compile
// of the same program cannot disagree.
SceneRun runInScene(const Program& program, const modeling::Scene& scene,
                    const CompileOptions& options, const std::string& source);

}  // namespace srps::control
