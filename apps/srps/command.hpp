#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace srps::app {

// A subcommand registered on the parser; `run` is called after a successful parse and returns
// the process exit code. It may throw: main turns exceptions into a message and exit code 1.
struct Command {
  CLI::App* parser = nullptr;
  std::function<int()> run;
};

// One per file in apps/srps/.
Command addMeshInfoCommand(CLI::App& app);
Command addDemoCommand(CLI::App& app);
Command addEvalCommand(CLI::App& app);
Command addRobotCommand(CLI::App& app);
Command addCheckCommand(CLI::App& app);
Command addDatasetInfoCommand(CLI::App& app);
Command addPlanCommand(CLI::App& app);
Command addCalibrateCommand(CLI::App& app);
Command addOverlayCommand(CLI::App& app);
Command addCarveCommand(CLI::App& app);
Command addRunCommand(CLI::App& app);
Command addCompileCommand(CLI::App& app);
Command addPipelineCommand(CLI::App& app);
Command addRegressCommand(CLI::App& app);
Command addRecognizeCommand(CLI::App& app);

}  // namespace srps::app
