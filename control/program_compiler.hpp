#pragma once

#include "control/graspin_expansion.hpp"
#include "control/interpreter.hpp"
#include "control/path_planner.hpp"
#include "control/program.hpp"
#include "control/simulator.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace srps::control {

struct CompileOptions {
  std::uint64_t seed = 1;
  PathPlanningOptions path;  // its seed is replaced by `seed`
  GraspinOptions graspin;    // its seed and path options are replaced by `seed` and `path`
};

struct CompileStatistics {
  std::vector<PathStatistics> paths;  // one per GOIN leg planned
  double seconds = 0.0;
};

struct CompileResult {
  RunResult run;    // the simulated run of the program with its expansions
  Program program;  // low-level only: the statements that ran, expansions in place
  CompileStatistics statistics;
  bool ok() const { return run.ok(); }
};

// The paper's compile step (§3): runs the program on the simulator and, where a GOIN or GRASPIN
// stands, has the planners replace it with low-level lines planned from the state the program
// has brought the robot to; those lines then run like any other. The result holds only
// low-level lines and has already been simulated once, start to end.
CompileResult compileProgram(const Program& program, Simulator& simulator,
                             const CompileOptions& options = {});

// The compiled program as SRPS text: a header, then each line, every expansion preceded by a
// comment naming the high-level line it replaces ("; pick.srps:12: GOIN place VIA above").
std::string printCompiledProgram(const Program& source, const CompileResult& compiled);

}  // namespace srps::control
