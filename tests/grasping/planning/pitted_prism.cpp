#include "tests/grasping/planning/pitted_prism.hpp"

#include "modeling/geometry/mesh_topology.hpp"

#include <cmath>
#include <numbers>

namespace srps::grasping::test {
namespace {

// The prism's six corners (bottom 0-2, top 3-5) and its two end triangles; returns its height.
double addPrismEnds(modeling::Mesh& mesh, double inradius) {
  const double pi = std::numbers::pi;
  // Square side faces, so that the four faces of each pit slope alike and a fingertip pushed in
  // along the axis touches all four at once.
  const double height = 2.0 * std::sqrt(3.0) * inradius;
  // Cross-section corners half-way between the face normals, at the circumradius 2·inradius.
  for (int level = 0; level < 2; ++level)
    for (int k = 0; k < 3; ++k) {
      const double angle = 2.0 * pi * k / 3.0 + pi / 3.0;
      mesh.vertices.emplace_back(2.0 * inradius * std::cos(angle), 2.0 * inradius * std::sin(angle),
                                 level * height);
    }
  mesh.triangles.emplace_back(0, 2, 1);  // bottom
  mesh.triangles.emplace_back(3, 4, 5);  // top
  return height;
}

}  // namespace

modeling::Mesh makePittedPrism(double inradius, double pit_depth) {
  modeling::Mesh mesh;
  const double pi = std::numbers::pi;
  const double height = addPrismEnds(mesh, inradius);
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

modeling::Mesh makeSlottedPrism(double inradius, double slot_depth, double slot_half_height) {
  modeling::Mesh mesh;
  const double pi = std::numbers::pi;
  const double height = addPrismEnds(mesh, inradius);
  const double inset = 0.1;  // of the face's width, at either end of the slot
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 2) % 3, b = k;
    const double angle = 2.0 * pi * k / 3.0;
    const Eigen::Vector3d normal(std::cos(angle), std::sin(angle), 0.0);
    const Eigen::Vector3d origin = mesh.vertices[static_cast<std::size_t>(a)];
    const Eigen::Vector3d along = mesh.vertices[static_cast<std::size_t>(b)] - origin;
    const auto onFace = [&](double s, double z) {
      return Eigen::Vector3d(origin + s * along + Eigen::Vector3d(0, 0, z));
    };
    // The slot's rim, counter-clockwise seen from outside, then the apex at its middle.
    const int rim = static_cast<int>(mesh.vertices.size());
    const double low = 0.5 * height - slot_half_height, high = 0.5 * height + slot_half_height;
    mesh.vertices.push_back(onFace(inset, low));
    mesh.vertices.push_back(onFace(1.0 - inset, low));
    mesh.vertices.push_back(onFace(1.0 - inset, high));
    mesh.vertices.push_back(onFace(inset, high));
    const int apex = static_cast<int>(mesh.vertices.size());
    mesh.vertices.push_back(onFace(0.5, 0.5 * height) - slot_depth * normal);
    for (int i = 0; i < 4; ++i) mesh.triangles.emplace_back(apex, rim + i, rim + (i + 1) % 4);
    // The face around the slot: each side of the face's square with the rim's side facing it.
    const int outer[4] = {a, b, b + 3, a + 3};
    for (int i = 0; i < 4; ++i) {
      const int j = (i + 1) % 4;
      mesh.triangles.emplace_back(outer[i], outer[j], rim + j);
      mesh.triangles.emplace_back(outer[i], rim + j, rim + i);
    }
  }
  modeling::orientOutward(mesh);
  return mesh;
}

}  // namespace srps::grasping::test
