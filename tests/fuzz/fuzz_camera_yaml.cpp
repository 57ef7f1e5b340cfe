// An OpenCV YAML camera (perception/camera_yaml.hpp), read from a file.
#include "perception/camera_yaml.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = srps::fuzz::writeScratchFile("camera.yaml", srps::fuzz::asText(data, size));
  try {
    (void)srps::perception::readCameraYaml(path);
  } catch (const srps::perception::CameraFileError&) {
  }
  return 0;
}
