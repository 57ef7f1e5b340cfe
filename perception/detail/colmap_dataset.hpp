#pragma once

#include "perception/multiview_dataset.hpp"

#include <filesystem>
#include <optional>

namespace srps::perception {

// Where a folder keeps a COLMAP text model (cameras.txt and images.txt): the folder itself,
// sparse/ or sparse/0/; nullopt when it has none.
std::optional<std::filesystem::path> findColmapModel(const std::filesystem::path& folder);

// A COLMAP text model (https://colmap.github.io/format.html): cameras.txt ("CAMERA_ID MODEL WIDTH
// HEIGHT PARAMS…", models SIMPLE_PINHOLE, PINHOLE, SIMPLE_RADIAL, RADIAL, OPENCV and FULL_OPENCV
// with k4..k6 zero) and images.txt (two lines per image: "IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID
// NAME", world to camera, then its 2-D points, possibly empty), the images under `folder`/images/
// by NAME. COLMAP puts the centre of the top-left pixel at (0.5, 0.5), OpenCV and srps at (0, 0):
// the principal point is moved by half a pixel. Views in image id order. Throws DatasetError
// naming the file and line.
MultiViewDataset loadColmapDataset(const std::filesystem::path& folder,
                                   const std::filesystem::path& model);

}  // namespace srps::perception
