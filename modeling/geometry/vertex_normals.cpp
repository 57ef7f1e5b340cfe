#include "modeling/geometry/vertex_normals.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace srps::modeling {

std::vector<Eigen::Vector3d> areaWeightedVertexNormals(const Mesh& mesh) {
  std::vector<Eigen::Vector3d> normals(mesh.vertices.size(), Eigen::Vector3d::Zero());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    // areaNormal has length 2·area along the unit normal: half of it is area × unit normal.
    const Eigen::Vector3d weighted = 0.5 * mesh.areaNormal(t);
    for (int k = 0; k < 3; ++k) normals[static_cast<std::size_t>(mesh.triangles[t][k])] += weighted;
  }
  return normals;
}

namespace {

void checkTriangle(const Mesh& mesh, int triangle) {
  if (triangle < 0 || static_cast<std::size_t>(triangle) >= mesh.triangles.size())
    throw std::out_of_range("interpolatedNormal: triangle index " + std::to_string(triangle) +
                            " outside the mesh of " + std::to_string(mesh.triangles.size()) +
                            " triangles");
}

Eigen::Vector3d blend(const Mesh& mesh, int triangle, const Eigen::Vector3d& barycentric,
                      const Eigen::Vector3d& n0, const Eigen::Vector3d& n1,
                      const Eigen::Vector3d& n2) {
  const Eigen::Vector3d s = barycentric[0] * n0 + barycentric[1] * n1 + barycentric[2] * n2;
  const double length = s.norm();
  if (length > 0.0 && std::isfinite(length)) return s / length;
  return mesh.areaNormal(static_cast<std::size_t>(triangle)).normalized();
}

}  // namespace

Eigen::Vector3d interpolatedNormal(const Mesh& mesh,
                                   const std::vector<Eigen::Vector3d>& vertex_normals, int triangle,
                                   const Eigen::Vector3d& barycentric) {
  checkTriangle(mesh, triangle);
  if (vertex_normals.size() != mesh.vertices.size())
    throw std::invalid_argument("interpolatedNormal: vertex normals do not belong to this mesh");
  const auto& tri = mesh.triangles[static_cast<std::size_t>(triangle)];
  return blend(mesh, triangle, barycentric, vertex_normals[static_cast<std::size_t>(tri[0])],
               vertex_normals[static_cast<std::size_t>(tri[1])],
               vertex_normals[static_cast<std::size_t>(tri[2])]);
}

Eigen::Vector3d interpolatedNormal(const Mesh& mesh, const CornerNormals& corner_normals,
                                   int triangle, const Eigen::Vector3d& barycentric) {
  checkTriangle(mesh, triangle);
  if (corner_normals.size() != mesh.triangles.size())
    throw std::invalid_argument("interpolatedNormal: corner normals do not belong to this mesh");
  const auto& n = corner_normals[static_cast<std::size_t>(triangle)];
  return blend(mesh, triangle, barycentric, n[0], n[1], n[2]);
}

CornerNormals creasedCornerNormals(const Mesh& mesh, double crease_angle) {
  const std::size_t nv = mesh.vertices.size(), nt = mesh.triangles.size();
  std::vector<Eigen::Vector3d> unit(nt), weighted(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    weighted[t] = 0.5 * mesh.areaNormal(t);
    const double length = weighted[t].norm();
    unit[t] = length > 0.0 ? Eigen::Vector3d(weighted[t] / length) : Eigen::Vector3d::Zero();
  }
  std::vector<std::size_t> start(nv + 1, 0);
  for (const auto& tri : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++start[static_cast<std::size_t>(tri[k]) + 1];
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<std::size_t> fan(start[nv]), fill(start.begin(), start.end() - 1);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) fan[fill[static_cast<std::size_t>(mesh.triangles[t][k])]++] = t;

  const double min_cos = std::cos(crease_angle);
  CornerNormals corners(nt);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const auto v = static_cast<std::size_t>(mesh.triangles[t][k]);
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::size_t i = start[v]; i < start[v + 1]; ++i)
        if (fan[i] == t || unit[fan[i]].dot(unit[t]) >= min_cos) sum += weighted[fan[i]];
      corners[t][static_cast<std::size_t>(k)] = sum;
    }
  return corners;
}

}  // namespace srps::modeling
