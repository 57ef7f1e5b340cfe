#pragma once

#include "modeling/geometry/mesh.hpp"

#include <filesystem>

namespace srps::app {

// The embedded default data of `srps demo` (DESIGN.md: "render a known mesh from a ring of
// known cameras"): an L-shaped block 6 cm on a side standing on the table z = 0, photographed by
// twelve calibrated 640×480 cameras (ten on a ring 35° above the table, two looking down steeply
// so that the notch shows). Writes `<folder>/<view>.png` (the rendered photographs), a camera
// YAML beside each, `<folder>/masks/<view>.png` (the exact silhouettes) and
// `<folder>/reference.ply` (the true solid, for `srps carve --reference`): a data set that
// `srps dataset-info` and `srps carve` read as any other.
struct DemoDataset {
  modeling::Mesh object;  // the true solid, for comparing the carved model with
  int views = 0;
};

DemoDataset writeDemoDataset(const std::filesystem::path& folder);

}  // namespace srps::app
