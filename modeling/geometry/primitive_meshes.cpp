#include "modeling/geometry/primitive_meshes.hpp"

#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace srps::modeling {

Mesh makeBox(const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  VoxelGrid grid(1, 1, 1, 1.0, Eigen::Vector3d::Zero());
  grid.set(0, 0, 0, true);
  Mesh mesh = makeVoxelSurface(grid);
  const Eigen::Vector3d size = max - min;
  for (auto& v : mesh.vertices) v = min + v.cwiseProduct(size);
  return mesh;
}

Mesh makeIcosphere(const Eigen::Vector3d& centre, double radius, int subdivisions) {
  if (radius <= 0.0 || subdivisions < 0 || subdivisions > 9)
    throw std::invalid_argument("makeIcosphere: radius must be positive and subdivisions in 0..9");
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  Mesh mesh;
  mesh.vertices = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                   {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (auto& v : mesh.vertices) v.normalize();
  mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> midpoint;
    auto middle = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto [it, inserted] = midpoint.try_emplace(key, static_cast<int>(mesh.vertices.size()));
      if (inserted) mesh.vertices.push_back((mesh.vertices[a] + mesh.vertices[b]).normalized());
      return it->second;
    };
    std::vector<Eigen::Vector3i> finer;
    finer.reserve(mesh.triangles.size() * 4);
    for (const auto& tri : mesh.triangles) {
      const int ab = middle(tri[0], tri[1]), bc = middle(tri[1], tri[2]),
                ca = middle(tri[2], tri[0]);
      finer.emplace_back(tri[0], ab, ca);
      finer.emplace_back(tri[1], bc, ab);
      finer.emplace_back(tri[2], ca, bc);
      finer.emplace_back(ab, bc, ca);
    }
    mesh.triangles = std::move(finer);
  }
  for (auto& v : mesh.vertices) v = centre + radius * v;
  return mesh;
}

VoxelGrid::VoxelGrid(int nx_, int ny_, int nz_, double size, const Eigen::Vector3d& origin_)
    : nx(nx_), ny(ny_), nz(nz_), voxel_size(size), origin(origin_) {
  if (nx <= 0 || ny <= 0 || nz <= 0 || !(size > 0.0))
    throw std::invalid_argument("VoxelGrid: dimensions and voxel size must be positive");
  occupied.assign(static_cast<std::size_t>(nx) * ny * nz, false);
}

void VoxelGrid::set(int i, int j, int k, bool value) {
  if (i < 0 || j < 0 || k < 0 || i >= nx || j >= ny || k >= nz)
    throw std::out_of_range("VoxelGrid::set: voxel outside the grid");
  occupied[static_cast<std::size_t>(i + nx * (j + ny * k))] = value;
}

Mesh makeVoxelSurface(const VoxelGrid& grid) {
  Mesh mesh;
  std::unordered_map<long long, int> vertex_of_corner;
  const long long sx = grid.nx + 1, sy = grid.ny + 1;
  auto corner = [&](int i, int j, int k) {
    const long long key = i + sx * (j + sy * k);
    auto [it, inserted] = vertex_of_corner.try_emplace(key, static_cast<int>(mesh.vertices.size()));
    if (inserted) mesh.vertices.push_back(grid.origin + grid.voxel_size * Eigen::Vector3d(i, j, k));
    return it->second;
  };
  // For a face of voxel (i,j,k) towards axis `a` in direction `s`, the four corners in the order
  // that winds counter-clockwise seen from outside.
  for (int k = 0; k < grid.nz; ++k)
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i) {
        if (!grid.at(i, j, k)) continue;
        for (int axis = 0; axis < 3; ++axis)
          for (int side = 0; side < 2; ++side) {
            std::array<int, 3> n{i, j, k};
            n[axis] += side ? 1 : -1;
            if (grid.at(n[0], n[1], n[2])) continue;
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            std::array<std::array<int, 3>, 4> quad;
            // (u, v, axis) is right-handed, so u→v counter-clockwise faces +axis.
            const std::array<std::array<int, 2>, 4> uv =
                side ? std::array<std::array<int, 2>, 4>{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}
                     : std::array<std::array<int, 2>, 4>{{{0, 0}, {0, 1}, {1, 1}, {1, 0}}};
            for (int c = 0; c < 4; ++c) {
              std::array<int, 3> p{i, j, k};
              p[axis] += side;
              p[u] += uv[c][0];
              p[v] += uv[c][1];
              quad[c] = p;
            }
            const int q0 = corner(quad[0][0], quad[0][1], quad[0][2]);
            const int q1 = corner(quad[1][0], quad[1][1], quad[1][2]);
            const int q2 = corner(quad[2][0], quad[2][1], quad[2][2]);
            const int q3 = corner(quad[3][0], quad[3][1], quad[3][2]);
            mesh.triangles.emplace_back(q0, q1, q2);
            mesh.triangles.emplace_back(q0, q2, q3);
          }
      }
  return mesh;
}

std::size_t voxelSurfaceTriangleCount(const VoxelGrid& grid) {
  std::size_t faces = 0;
  for (int k = 0; k < grid.nz; ++k)
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i) {
        if (!grid.at(i, j, k)) continue;
        faces += !grid.at(i - 1, j, k) + !grid.at(i + 1, j, k) + !grid.at(i, j - 1, k) +
                 !grid.at(i, j + 1, k) + !grid.at(i, j, k - 1) + !grid.at(i, j, k + 1);
      }
  return 2 * faces;
}

}  // namespace srps::modeling
