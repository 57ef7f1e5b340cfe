#include "apps/srps/command.hpp"
#include "apps/srps/json_output.hpp"
#include "apps/srps/output_check.hpp"
#include "apps/srps/program_job.hpp"
#include "modeling/world/scene_robot.hpp"

#include "control/interpreter.hpp"
#include "control/parser.hpp"
#include "control/scene_program.hpp"
#include "modeling/atomic_file.hpp"
#include "modeling/world/scene_description.hpp"

#include <iostream>
#include <memory>
#include <string>

namespace srps::app {
namespace {

struct CompileCommandOptions {
  std::string program;
  std::string scene;
  std::string out;
  ProgramPlanning planning;
};

}  // namespace

Command addCompileCommand(CLI::App& app) {
  auto options = std::make_shared<CompileCommandOptions>();
  CLI::App* sub = app.add_subcommand("compile",
                                     "Compile an SRPS program for a scene: GOIN and GRASPIN are "
                                     "replaced by the planners' low-level lines "
                                     "(proven collision-free paths, the grasp with its approach "
                                     "and lift), simulated start to end; the "
                                     "program on stdout, or with --out in that file and a JSON "
                                     "summary on stdout; exit 1 on any error");
  sub->add_option("PROGRAM", options->program, "SRPS program (.srps)")->required();
  sub->add_option("--scene", options->scene, "scene description (YAML)")->required();
  sub->add_option("--out", options->out, "write the low-level program to this file");
  addPlanningOptions(*sub, options->planning);

  auto run = [options]() {
    if (!options->out.empty()) checkOutputFile(options->out);
    const modeling::Scene scene = modeling::loadScene(options->scene);
    const std::optional<control::Program> program =
        parseAndCheck(options->program, scene, modeling::robotForScene(scene));
    if (!program) return 1;
    const control::CompileResult compiled =
        control::compileInScene(*program, scene, compileOptions(options->planning));
    for (const auto& w : compiled.run.warnings) std::cerr << control::formatRunWarning(w) << '\n';
    if (!compiled.ok()) {
      std::cerr << control::formatRunError(*compiled.run.error) << '\n';
      return 1;
    }
    const std::string text = control::printCompiledProgram(*program, compiled);
    std::size_t legs = 0, direct = 0, fallback = 0;
    for (const auto& path : compiled.statistics.paths) {
      ++legs;
      direct += path.direct;
      fallback += path.fallback;
    }
    std::cerr << "srps compile: " << compiled.run.expansions.size()
              << " high-level lines expanded, " << legs << " path legs (" << direct << " straight, "
              << fallback << " planned again with proven motions) in "
              << compiled.statistics.seconds << " s\n";
    if (options->out.empty()) {
      std::cout << text;
      return 0;
    }
    modeling::writeFileAtomically(options->out, text);
    emitJson({{"program", options->program},
              {"scene", options->scene},
              {"out", options->out},
              {"seed", options->planning.seed},
              {"statements", compiled.program.statements.size()},
              {"expanded", compiled.run.expansions.size()},
              {"path_legs", legs},
              {"seconds", compiled.statistics.seconds}});
    return 0;
  };
  return {sub, run};
}

}  // namespace srps::app
