// A scene description (docs/simulation.md) held in memory; mesh paths resolve in an empty folder.
#include "modeling/robots/robot_description.hpp"
#include "modeling/world/scene_description.hpp"
#include "tests/fuzz/fuzz_support.hpp"

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)srps::modeling::parseScene(std::string(srps::fuzz::asText(data, size)), "fuzz.yaml",
                                     srps::fuzz::scratchFolder());
  } catch (const srps::modeling::RobotDescriptionError&) {
  }
  return 0;
}
