#include "perception/image.hpp"

#include "modeling/atomic_file.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace srps::perception {

namespace {

void checkBuffer(const ColorImage& image, const std::string& what) {
  if (image.width <= 0 || image.height <= 0 ||
      image.bgr.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3)
    throw ImageWriteError(what + ": image has inconsistent size " + std::to_string(image.width) + "x" +
                          std::to_string(image.height) + " for " + std::to_string(image.bgr.size()) + " bytes");
}

cv::Mat wrap(const ColorImage& image) {
  return cv::Mat(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.bgr.data()));
}

}  // namespace

std::string encodeImage(const ColorImage& image, const std::string& extension) {
  checkBuffer(image, extension);
  std::vector<uchar> bytes;
  bool ok = false;
  try {
    ok = cv::imencode(extension, wrap(image), bytes);
  } catch (const cv::Exception& e) {
    throw ImageWriteError(extension + ": cannot encode image: " + e.msg);
  }
  if (!ok) throw ImageWriteError(extension + ": cannot encode image in this format");
  return std::string(bytes.begin(), bytes.end());
}

void saveImage(const ColorImage& image, const std::filesystem::path& path) {
  std::string bytes;
  try {
    bytes = encodeImage(image, path.extension().string());
  } catch (const ImageWriteError& e) {
    throw ImageWriteError(path.string() + ": " + e.what());
  }
  modeling::writeFileAtomically(path, bytes);
}

ColorImage resizeImage(const ColorImage& image, int width, int height) {
  checkBuffer(image, "resize");
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("resizeImage: target size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is not positive");
  ColorImage out(width, height);
  cv::Mat target = wrap(out);
  const bool shrinking = width < image.width && height < image.height;
  cv::resize(wrap(image), target, cv::Size(width, height), 0, 0, shrinking ? cv::INTER_AREA : cv::INTER_LINEAR);
  return out;
}

}  // namespace srps::perception
