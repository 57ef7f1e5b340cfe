#include "apps/python/numpy_conversion.hpp"
#include "apps/python/python_bindings.hpp"

#include "carving/carve_model.hpp"
#include "perception/multiview_dataset.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <string>

namespace srps::python {
namespace {

// The leaves as a (nx, ny, nz) uint8 array, 1 where occupied: leaf (i, j, k) has its lower
// corner at origin + leaf_size · (i, j, k).
py::array_t<std::uint8_t> occupancyArray(const modeling::VoxelGrid& grid) {
  py::array_t<std::uint8_t> array({grid.nx, grid.ny, grid.nz});
  auto out = array.mutable_unchecked<3>();
  for (int i = 0; i < grid.nx; ++i)
    for (int j = 0; j < grid.ny; ++j)
      for (int k = 0; k < grid.nz; ++k) out(i, j, k) = grid.at(i, j, k) ? 1 : 0;
  return array;
}

}  // namespace

void bindCarving(py::module_& module) {
  py::register_exception<carving::CarvingError>(module, "CarvingError", module.attr("Error"));
  module.def(
      "carve",
      [](const std::filesystem::path& dataset_path, int resolution, bool photo, bool refine_cameras,
         bool all_views, int threads) {
        if (resolution < 2 || resolution > 4096)
          throw py::value_error("resolution must be in [2, 4096], not " +
                                std::to_string(resolution));
        if (threads < 0) throw py::value_error("threads must be 0 (one per core) or more");
        carving::CarveModelOptions options;
        options.resolution = resolution;
        options.photo = photo;
        options.refine_cameras = refine_cameras;
        options.all_views = all_views;
        options.threads = threads;
        const perception::MultiViewDataset dataset = perception::loadDataset(dataset_path);
        carving::CarvedModel model = [&] {
          py::gil_scoped_release release;
          return carving::carveModel(dataset, options);
        }();
        py::dict out;
        out["mesh"] = std::move(model.mesh);
        out["occupancy"] = occupancyArray(model.occupancy);
        out["leaf_size"] = model.occupancy.voxel_size;
        out["origin"] = model.occupancy.origin;
        out["occupied_leaves"] = model.occupiedLeaves();
        out["volume_m3"] = model.volumeM3();
        out["views_used"] = model.views_used;
        out["views_total"] = model.views_total;
        out["min_mesh_iou"] = model.min_mesh_iou;
        out["photo_hull"] = model.photo.has_value();
        out["timings"] = model.timings;
        out["warnings"] = model.warnings;
        return out;
      },
      py::arg("dataset"), py::arg("resolution") = 128, py::arg("photo") = false,
      py::arg("refine_cameras") = false, py::arg("all_views") = false, py::arg("threads") = 0,
      "Carves a multi-view data set folder (Middlebury, P matrices, OpenCV YAML, COLMAP, PMVS) "
      "as `srps carve` does: `resolution` leaves along the working volume's longest side, the "
      "photo hull too with photo=True. Returns the mesh (data set frame, m), the leaves and the "
      "measures of carve.json.");
}

}  // namespace srps::python
