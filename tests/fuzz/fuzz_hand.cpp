// A hand description (data/robots/hand.yaml) held in memory.
#include "modeling/robots/hand_description.hpp"
#include "modeling/robots/robot_description.hpp"
#include "tests/fuzz/fuzz_support.hpp"

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)srps::modeling::parseHandModel(std::string(srps::fuzz::asText(data, size)), "fuzz.yaml");
  } catch (const srps::modeling::RobotDescriptionError&) {
  }
  return 0;
}
