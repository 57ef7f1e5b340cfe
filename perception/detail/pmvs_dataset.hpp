#pragma once

#include "perception/multiview_dataset.hpp"

#include <filesystem>
#include <optional>

namespace srps::perception {

// The folder of a PMVS / Kolev layout's camera files: txt/ or calib/ holding *.txt files that
// start with CONTOUR; nullopt when the folder has neither.
std::optional<std::filesystem::path> findPmvsCameras(const std::filesystem::path& folder);

// The PMVS layout (Furukawa's PMVS input, also Kolev's silhouette benchmarks): one camera file per
// view ("CONTOUR" and a 3×4 projection matrix), its image of the same stem in visualize/ or
// images/, and, when present, silhouettes/<stem>.pgm (or .png) where black is the object. Views
// in the camera files' name order. Throws DatasetError naming the file and line.
MultiViewDataset loadPmvsDataset(const std::filesystem::path& folder,
                                 const std::filesystem::path& cameras);

}  // namespace srps::perception
