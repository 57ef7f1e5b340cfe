#include "apps/srps/command.hpp"
#include "apps/srps/json_output.hpp"
#include "apps/srps/output_check.hpp"
#include "apps/srps/program_job.hpp"
#include "apps/srps/trace_json.hpp"
#include "modeling/world/scene_robot.hpp"

#include "control/checker.hpp"
#include "control/interpreter.hpp"
#include "control/parser.hpp"
#include "control/scene_program.hpp"
#include "control/simulator.hpp"
#include "modeling/atomic_file.hpp"
#include "modeling/world/scene_description.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

namespace srps::app {
namespace {

struct RunOptions {
  std::string program;
  std::string scene;
  std::string trace;
  ProgramPlanning planning;
};

}  // namespace

Command addRunCommand(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand(
      "run",
      "Run an SRPS program on the simulated PUMA 560 and hand in a scene: parse, check, then move "
      "with "
      "collision checks, contact forces (eq. 2) and holding; a JSON summary on stdout, errors as "
      "file:line:col on stderr; exit 1 on any error");
  sub->add_option("PROGRAM", options->program, "SRPS program (.srps)")->required();
  sub->add_option("--scene", options->scene, "scene description (YAML)")->required();
  sub->add_option("--trace", options->trace,
                  "write the trace (JSON: one entry per step) to this file");
  addPlanningOptions(*sub, options->planning);

  auto run = [options]() {
    if (!options->trace.empty()) checkOutputFile(options->trace);
    const modeling::Scene scene = modeling::loadScene(options->scene);
    std::optional<control::Program> program =
        parseAndCheck(options->program, scene, modeling::robotForScene(scene));
    if (!program) return 1;
    if (const std::size_t high_level = control::highLevelLineCount(*program); high_level > 0)
      std::cerr << "srps run: " << options->program << " has " << high_level
                << " high-level lines (GOIN, GRASPIN): compiling it first\n";
    const control::SceneRun run =
        control::runInScene(*program, scene, compileOptions(options->planning), options->program);
    if (run.compile_failure) {
      for (const auto& w : run.compile_failure->warnings)
        std::cerr << control::formatRunWarning(w) << '\n';
      std::cerr << control::formatRunError(*run.compile_failure->error) << '\n';
      return 1;
    }
    const control::RunResult& result = run.result;
    const control::Simulator& simulator = *run.simulator;
    for (const auto& w : result.warnings) std::cerr << control::formatRunWarning(w) << '\n';
    if (result.error) std::cerr << control::formatRunError(*result.error) << '\n';

    const nlohmann::json steps = traceJson(simulator.trace());
    if (!options->trace.empty())
      modeling::writeFileAtomically(
          options->trace,
          nlohmann::json{{"program", options->program}, {"scene", options->scene}, {"steps", steps}}
                  .dump(1) +
              "\n");
    nlohmann::json warnings = nlohmann::json::array();
    for (const auto& w : result.warnings) warnings.push_back(control::formatRunWarning(w));
    nlohmann::json objects_out = nlohmann::json::array();
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
      objects_out.push_back({{"name", scene.objects[i].name},
                             {"position", vec(simulator.objectPose(i).translation())}});
    emitJson({{"program", options->program},
              {"scene", options->scene},
              {"ok", result.ok()},
              {"error", result.error ? nlohmann::json(control::formatRunError(*result.error))
                                     : nlohmann::json(nullptr)},
              {"warnings", warnings},
              {"statements_run", result.statements_run},
              {"steps", simulator.trace().size()},
              {"time", simulator.time()},
              {"objects", objects_out}});
    return result.ok() ? 0 : 1;
  };
  return {sub, run};
}

}  // namespace srps::app
