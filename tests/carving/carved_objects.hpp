#pragma once

// Known objects standing on a table at known poses, photographed by a ring of cameras and carved
// into a visual hull: inputs for recognition with the truth beside them (tests and benchmarks).

#include "carving/visual_hull.hpp"
#include "modeling/geometry/mesh_from_occupancy.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "tests/carving/synthetic_views.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace srps::carving::test {

// A pose that stands `mesh` (object frame) on the table z = 0 near the origin: a random turn
// about the vertical, upright or (every other draw) lying on a side, moved up to 4 cm sideways.
inline Eigen::Isometry3d restingPose(const modeling::Mesh& mesh, std::mt19937& random,
                                     bool on_side) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d tilt = Eigen::Matrix3d::Identity();
  if (on_side)
    tilt = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  pose.linear() = Eigen::AngleAxisd(2 * std::numbers::pi * unit(random), Eigen::Vector3d::UnitZ())
                      .toRotationMatrix() *
                  tilt;
  double lowest = std::numeric_limits<double>::infinity();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : mesh.vertices) {
    lowest = std::min(lowest, (pose.linear() * v).z());
    centre += pose.linear() * v;
  }
  centre /= static_cast<double>(mesh.vertices.size());
  pose.translation() = Eigen::Vector3d(-centre.x() + 0.08 * (unit(random) - 0.5),
                                       -centre.y() + 0.08 * (unit(random) - 0.5), -lowest);
  return pose;
}

// Twelve 640×480 cameras on a ring 0.7 m away and 35° above the table, and two looking down
// steeply, all at the point 8 cm above the table's origin.
inline std::vector<perception::Camera> tableRing() {
  std::vector<perception::Camera> cameras;
  const Eigen::Vector3d target(0, 0, 0.08);
  for (int i = 0; i < 12; ++i) {
    const double a = 2 * std::numbers::pi * i / 12, e = 35.0 * std::numbers::pi / 180;
    cameras.push_back(lookAt(target + 0.7 * Eigen::Vector3d(std::cos(a) * std::cos(e),
                                                            std::sin(a) * std::cos(e), std::sin(e)),
                             target, 700, 640, 480));
  }
  for (const double a : {0.3, 3.4})
    cameras.push_back(
        lookAt(target + 0.7 * Eigen::Vector3d(0.3 * std::cos(a), 0.3 * std::sin(a), 0.95), target,
               700, 640, 480));
  return cameras;
}

// The visual hull of `placed` (world frame) from the ring, over the table's working volume
// (z ≥ 0: the table closes the hull's bottom), as a closed mesh.
inline modeling::Mesh carvedOnTable(const modeling::Mesh& placed, int resolution) {
  const std::vector<CarvingView> views = renderViews(placed, tableRing());
  const LeafLattice lattice = makeLattice(
      modeling::AlignedBox{Eigen::Vector3d(-0.2, -0.2, 0.0), Eigen::Vector3d(0.2, 0.2, 0.3)},
      resolution);
  const VisualHull hull = carveVisualHull(views, lattice);
  modeling::OccupancyMeshOptions options;
  options.target_triangles = 8000;
  options.largest_component_only = true;
  return modeling::meshFromOccupancy(hull.occupancy, options);
}

}  // namespace srps::carving::test
