#pragma once

#include "modeling/error.hpp"

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace srps::perception {

// An 8-bit colour image, 3 channels in OpenCV's order (blue, green, red), row-major,
// width*height*3 bytes. The pixel buffer is ours, so headers need no OpenCV.
struct ColorImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> bgr;

  ColorImage() = default;
  ColorImage(int w, int h, std::uint8_t fill = 0)
      : width(w),
        height(h),
        bgr(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3, fill) {}
  bool empty() const { return width <= 0 || height <= 0; }
  std::uint8_t* pixel(int x, int y) {
    return bgr.data() + (static_cast<std::size_t>(y) * width + x) * 3;
  }
  const std::uint8_t* pixel(int x, int y) const {
    return bgr.data() + (static_cast<std::size_t>(y) * width + x) * 3;
  }
};

// An image that cannot be encoded or written; the message starts with the path.
class ImageWriteError : public Error {
 public:
  using Error::Error;
};

// The image encoded in the format of `extension` (".png", ".jpg", ...). Throws ImageWriteError
// on an inconsistent buffer or an unknown format.
std::string encodeImage(const ColorImage& image, const std::string& extension = ".png");

// Encodes by the path's extension and writes the bytes atomically.
void saveImage(const ColorImage& image, const std::filesystem::path& path);

// Whether the file's extension is one of the image formats srps reads (PNG, JPEG, BMP, TIFF,
// PNM), ignoring case.
bool hasImageExtension(const std::filesystem::path& file);

// Area-averaged downscale (or bilinear upscale) to width × height.
ColorImage resizeImage(const ColorImage& image, int width, int height);

// Captions on pictures: a line of ASCII text (OpenCV's Hershey sans, anti-aliased) with its
// baseline's left end at (x, y), `height` pixels from baseline to cap, in `red, green, blue`;
// and a filled rectangle from (x0, y0) to (x1, y1) inclusive, blended with `alpha`. Both clip at
// the image's edges. textWidth is how wide drawText would write `text`.
void drawText(ColorImage& image, int x, int y, const std::string& text, double height,
              std::uint8_t red, std::uint8_t green, std::uint8_t blue);
int textWidth(const std::string& text, double height);
void fillRect(ColorImage& image, int x0, int y0, int x1, int y1, std::uint8_t red,
              std::uint8_t green, std::uint8_t blue, double alpha = 1.0);

}  // namespace srps::perception
