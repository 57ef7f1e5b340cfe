// A multi-view data set's camera files (SRPS_FUZZ_DATASET: middlebury, projection_matrices, colmap
// or pmvs) in a folder whose images are real, through loadDataset as srps carve uses it. An input
// with two camera files holds both, separated by a line of "%%".
#include "perception/multiview_dataset.hpp"
#include "tests/fuzz/fuzz_support.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <array>
#include <cstdlib>
#include <string_view>

namespace {

struct Layout {
  std::array<const char*, 2> camera_files;  // nullptr when the format has one
  std::array<const char*, 2> images;        // 8×6 PNGs written once
};

#define SRPS_LAYOUT_middlebury                             \
  {                                                        \
    {"set_par.txt", nullptr}, { "view0.png", "view1.png" } \
  }
#define SRPS_LAYOUT_projection_matrices                                    \
  {                                                                        \
    {"setcamera.txt", nullptr}, { "images/view0.png", "images/view1.png" } \
  }
#define SRPS_LAYOUT_colmap                                                    \
  {                                                                           \
    {"cameras.txt", "images.txt"}, { "images/view0.png", "images/view1.png" } \
  }
#define SRPS_LAYOUT_pmvs                                 \
  {                                                      \
    {"txt/00000000.txt", "txt/00000001.txt"}, {          \
      "visualize/00000000.png", "visualize/00000001.png" \
    }                                                    \
  }
#define SRPS_LAYOUT_OF(name) SRPS_LAYOUT_##name
#define SRPS_LAYOUT(name) SRPS_LAYOUT_OF(name)

constexpr Layout kLayout = SRPS_LAYOUT(SRPS_FUZZ_DATASET);

void writeImages() {
  const cv::Mat image(6, 8, CV_8UC3, cv::Scalar(40, 90, 200));
  for (const char* name : kLayout.images) {
    const auto path = srps::fuzz::writeScratchFile(name, "");
    if (!cv::imwrite(path.string(), image)) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  writeImages();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::size_t files = kLayout.camera_files[1] == nullptr ? 1 : 2;
  const auto parts = srps::fuzz::splitParts(srps::fuzz::asText(data, size), files);
  for (std::size_t k = 0; k < files; ++k)
    srps::fuzz::writeScratchFile(kLayout.camera_files[k], parts[k]);
  try {
    (void)srps::perception::loadDataset(srps::fuzz::scratchFolder());
  } catch (const srps::perception::DatasetError&) {
  }
  return 0;
}
