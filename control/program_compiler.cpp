#include "control/program_compiler.hpp"

#include "control/detail/goin_expansion.hpp"
#include "control/detail/printer.hpp"
#include "control/graspin_expansion.hpp"

#include <chrono>

namespace srps::control {
namespace {

class PlannerExpander : public HighLevelExpander {
 public:
  PlannerExpander(const CompileOptions& options, CompileStatistics& statistics)
      : options_(options), statistics_(statistics) {
    path_.seed = options.seed;
  }

  Expansion goin(const GoinCommand&, const std::vector<ResolvedTarget>& legs,
                 Simulator& simulator) override {
    PathPlanningOptions options = path_;
    options.seed = path_.seed + 104729 * goin_count_++;
    return expandGoin(legs, simulator, options, &statistics_.paths);
  }

  Expansion graspin(const GraspinCommand& command, Simulator& simulator) override {
    GraspinOptions options = options_.graspin;
    options.seed = options_.seed + 15485863 * graspin_count_++;
    options.path = path_;
    return expandGraspin(command, simulator, options);
  }

 private:
  const CompileOptions& options_;
  CompileStatistics& statistics_;
  PathPlanningOptions path_ = options_.path;
  std::uint64_t goin_count_ = 0;
  std::uint64_t graspin_count_ = 0;
};

}  // namespace

CompileResult compileProgram(const Program& program, Simulator& simulator,
                             const CompileOptions& options) {
  const auto began = std::chrono::steady_clock::now();
  CompileResult result;
  PlannerExpander expander(options, result.statistics);
  result.run = runProgram(program, simulator, &expander);
  result.program.file = program.file;
  if (result.run.ok()) {
    for (std::size_t i = 0; i < program.statements.size(); ++i) {
      const auto expanded = result.run.expansions.find(i);
      if (expanded == result.run.expansions.end()) {
        result.program.statements.push_back(program.statements[i]);
        continue;
      }
      for (const Statement& line : expanded->second) result.program.statements.push_back(line);
    }
  }
  result.statistics.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return result;
}

std::string printCompiledProgram(const Program& source, const CompileResult& compiled) {
  std::string text = "; " + source.file +
                     " compiled by srps: low-level lines only; each expansion follows a comment\n" +
                     "; naming the high-level line it replaces.\n";
  for (std::size_t i = 0; i < source.statements.size(); ++i) {
    const Statement& statement = source.statements[i];
    const auto expanded = compiled.run.expansions.find(i);
    if (expanded == compiled.run.expansions.end()) {
      text += printStatement(statement) + "\n";
      continue;
    }
    text += "; " + source.file + ":" + std::to_string(locationOf(statement).line) + ": " +
            printStatement(statement) + "\n";
    for (const Statement& line : expanded->second) text += printStatement(line) + "\n";
  }
  return text;
}

}  // namespace srps::control
