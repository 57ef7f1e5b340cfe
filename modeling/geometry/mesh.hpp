#pragma once

#include <Eigen/Geometry>

#include <cstddef>
#include <string>
#include <vector>

namespace srps::modeling {

// The largest vertex coordinate srps's geometry holds. Every query on a mesh (rays, closest
// points) runs in single precision through Embree, which traces rays only from origins within
// ±1.844e18 (FLT_LARGE in its ray.h) and asserts otherwise; readers refuse coordinates beyond it.
inline constexpr double kMaxMeshCoordinate = 1e18;

// The paper's B-Rep: an object is a set of flat triangles over shared vertices (§2).
// Triangles are wound counter-clockwise seen from outside once `orientOutward` has run.
struct Mesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;

  std::size_t vertexCount() const { return vertices.size(); }
  std::size_t triangleCount() const { return triangles.size(); }
  bool empty() const { return triangles.empty(); }

  const Eigen::Vector3d& corner(std::size_t triangle, int k) const {
    return vertices[static_cast<std::size_t>(triangles[triangle][k])];
  }
  // Un-normalised face normal: its length is twice the triangle's area.
  Eigen::Vector3d areaNormal(std::size_t triangle) const {
    return (corner(triangle, 1) - corner(triangle, 0))
        .cross(corner(triangle, 2) - corner(triangle, 0));
  }
};

// What makes a mesh's data unusable by srps's algorithms, or an empty string: the first triangle
// that refers to a vertex the mesh does not have ("triangle 3 refers to vertex 9 but the mesh has
// 8 vertices"), else the first vertex with a non-finite coordinate or one beyond
// kMaxMeshCoordinate ("vertex 2 has a non-finite coordinate (nan)"). The readers never produce
// such a mesh; one built in code (the Python module, a caller of the libraries) may be. The ray
// caster (and so every query and planner over a mesh), the collision world, the overlay renderer,
// saveMesh and the Python module's Mesh check with this first.
std::string meshDataProblem(const Mesh& mesh);

struct AlignedBox {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

}  // namespace srps::modeling
