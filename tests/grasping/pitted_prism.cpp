#include "tests/grasping/pitted_prism.hpp"

#include "modeling/geometry/mesh_topology.hpp"

#include <cmath>
#include <numbers>

namespace srps::grasping::test {

modeling::Mesh makePittedPrism(double inradius, double pit_depth) {
  modeling::Mesh mesh;
  const double pi = std::numbers::pi;
  // Square side faces, so that the four faces of each pit slope alike and a fingertip pushed in
  // along the axis touches all four at once.
  const double height = 2.0 * std::sqrt(3.0) * inradius;
  // Cross-section corners half-way between the face normals, at the circumradius 2·inradius.
  for (int level = 0; level < 2; ++level)
    for (int k = 0; k < 3; ++k) {
      const double angle = 2.0 * pi * k / 3.0 + pi / 3.0;
      mesh.vertices.emplace_back(2.0 * inradius * std::cos(angle), 2.0 * inradius * std::sin(angle), level * height);
    }
  mesh.triangles.emplace_back(0, 2, 1);  // bottom
  mesh.triangles.emplace_back(3, 4, 5);  // top
  for (int k = 0; k < 3; ++k) {
    // Face k lies between corners k−1 and k, its normal at angle 2πk/3.
    const int a = (k + 2) % 3, b = k;
    const double angle = 2.0 * pi * k / 3.0;
    const Eigen::Vector3d normal(std::cos(angle), std::sin(angle), 0.0);
    const int apex = static_cast<int>(mesh.vertices.size());
    mesh.vertices.push_back((inradius - pit_depth) * normal + Eigen::Vector3d(0, 0, 0.5 * height));
    const int ring[4] = {a, b, b + 3, a + 3};
    for (int i = 0; i < 4; ++i) mesh.triangles.emplace_back(apex, ring[i], ring[(i + 1) % 4]);
  }
  modeling::orientOutward(mesh);
  return mesh;
}

}  // namespace srps::grasping::test
