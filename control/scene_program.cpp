#include "control/scene_program.hpp"

#include "control/parser.hpp"
#include "control/simulator.hpp"
#include "modeling/world/scene_robot.hpp"

#include <stdexcept>
#include <utility>
#include <vector>

namespace srps::control {

CheckContext checkContextFor(const modeling::Scene& scene, const modeling::RobotModel& robot) {
  CheckContext context;
  context.robot = robot.arm();
  context.hand = robot.hand();
  std::vector<SceneObject> objects;
  for (const auto& object : scene.objects) objects.push_back({object.name, object.world_T_object});
  context.objects = std::move(objects);
  context.start = SimulationOptions{}.start;
  return context;
}

CompileResult compileInScene(const Program& program, const modeling::Scene& scene,
                             const CompileOptions& options) {
  Simulator simulator(scene, modeling::robotForScene(scene));
  return compileProgram(program, simulator, options);
}

Program compiledProgramText(const Program& program, const CompileResult& compiled,
                            const std::string& source) {
  ParseResult reparsed = parseProgram(printCompiledProgram(program, compiled), source);
  if (!reparsed.ok())
    throw std::logic_error("the compiled program does not parse: " +
                           formatDiagnostic(reparsed.diagnostics.front()));
  return std::move(reparsed.program);
}

std::size_t highLevelLineCount(const Program& program) {
  std::size_t count = 0;
  for (const Statement& statement : program.statements) count += isHighLevel(statement);
  return count;
}

SceneRun runInScene(const Program& program, const modeling::Scene& scene,
                    const CompileOptions& options, const std::string& source) {
  SceneRun run;
  const Program* runs = &program;
  Program compiled_text;
  if (highLevelLineCount(program) > 0) {
    CompileResult compiled = compileInScene(program, scene, options);
    if (!compiled.ok()) {
      run.compile_failure = std::move(compiled.run);
      return run;
    }
    compiled_text = compiledProgramText(program, compiled, source + " (compiled)");
    runs = &compiled_text;
  }
  run.simulator = std::make_unique<Simulator>(scene, modeling::robotForScene(scene));
  run.result = runProgram(*runs, *run.simulator);
  return run;
}

}  // namespace srps::control
