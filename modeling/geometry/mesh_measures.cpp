#include "modeling/geometry/mesh_measures.hpp"

#include <limits>

namespace srps::modeling {

double surfaceArea(const Mesh& mesh) {
  double area = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) area += mesh.areaNormal(t).norm();
  return 0.5 * area;
}

double signedVolumeTerm(const Mesh& mesh, std::size_t triangle, const Eigen::Vector3d& apex) {
  const Eigen::Vector3d a = mesh.corner(triangle, 0) - apex, b = mesh.corner(triangle, 1) - apex,
                        c = mesh.corner(triangle, 2) - apex;
  return a.dot(b.cross(c)) / 6.0;
}

double signedVolume(const Mesh& mesh) {
  // Relative to the first vertex rather than the world origin: far from the origin the
  // tetrahedra's volumes would cancel catastrophically.
  if (mesh.triangles.empty()) return 0.0;
  const Eigen::Vector3d apex = mesh.corner(0, 0);
  double volume = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) volume += signedVolumeTerm(mesh, t, apex);
  return volume;
}

std::optional<Eigen::Vector3d> volumeCentroid(const Mesh& mesh) {
  if (mesh.triangles.empty()) return std::nullopt;
  const Eigen::Vector3d apex = mesh.corner(0, 0);
  double volume = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    // A tetrahedron's centroid is the mean of its four corners.
    const double v = signedVolumeTerm(mesh, t, apex);
    volume += v;
    moment += v * (apex + mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)) / 4.0;
  }
  if (!(volume > 0.0)) return std::nullopt;
  return moment / volume;
}

AlignedBox boundingBox(const Mesh& mesh) {
  if (mesh.triangles.empty()) return {};
  AlignedBox box{Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()),
                 Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity())};
  for (const auto& tri : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& v = mesh.vertices[static_cast<std::size_t>(tri[k])];
      box.min = box.min.cwiseMin(v);
      box.max = box.max.cwiseMax(v);
    }
  return box;
}

}  // namespace srps::modeling
