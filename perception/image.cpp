#include "perception/image.hpp"

#include "modeling/ascii_case.hpp"
#include "modeling/atomic_file.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace srps::perception {

namespace {

void checkBuffer(const ColorImage& image, const std::string& what) {
  if (image.width <= 0 || image.height <= 0 ||
      image.bgr.size() !=
          static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3)
    throw ImageWriteError(what + ": image has inconsistent size " + std::to_string(image.width) +
                          "x" + std::to_string(image.height) + " for " +
                          std::to_string(image.bgr.size()) + " bytes");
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

bool hasImageExtension(const std::filesystem::path& file) {
  static const std::set<std::string> known{".png",  ".jpg", ".jpeg", ".bmp", ".tif",
                                           ".tiff", ".ppm", ".pgm",  ".pbm"};
  return known.count(modeling::asciiLower(file.extension().string())) > 0;
}

ColorImage resizeImage(const ColorImage& image, int width, int height) {
  checkBuffer(image, "resize");
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("resizeImage: target size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is not positive");
  ColorImage out(width, height);
  cv::Mat target = wrap(out);
  const bool shrinking = width < image.width && height < image.height;
  cv::resize(wrap(image), target, cv::Size(width, height), 0, 0,
             shrinking ? cv::INTER_AREA : cv::INTER_LINEAR);
  return out;
}

namespace {

// Hershey's simplex font is about 21 units from baseline to cap at scale 1... in pixels, 22.
constexpr double kCapPerScale = 22.0;

}  // namespace

void drawText(ColorImage& image, int x, int y, const std::string& text, double height,
              std::uint8_t red, std::uint8_t green, std::uint8_t blue) {
  if (image.empty() || text.empty() || !(height > 0.0)) return;
  cv::Mat target = wrap(image);
  const double scale = height / kCapPerScale;
  const int thickness = std::max(1, static_cast<int>(std::lround(height / 10.0)));
  cv::putText(target, text, cv::Point(x, y), cv::FONT_HERSHEY_SIMPLEX, scale,
              cv::Scalar(blue, green, red), thickness, cv::LINE_AA);
}

int textWidth(const std::string& text, double height) {
  int baseline = 0;
  const double scale = height / kCapPerScale;
  const int thickness = std::max(1, static_cast<int>(std::lround(height / 10.0)));
  return cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, thickness, &baseline).width;
}

void fillRect(ColorImage& image, int x0, int y0, int x1, int y1, std::uint8_t red,
              std::uint8_t green, std::uint8_t blue, double alpha) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, image.width - 1);
  y1 = std::min(y1, image.height - 1);
  const std::uint8_t colour[3] = {blue, green, red};
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      for (int c = 0; c < 3; ++c)
        p[c] = static_cast<std::uint8_t>(std::lround((1.0 - alpha) * p[c] + alpha * colour[c]));
    }
}

}  // namespace srps::perception
