// A robot description (data/robots/puma560.yaml), read from a file as srps reads it.
#include "modeling/robots/robot_description.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = srps::fuzz::writeScratchFile("robot.yaml", srps::fuzz::asText(data, size));
  try {
    (void)srps::modeling::loadRobotDescription(path);
  } catch (const srps::modeling::RobotDescriptionError&) {
  }
  return 0;
}
