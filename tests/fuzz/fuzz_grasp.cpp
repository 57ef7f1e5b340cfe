// A grasp file or a planner's grasps file (DESIGN.md), read from a file as srps eval reads it:
// the best grasp, and the second one.
#include "grasping/evaluation/grasp_file.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = srps::fuzz::writeScratchFile("grasp.json", srps::fuzz::asText(data, size));
  for (const std::size_t index : {0, 1}) {
    try {
      (void)srps::grasping::readGraspFile(
          path, index == 0 ? std::nullopt : std::optional<std::size_t>(index));
    } catch (const srps::grasping::GraspFileError&) {
    }
  }
  return 0;
}
