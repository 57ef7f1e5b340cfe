#include "apps/srps/program_job.hpp"

#include "apps/srps/number_checks.hpp"
#include "control/parser.hpp"
#include "control/scene_program.hpp"
#include "modeling/input_file.hpp"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace srps::app {

std::string readProgramText(const std::string& path) {
  // 100,000 lines are about 3 MB.
  if (auto problem = modeling::inputFileProblem(path, "program file", 64u << 20))
    throw std::runtime_error(*problem);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the program");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error(path + ": cannot read the program");
  // Checking takes about 1 KB of memory per line, 2.3 KB when the line is wrong (1,000,000 lines:
  // 0.9 GB and 3.6 s, or 2.3 GB and 17 s), so the file size alone (64 MiB of `GO p` lines is 13
  // million of them) does not bound it.
  constexpr std::size_t kMaxLines = 1'000'000;
  const std::string program = text.str();
  const auto lines = static_cast<std::size_t>(std::count(program.begin(), program.end(), '\n')) +
                     (program.empty() || program.back() == '\n' ? 0 : 1);
  if (lines > kMaxLines)
    throw std::runtime_error(path + ": " + std::to_string(lines) +
                             " lines; a program may have at most " + std::to_string(kMaxLines) +
                             " (about 1 GB to check)");
  return program;
}

std::optional<control::Program> parseAndCheck(const std::string& path, const modeling::Scene& scene,
                                              const modeling::RobotModel& robot,
                                              const std::string& shown_as) {
  control::ParseResult parsed =
      control::parseProgram(readProgramText(path), shown_as.empty() ? path : shown_as);
  if (!parsed.ok()) {
    for (const auto& d : parsed.diagnostics) std::cerr << control::formatDiagnostic(d) << '\n';
    return std::nullopt;
  }
  const std::vector<control::Diagnostic> checked =
      control::checkProgram(parsed.program, control::checkContextFor(scene, robot));
  for (const auto& d : checked)
    if (d.severity != control::Severity::Note) std::cerr << control::formatDiagnostic(d) << '\n';
  if (control::hasErrors(checked)) return std::nullopt;
  return std::move(parsed.program);
}

void addPlanningOptions(CLI::App& command, ProgramPlanning& planning) {
  command
      .add_option("--seed", planning.seed,
                  "seed of the planners: the same program, scene and seed give the same lines")
      ->capture_default_str();
  command
      .add_option("--plan-time", planning.plan_time,
                  "seconds the path planner may take per GOIN leg")
      ->check(finitePositive())
      ->capture_default_str();
}

control::CompileOptions compileOptions(const ProgramPlanning& planning) {
  control::CompileOptions options;
  options.seed = planning.seed;
  options.path.plan_time = planning.plan_time;
  return options;
}

}  // namespace srps::app
