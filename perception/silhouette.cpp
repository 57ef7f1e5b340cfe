#include "perception/silhouette.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <system_error>

namespace srps::perception {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& message) { throw SilhouetteError(message); }

// cv::imread logs a warning on stderr for a missing file; library code stays silent.
void requireFile(const fs::path& file, const char* what) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) fail(file.string() + ": " + what + " not found");
}

// Wraps our buffers without copying; the Mat must not outlive them.
cv::Mat view(const ColorImage& image) {
  return cv::Mat(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.bgr.data()));
}

Mask toMask(const cv::Mat& binary) {
  Mask mask;
  mask.width = binary.cols;
  mask.height = binary.rows;
  mask.pixels.resize(static_cast<std::size_t>(binary.cols) * binary.rows);
  for (int y = 0; y < binary.rows; ++y) {
    const std::uint8_t* row = binary.ptr<std::uint8_t>(y);
    for (int x = 0; x < binary.cols; ++x)
      mask.pixels[static_cast<std::size_t>(y) * binary.cols + x] = row[x] ? 255 : 0;
  }
  return mask;
}

cv::Mat disk(int radius) {
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1));
}

void checkImage(const ColorImage& image, const char* what) {
  if (image.width <= 0 || image.height <= 0 ||
      image.bgr.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    fail(std::string(what) + " has inconsistent size " + std::to_string(image.width) + "x" +
         std::to_string(image.height) + " for " + std::to_string(image.bgr.size()) + " bytes");
}

// Dilation then erosion with discs; OpenCV's default border value leaves the image edge neutral, so
// an object cut by the border stays cut rather than shrinking away from it.
cv::Mat applyMorphology(cv::Mat binary, const SilhouetteOptions& options) {
  if (options.dilate_px > 0) cv::dilate(binary, binary, disk(options.dilate_px));
  if (options.erode_px > 0) cv::erode(binary, binary, disk(options.erode_px));
  return binary;
}

cv::Mat thresholdBinary(const ColorImage& image, const SilhouetteOptions& options) {
  checkImage(image, "image");
  cv::Mat grey, binary;
  cv::cvtColor(view(image), grey, cv::COLOR_BGR2GRAY);
  // Matlab's im2bw keeps values strictly above the level, as cv::THRESH_BINARY does.
  cv::threshold(grey, binary, options.threshold * 255.0, 255, cv::THRESH_BINARY);
  return applyMorphology(binary, options);
}

}  // namespace

double Mask::fraction() const {
  if (pixels.empty()) return 0;
  const auto on =
      std::count_if(pixels.begin(), pixels.end(), [](std::uint8_t p) { return p != 0; });
  return static_cast<double>(on) / static_cast<double>(pixels.size());
}

std::vector<std::string> SilhouetteQuality::flags() const {
  std::vector<std::string> out;
  if (empty) out.emplace_back("empty");
  if (touches_border) out.emplace_back("touches_border");
  if (nearly_full) out.emplace_back("nearly_full");
  if (not_good) out.emplace_back("not_good");
  return out;
}

ColorImage loadColorImage(const fs::path& file) {
  requireFile(file, "image");
  cv::Mat decoded;
  try {
    // Orientation ignored: calibrations are of the sensor's pixel grid.
    decoded = cv::imread(file.string(), cv::IMREAD_COLOR | cv::IMREAD_IGNORE_ORIENTATION);
  } catch (const cv::Exception& e) {
    fail(file.string() + ": cannot read image: " + e.msg);
  }
  if (decoded.empty()) fail(file.string() + ": cannot read image");
  ColorImage image;
  image.width = decoded.cols;
  image.height = decoded.rows;
  image.bgr.resize(static_cast<std::size_t>(decoded.cols) * decoded.rows * 3);
  cv::Mat target = view(image);
  decoded.copyTo(target);
  return image;
}

Mask loadMask(const fs::path& file) {
  requireFile(file, "mask");
  cv::Mat decoded;
  try {
    decoded = cv::imread(file.string(), cv::IMREAD_GRAYSCALE | cv::IMREAD_IGNORE_ORIENTATION);
  } catch (const cv::Exception& e) {
    fail(file.string() + ": cannot read mask: " + e.msg);
  }
  if (decoded.empty()) fail(file.string() + ": cannot read mask");
  return toMask(decoded);
}

Mask thresholdSilhouette(const ColorImage& image, const SilhouetteOptions& options) {
  return toMask(thresholdBinary(image, options));
}

Mask backgroundSilhouette(const ColorImage& image, const ColorImage& background,
                          const SilhouetteOptions& options) {
  checkImage(image, "image");
  checkImage(background, "background image");
  if (image.width != background.width || image.height != background.height)
    fail("background image is " + std::to_string(background.width) + "x" +
         std::to_string(background.height) + " but the image is " + std::to_string(image.width) +
         "x" + std::to_string(image.height));
  cv::Mat diff;
  cv::absdiff(view(image), view(background), diff);
  // Largest channel difference: a colour change that keeps the brightness still counts.
  cv::Mat channels[3];
  cv::split(diff, channels);
  cv::Mat largest = cv::max(cv::max(channels[0], channels[1]), channels[2]);
  cv::Mat binary;
  cv::threshold(largest, binary, options.threshold * 255.0, 255, cv::THRESH_BINARY);
  return toMask(applyMorphology(binary, options));
}

Mask grabCutSilhouette(const ColorImage& image, const SilhouetteOptions& options) {
  const cv::Mat seed = thresholdBinary(image, options);
  const int object = cv::countNonZero(seed);
  // GrabCut needs samples of both models; without them the threshold answer stands.
  if (object == 0 || object == seed.rows * seed.cols) return toMask(seed);
  const int band = std::max(1, options.grabcut_band_px);
  cv::Mat sure_object, maybe_object_area;
  cv::erode(seed, sure_object, disk(band));
  cv::dilate(seed, maybe_object_area, disk(band));
  cv::Mat labels(seed.size(), CV_8U, cv::Scalar(cv::GC_BGD));
  labels.setTo(cv::GC_PR_BGD, maybe_object_area);
  labels.setTo(cv::GC_PR_FGD, seed);
  labels.setTo(cv::GC_FGD, sure_object);
  if (cv::countNonZero(labels == cv::GC_BGD) + cv::countNonZero(labels == cv::GC_PR_BGD) == 0)
    return toMask(seed);
  cv::Mat bgd_model, fgd_model;
  try {
    cv::grabCut(view(image), labels, cv::Rect(), bgd_model, fgd_model,
                std::max(1, options.grabcut_iterations), cv::GC_INIT_WITH_MASK);
  } catch (const cv::Exception& e) {
    fail("grabCut failed: " + e.msg);
  }
  cv::Mat result = (labels == cv::GC_FGD) | (labels == cv::GC_PR_FGD);
  return toMask(result);
}

SilhouetteQuality assessSilhouette(const Mask& mask, const SilhouetteOptions& options) {
  SilhouetteQuality quality;
  const double fraction = mask.fraction();
  quality.empty = fraction == 0;
  quality.nearly_full = fraction > options.nearly_full_fraction;
  for (int x = 0; x < mask.width && !quality.touches_border; ++x)
    quality.touches_border = mask.at(x, 0) || mask.at(x, mask.height - 1);
  for (int y = 0; y < mask.height && !quality.touches_border; ++y)
    quality.touches_border = mask.at(0, y) || mask.at(mask.width - 1, y);
  return quality;
}

Silhouette extractSilhouette(const View& view, const SilhouetteOptions& options) {
  Silhouette result;
  switch (options.method) {
    case SilhouetteMethod::given:
      if (!view.mask)
        fail(view.image.string() + ": no mask file for this view (expected masks/" +
             view.image.stem().string() + ".png)");
      result.mask = loadMask(*view.mask);
      if (view.mask_object_dark)
        for (auto& pixel : result.mask.pixels) pixel = pixel ? 0 : 255;
      break;
    case SilhouetteMethod::threshold:
      result.mask = thresholdSilhouette(loadColorImage(view.image), options);
      break;
    case SilhouetteMethod::background_subtraction:
      if (!options.background) fail("background subtraction needs a background image");
      result.mask = backgroundSilhouette(loadColorImage(view.image),
                                         loadColorImage(*options.background), options);
      break;
    case SilhouetteMethod::grabcut:
      result.mask = grabCutSilhouette(loadColorImage(view.image), options);
      break;
  }
  if (view.camera.width > 0 &&
      (result.mask.width != view.camera.width || result.mask.height != view.camera.height))
    fail((view.mask && options.method == SilhouetteMethod::given ? *view.mask : view.image)
             .string() +
         ": is " + std::to_string(result.mask.width) + "x" + std::to_string(result.mask.height) +
         " but the camera says " + std::to_string(view.camera.width) + "x" +
         std::to_string(view.camera.height));
  result.silhouette_fraction = result.mask.fraction();
  result.quality = assessSilhouette(result.mask, options);
  result.quality.not_good = !view.good_silhouette;
  return result;
}

}  // namespace srps::perception
