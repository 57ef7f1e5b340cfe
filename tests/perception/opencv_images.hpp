#pragma once

// Our image types to and from OpenCV's, for tests that draw their scenes with OpenCV (a path
// independent of the code under test).

#include "perception/image.hpp"
#include "perception/silhouette.hpp"

#include <opencv2/core.hpp>

namespace srps::test {

// Copied row by row, so a view into a larger image works too.
inline perception::ColorImage fromMat(const cv::Mat& bgr) {
  perception::ColorImage image(bgr.cols, bgr.rows);
  cv::Mat target(bgr.rows, bgr.cols, CV_8UC3, image.bgr.data());
  bgr.copyTo(target);
  return image;
}

// A mask of an 8-bit, one-channel image (non-zero: object).
inline perception::Mask maskFromMat(const cv::Mat& binary) {
  perception::Mask mask;
  mask.width = binary.cols;
  mask.height = binary.rows;
  for (int y = 0; y < binary.rows; ++y)
    for (int x = 0; x < binary.cols; ++x)
      mask.pixels.push_back(binary.at<std::uint8_t>(y, x) ? 255 : 0);
  return mask;
}

// Intersection over union of a mask with a reference drawn by OpenCV.
inline double iou(const perception::Mask& mask, const cv::Mat& truth) {
  long both = 0, either = 0;
  for (int y = 0; y < truth.rows; ++y)
    for (int x = 0; x < truth.cols; ++x) {
      const bool a = mask.at(x, y), b = truth.at<std::uint8_t>(y, x) != 0;
      both += a && b;
      either += a || b;
    }
  return either ? static_cast<double>(both) / static_cast<double>(either) : 1.0;
}

}  // namespace srps::test
