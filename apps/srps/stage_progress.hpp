#pragma once

#include <string>

namespace srps::app {

// Progress of a job's stages on stderr: on a terminal, a bar redrawn in place while a stage
// reports its share done and a line for each other stage; otherwise (a log, a pipe) a plain line
// per stage and no bars.
class StageProgress {
 public:
  explicit StageProgress(std::string prefix);
  ~StageProgress();
  StageProgress(const StageProgress&) = delete;
  StageProgress& operator=(const StageProgress&) = delete;

  // A stage's name and its share done (0..1; stages that report none call it once with 0).
  void operator()(const std::string& stage, double fraction);

  // Whether stderr is a terminal.
  static bool onTerminal();

 private:
  void finish();
  std::string prefix_;
  std::string stage_;
  int percent_ = -1;
  bool drawn_ = false;
};

}  // namespace srps::app
