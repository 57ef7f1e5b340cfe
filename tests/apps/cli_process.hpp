#pragma once

// Running the srps program as a user does, for the command-line tests.

#include "tests/support/test_data.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

namespace srps::test {

// The source tree, whose data/ the commands' tests read.
inline const std::string kSource = SRPS_SOURCE_DIR;

struct ProcessResult {
  int exit_code = -1;
  bool signalled = false;
  std::string out, err;
};

// `srps ARGS` with stdout and stderr captured through files in `scratch`, run from `folder` when
// one is given (relative paths in ARGS then start there), stopped after `timeout_s` seconds when
// positive (exit code 124).
inline ProcessResult srps(const std::string& args, const std::filesystem::path& scratch,
                          const std::filesystem::path& folder = {}, int timeout_s = 0) {
  const std::filesystem::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const std::string command =
      (folder.empty() ? std::string() : "cd '" + folder.string() + "' && ") +
      (timeout_s > 0 ? "timeout -k 5 " + std::to_string(timeout_s) + " " : std::string()) +
      std::string(SRPS_BINARY) + " " + args + " >" + out.string() + " 2>" + err.string() +
      " </dev/null";
  const int status = std::system(command.c_str());
  ProcessResult run;
  // The shell reports a child killed by a signal as 128 + signal.
  run.signalled = WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) > 128);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = slurp(out);
  run.err = slurp(err);
  return run;
}

}  // namespace srps::test
