#include "modeling/geometry/mesh.hpp"

#include "modeling/geometry/detail/mesh_formats.hpp"

namespace srps::modeling {

std::string meshDataProblem(const Mesh& mesh) {
  const std::size_t vertex_count = mesh.vertices.size();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int index = mesh.triangles[t][k];
      if (index < 0 || static_cast<std::size_t>(index) >= vertex_count)
        return "triangle " + std::to_string(t) + " refers to vertex " + std::to_string(index) +
               " but the mesh has " + std::to_string(vertex_count) + " vertices";
    }
  for (std::size_t v = 0; v < vertex_count; ++v)
    if (const std::string defect = detail::coordinateDefect(mesh.vertices[v]); !defect.empty())
      return "vertex " + std::to_string(v) + " has " + defect;
  return {};
}

}  // namespace srps::modeling
