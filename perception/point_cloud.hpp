#pragma once

#include "modeling/error.hpp"

#include "modeling/geometry/mesh.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <vector>

namespace srps::perception {

// Points measured on surfaces (a scan, a depth image, samples of a carved model), in metres.
struct PointCloud {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d>
      normals;  // empty, or one unit normal per point, pointing out of the surface
  std::optional<Eigen::Vector3d> viewpoint;  // the sensor's position when the cloud is one scan
};

// An unreadable point cloud: the message names the file and what is wrong with it.
class PointCloudError : public Error {
 public:
  using Error::Error;
};

// Reads a PLY (the vertex element's x, y, z and, when present, nx, ny, nz; faces are ignored) or
// a PCD file (PCL's format; its VIEWPOINT becomes the viewpoint). A PLY scan is taken to be in
// its sensor's frame (viewpoint at the origin). Coordinates are multiplied by `scale` (0.001
// for millimetres). Throws PointCloudError for a missing, empty, malformed or non-finite cloud.
PointCloud loadPointCloud(const std::filesystem::path& path, double scale = 1.0);

// A mesh as a cloud: surface samples every `spacing` (modeling::sampleSurface) with their
// triangles' normals pointing out of the object (modeling::orientOutward). An open mesh that is
// one scan, given with its `scan_viewpoint`, has each normal turned towards the sensor instead,
// and the cloud keeps the viewpoint.
PointCloud cloudFromMesh(const modeling::Mesh& mesh, double spacing, std::uint32_t seed,
                         const std::optional<Eigen::Vector3d>& scan_viewpoint = std::nullopt);

}  // namespace srps::perception
