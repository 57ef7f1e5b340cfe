#include "apps/srps/stage_progress.hpp"

#include <iostream>
#include <utility>

#include <unistd.h>

namespace srps::app {

StageProgress::StageProgress(std::string prefix) : prefix_(std::move(prefix)) {}

StageProgress::~StageProgress() { finish(); }

bool StageProgress::onTerminal() { return isatty(STDERR_FILENO) == 1; }

void StageProgress::operator()(const std::string& stage, double fraction) {
  if (stage != stage_) {
    finish();
    stage_ = stage;
    std::cerr << prefix_ << stage << "...\n";
  }
  if (!onTerminal() || !(fraction > 0.0)) return;
  const int percent = static_cast<int>(fraction * 100 + 0.5);
  if (percent == percent_) return;
  percent_ = percent;
  const int width = 30, filled = static_cast<int>(fraction * width + 0.5);
  std::cerr << "\r" << prefix_ << stage << " ["
            << std::string(static_cast<std::size_t>(filled), '#')
            << std::string(static_cast<std::size_t>(width - filled), ' ') << "] " << percent << "%"
            << std::flush;
  drawn_ = true;
}

void StageProgress::finish() {
  if (drawn_) std::cerr << '\n';
  drawn_ = false;
  percent_ = -1;
}

}  // namespace srps::app
