#include "apps/srps/command.hpp"
#include "apps/srps/command_suggestion.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  CLI::App app{"srps: calibrated images in, a verified dextrous grasp and robot program out"};
  app.set_version_flag("--version", std::string("srps ") + SRPS_VERSION);
  app.require_subcommand(1);

  std::vector<srps::app::Command> commands{
      srps::app::addMeshInfoCommand(app),    srps::app::addEvalCommand(app),
      srps::app::addRobotCommand(app),       srps::app::addCheckCommand(app),
      srps::app::addDatasetInfoCommand(app), srps::app::addPlanCommand(app),
      srps::app::addCalibrateCommand(app),   srps::app::addOverlayCommand(app),
      srps::app::addCarveCommand(app),       srps::app::addCompileCommand(app),
      srps::app::addRunCommand(app),         srps::app::addPipelineCommand(app),
      srps::app::addRegressCommand(app),     srps::app::addRecognizeCommand(app),
      srps::app::addDemoCommand(app)};

  // A first word that is neither an option nor a subcommand is a mistyped command: say which
  // exist and the nearest (CLI11 alone says only that a subcommand is required).
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const auto& command : commands) names.push_back(command.parser->get_name());
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      std::cerr << "srps: " << srps::app::unknownCommandMessage(argv[1], names)
                << "\nRun with --help for more information.\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;  // --help and --version exit 0; usage errors 2
  }
  for (auto& command : commands) {
    if (!command.parser->parsed()) continue;
    try {
      return command.run();
    } catch (const std::bad_alloc&) {
      std::cerr << "srps " << command.parser->get_name() << ": out of memory\n";
    } catch (const std::exception& e) {
      std::cerr << "srps " << command.parser->get_name() << ": " << e.what() << '\n';
    }
    return 1;
  }
  return 2;
}
