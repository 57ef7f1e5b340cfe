#pragma once

#include "modeling/error.hpp"

#include "perception/camera.hpp"

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace srps::perception {

// An inconsistent or unreadable data set. The message names the file and, for text files, the
// line: "dinoR_par.txt:7: R is not a rotation: |R^T R - I| = 0.02, ...".
class DatasetError : public Error {
 public:
  using Error::Error;
};

enum class CameraFormat {
  middlebury,           // <name>_par.txt: a count, then "image k11..k33 r11..r33 t1 t2 t3" per line
  projection_matrices,  // <name>camera.txt: 3×4 matrices, 3 rows each, in the order of the images
  opencv_yaml,          // <stem>.yaml (or .yml) beside each <stem>.png/.jpg, see camera_yaml.hpp
  colmap_text,          // COLMAP's cameras.txt and images.txt, see colmap_dataset.hpp
  pmvs,  // txt/ or calib/ CONTOUR files, visualize/ images, silhouettes/, see pmvs_dataset.hpp
};

std::string_view formatName(CameraFormat format);

struct View {
  std::filesystem::path image;
  Camera camera;
  std::optional<std::filesystem::path> mask;  // masks/<image stem>.<png|...> when present
  bool mask_object_dark =
      false;  // the mask marks the object black (PMVS / Kolev silhouettes), not white
  // False when the data set lists its good-silhouette views (Middlebury's
  // *_good_silhouette_images.txt) and this one is not among them.
  bool good_silhouette = true;
};

struct MultiViewDataset {
  std::filesystem::path folder;
  CameraFormat format = CameraFormat::middlebury;
  std::filesystem::path camera_file;               // empty for opencv_yaml
  std::optional<std::filesystem::path> good_list;  // the good-silhouette list, when read
  std::vector<View> views;
};

// Loads a folder (or the camera file inside it). The format is detected from the folder's content,
// in this order: a COLMAP text model (cameras.txt and images.txt in the folder, sparse/ or
// sparse/0/); a PMVS layout (txt/ or calib/ of CONTOUR files); one *_par.txt file; one *camera.txt
// / *cameras.txt file of projection matrices, matched in name order with the images of images/ (or
// of the folder itself when it has no images/); *.yaml / *.yml cameras with the stem of an image
// (images without one are ignored). Image sizes are read from the image files. Every camera is
// validated (skew refused except for projection matrices, whose general form has it). Throws
// DatasetError on any inconsistency.
MultiViewDataset loadDataset(const std::filesystem::path& path);

// Width and height of a PNG or JPEG from its header (other formats are decoded), without applying
// EXIF orientation, so that they match the pixels the calibration saw. nullopt when unreadable.
std::optional<std::pair<int, int>> readImageSize(const std::filesystem::path& image);

}  // namespace srps::perception
