#include "apps/srps/command.hpp"
#include "apps/srps/json_output.hpp"
#include "apps/srps/output_check.hpp"
#include "apps/srps/program_job.hpp"
#include "modeling/robots/built_in_hand.hpp"
#include "modeling/world/scene_robot.hpp"

#include "control/checker.hpp"
#include "control/parser.hpp"
#include "control/scene_program.hpp"
#include "control/simulator.hpp"
#include "modeling/robots/hand_description.hpp"
#include "modeling/world/scene_description.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace srps::app {

namespace {

struct CheckOptions {
  std::string program;
  std::string scene;
  std::string out;
};

nlohmann::json diagnosticJson(const control::Diagnostic& d) {
  return {{"file", d.location.file},
          {"line", d.location.line},
          {"column", d.location.column},
          {"severity", std::string(control::severityName(d.severity))},
          {"message", d.message}};
}

}  // namespace

Command addCheckCommand(CLI::App& app) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* sub = app.add_subcommand(
      "check",
      "Parse and check an SRPS program before anything moves: syntax, names, frame "
      "stack, joint limits, forces, hand segments, IK reachability; diagnostics on "
      "stderr, a JSON summary on stdout; exit 1 when there are errors");
  sub->add_option("PROGRAM", options->program, "SRPS program (.srps)")->required();
  sub->add_option(
      "--scene", options->scene,
      "scene (YAML): object names and frames, and reachability with its robot, base pose and the "
      "hand's palm as the tool, from the simulator's start");
  sub->add_option("--out", options->out, "also write the JSON summary to this file");

  auto run = [options]() {
    if (!options->out.empty()) checkOutputFile(options->out);
    const std::string text = readProgramText(options->program);
    const control::ParseResult parsed = control::parseProgram(text, options->program);
    std::vector<control::Diagnostic> diagnostics = parsed.diagnostics;
    if (parsed.ok()) {
      control::CheckContext context;
      context.hand = modeling::builtInHand();
      if (!options->scene.empty()) {
        const modeling::Scene scene = modeling::loadScene(options->scene);
        context = control::checkContextFor(scene, modeling::robotForScene(scene));
      }
      const std::vector<control::Diagnostic> checked =
          control::checkProgram(parsed.program, context);
      diagnostics.insert(diagnostics.end(), checked.begin(), checked.end());
    } else {
      // The checks would see a program with lines missing and report their names as unknown.
      control::Diagnostic skipped;
      skipped.severity = control::Severity::Note;
      skipped.location.file = options->program;
      skipped.message = "the program has syntax errors; the checks run once it parses";
      diagnostics.push_back(std::move(skipped));
    }

    int errors = 0, warnings = 0, notes = 0;
    nlohmann::json list = nlohmann::json::array();
    for (const auto& d : diagnostics) {
      std::cerr << control::formatDiagnostic(d) << '\n';
      errors += d.severity == control::Severity::Error;
      warnings += d.severity == control::Severity::Warning;
      notes += d.severity == control::Severity::Note;
      list.push_back(diagnosticJson(d));
    }
    const nlohmann::json summary{
        {"file", options->program}, {"statements", parsed.program.statements.size()},
        {"errors", errors},         {"warnings", warnings},
        {"notes", notes},           {"diagnostics", list}};
    emitJson(summary, options->out.empty() ? std::nullopt
                                           : std::optional<std::filesystem::path>(options->out));
    return errors == 0 ? 0 : 1;
  };
  return {sub, run};
}

}  // namespace srps::app
