#pragma once

#include <CLI/CLI.hpp>

namespace srps::app {

// Bounds of number options, checked while the command line is parsed, so that a bad value is a
// usage error (exit 2) that states the rule. CLI11's own Range lets NaN through (every comparison
// with it is false) and its one-sided checks let infinity through.
CLI::Validator finiteIn(double low, double high);  // low ≤ value ≤ high
CLI::Validator finiteAtLeast(double low);          // low ≤ value < ∞
CLI::Validator finitePositive();                   // 0 < value < ∞
CLI::Validator finite();                           // any finite number

}  // namespace srps::app
