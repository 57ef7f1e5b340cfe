#pragma once

// Pose errors and agreement with a scan for recognition tests and benchmarks, computed here by
// brute force over a hash grid and by ray casting (independent of PCL and of the code under test).

#include "modeling/geometry/mesh.hpp"
#include "modeling/geometry/ray_caster.hpp"
#include "perception/point_cloud.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <vector>

namespace srps::test {

// Nearest-neighbour queries among fixed points through a uniform hash grid of `cell`.
class PointGrid {
 public:
  PointGrid(std::vector<Eigen::Vector3d> points, double cell)
      : points_(std::move(points)), cell_(cell) {
    for (std::size_t i = 0; i < points_.size(); ++i) cells_[key(cellOf(points_[i]))].push_back(i);
  }
  bool anyWithin(const Eigen::Vector3d& q, double radius) const {
    return nearest(q, radius) <= radius;
  }
  // Distance to the nearest point, searching rings of cells outward up to `reach`; infinity when
  // there is none that near.
  double nearest(const Eigen::Vector3d& q, double reach) const {
    const Eigen::Vector3i c = cellOf(q);
    const int rings = static_cast<int>(std::ceil(reach / cell_));
    double best = std::numeric_limits<double>::infinity();
    for (int dx = -rings; dx <= rings; ++dx)
      for (int dy = -rings; dy <= rings; ++dy)
        for (int dz = -rings; dz <= rings; ++dz) {
          const auto found = cells_.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (found == cells_.end()) continue;
          for (const std::size_t i : found->second) best = std::min(best, (points_[i] - q).norm());
        }
    return best;
  }

 private:
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const {
    return (p / cell_).array().floor().cast<int>();
  }
  static long long key(const Eigen::Vector3i& c) {
    return (static_cast<long long>(c.x()) * 73856093LL) ^
           (static_cast<long long>(c.y()) * 19349663LL) ^
           (static_cast<long long>(c.z()) * 83492791LL);
  }
  std::vector<Eigen::Vector3d> points_;
  double cell_;
  std::unordered_map<long long, std::vector<std::size_t>> cells_;
};

// The symmetric average distance ADD-S (Hodaň et al. 2016, used by the BOP benchmark): the mean,
// over the object's vertices placed by the estimate, of the distance to the nearest vertex placed
// by the truth. An object symmetric under some turn scores the same for either pose.
inline double addS(const modeling::Mesh& mesh, const Eigen::Isometry3d& estimate,
                   const Eigen::Isometry3d& truth) {
  std::vector<Eigen::Vector3d> placed;
  for (const Eigen::Vector3d& v : mesh.vertices) placed.push_back(truth * v);
  const PointGrid grid(placed, 0.005);
  double sum = 0.0;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    const Eigen::Vector3d p = estimate * v;
    double distance = grid.nearest(p, 0.02);
    for (double reach = 0.05; !std::isfinite(distance); reach *= 2)
      distance = grid.nearest(p, reach);
    sum += distance;
  }
  return sum / static_cast<double>(mesh.vertices.size());
}

// Where the placed model's vertices stand against the scan. A vertex is seen when its normal
// (from the model file) faces the scanner at the origin and the line of sight from `radius` in
// front of it to the scanner crosses neither the model nor the scanned scene (another object in
// front hides it). `near` counts seen vertices within `radius` of a scene vertex; `covered`
// counts seen vertices that have scan data within 10 mm at all (the scanner leaves holes).
struct ScanAgreement {
  std::size_t seen = 0, near = 0, covered = 0, near_and_covered = 0;
};

inline ScanAgreement agreementWithScan(const perception::PointCloud& model,
                                       const modeling::Mesh& model_mesh,
                                       const Eigen::Isometry3d& pose, const modeling::Mesh& scene,
                                       double radius) {
  modeling::Mesh placed = model_mesh;
  for (Eigen::Vector3d& v : placed.vertices) v = pose * v;
  const modeling::RayCaster model_caster(placed), scene_caster(scene);
  const PointGrid grid(scene.vertices, radius);
  ScanAgreement agreement;
  for (std::size_t i = 0; i < model.points.size(); ++i) {
    const Eigen::Vector3d p = pose * model.points[i];
    if ((pose.linear() * model.normals[i]).dot(-p) <= 0.0) continue;
    const Eigen::Vector3d start = p + radius * (-p).normalized();
    if (model_caster.firstHit(start, -start, start.norm()) ||
        scene_caster.firstHit(start, -start, start.norm()))
      continue;
    ++agreement.seen;
    const bool near = grid.anyWithin(p, radius), covered = grid.anyWithin(p, 0.010);
    agreement.near += near;
    agreement.covered += covered;
    agreement.near_and_covered += near && covered;
  }
  return agreement;
}

}  // namespace srps::test
