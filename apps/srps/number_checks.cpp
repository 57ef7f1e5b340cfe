#include "apps/srps/number_checks.hpp"

#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <string>

namespace srps::app {
namespace {

CLI::Validator numberRule(const std::string& rule, const std::function<bool(double)>& holds) {
  return CLI::Validator(
      [rule, holds](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !std::isfinite(value) || !holds(value))
          return "expected " + rule + ", got " + text;
        return {};
      },
      rule);
}

std::string number(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

}  // namespace

CLI::Validator finiteIn(double low, double high) {
  return numberRule("a number from " + number(low) + " to " + number(high),
                    [low, high](double value) { return value >= low && value <= high; });
}

CLI::Validator finiteAtLeast(double low) {
  return numberRule("a finite number of at least " + number(low),
                    [low](double value) { return value >= low; });
}

CLI::Validator finitePositive() {
  return numberRule("a finite positive number", [](double value) { return value > 0.0; });
}

CLI::Validator finite() {
  return numberRule("a finite number", [](double) { return true; });
}

}  // namespace srps::app
