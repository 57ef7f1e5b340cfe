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

}  // namespace srps::control
