#include "carving/face_observation.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace srps::carving {

std::vector<bool> observedFaces(const modeling::Mesh& mesh, const modeling::VoxelGrid& occupancy,
                                const LeafLattice& lattice, const std::vector<LeafColour>& colours,
                                const std::vector<Eigen::Vector3d>& camera_centres, int min_views) {
  std::unordered_map<std::size_t, const std::vector<std::uint16_t>*> seen_by;
  seen_by.reserve(colours.size());
  for (const LeafColour& colour : colours) seen_by.emplace(colour.leaf, &colour.views);
  const Eigen::Vector3d origin = lattice.box().min;
  // A smoothed triangle lies between several leaves: the surface leaves within 1.5 leaves of it.
  const double reach = 2.25 * lattice.leaf_size * lattice.leaf_size;
  std::vector<bool> observed(mesh.triangleCount(), false);
  std::vector<std::uint16_t> views;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const Eigen::Vector3d a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
    const Eigen::Vector3d centroid = (a + b + c) / 3, normal = (b - a).cross(c - a);
    const Eigen::Vector3d q = (centroid - origin) / lattice.leaf_size;
    const int ci = static_cast<int>(std::floor(q.x())), cj = static_cast<int>(std::floor(q.y())),
              ck = static_cast<int>(std::floor(q.z()));
    views.clear();
    for (int k = ck - 2; k <= ck + 2; ++k)
      for (int j = cj - 2; j <= cj + 2; ++j)
        for (int i = ci - 2; i <= ci + 2; ++i) {
          if (!occupancy.at(i, j, k) ||
              (lattice.leafCentre(i, j, k) - centroid).squaredNorm() > reach)
            continue;
          const auto found = seen_by.find(
              static_cast<std::size_t>(i) +
              static_cast<std::size_t>(occupancy.nx) *
                  (static_cast<std::size_t>(j) +
                   static_cast<std::size_t>(occupancy.ny) * static_cast<std::size_t>(k)));
          if (found != seen_by.end())
            views.insert(views.end(), found->second->begin(), found->second->end());
        }
    std::sort(views.begin(), views.end());
    views.erase(std::unique(views.begin(), views.end()), views.end());
    int facing = 0;
    for (const std::uint16_t v : views)
      facing += v < camera_centres.size() && normal.dot(camera_centres[v] - centroid) > 0;
    observed[t] = facing >= min_views;
  }
  return observed;
}

double unobservedAreaShare(const modeling::Mesh& mesh, const std::vector<bool>& observed) {
  double total = 0.0, unobserved = 0.0;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const double area =
        0.5 *
        (mesh.corner(t, 1) - mesh.corner(t, 0)).cross(mesh.corner(t, 2) - mesh.corner(t, 0)).norm();
    total += area;
    if (t >= observed.size() || !observed[t]) unobserved += area;
  }
  return total > 0 ? unobserved / total : 0.0;
}

}  // namespace srps::carving
