#include "modeling/geometry/mesh_from_occupancy.hpp"

#include "modeling/geometry/detail/mesh_self_intersection.hpp"
#include "modeling/geometry/mesh_decimation.hpp"
#include "modeling/geometry/mesh_topology.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <vector>

namespace srps::modeling {

namespace {

// The cell at (i, j, k): the voxels [i, i + 1] × [j, j + 1] × [k, k + 1] (those outside the grid
// count as empty). Its three 2×2 squares around the edges through (i, j, k), and its 2×2×2 block
// when that lies inside the grid, are repaired in place; `fill` is told of every voxel set.
template <typename Fill>
void repairCell(const VoxelGrid& grid, int i, int j, int k, Fill&& fill) {
  for (int axis = 0; axis < 3; ++axis) {
    std::array<int, 3> p{i, j, k}, u{0, 0, 0}, v{0, 0, 0};
    u[(axis + 1) % 3] = 1;
    v[(axis + 2) % 3] = 1;
    auto at = [&](int a, int b) {
      return grid.at(p[0] + a * u[0] + b * v[0], p[1] + a * u[1] + b * v[1],
                     p[2] + a * u[2] + b * v[2]);
    };
    const bool s00 = at(0, 0), s10 = at(1, 0), s01 = at(0, 1), s11 = at(1, 1);
    if (s00 && s11 && !s10 && !s01) fill(p[0] + u[0], p[1] + u[1], p[2] + u[2]);
    if (s10 && s01 && !s00 && !s11) fill(p[0], p[1], p[2]);
  }
  // Two opposite corners alone, or all but them.
  if (i + 1 >= grid.nx || j + 1 >= grid.ny || k + 1 >= grid.nz) return;
  std::array<bool, 8> b{};
  int count = 0;
  for (int c = 0; c < 8; ++c)
    count += b[c] = grid.at(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
  if (count != 2 && count != 6) return;
  for (int c = 0; c < 4; ++c) {
    const int d = 7 - c;  // the opposite corner
    const auto corner = [&](int q) {
      return std::array<int, 3>{i + (q & 1), j + ((q >> 1) & 1), k + ((q >> 2) & 1)};
    };
    if (count == 2 && b[c] && b[d]) {
      // Join them through two face neighbours: c → c ^ 1 → c ^ 3 (= d ^ 4) → d.
      const auto a1 = corner(c ^ 1), a2 = corner(c ^ 3);
      fill(a1[0], a1[1], a1[2]);
      fill(a2[0], a2[1], a2[2]);
    } else if (count == 6 && !b[c] && !b[d]) {
      const auto a = corner(c);
      fill(a[0], a[1], a[2]);
    }
  }
}

// A cell whose voxels are all set or all empty holds no pattern to repair.
bool uniformCell(const VoxelGrid& grid, int i, int j, int k) {
  const bool first = grid.at(i, j, k);
  for (int c = 1; c < 8; ++c)
    if (grid.at(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1)) != first) return false;
  return true;
}

}  // namespace

// Passes over the cells in index order (i fastest), each repaired with the fills of the cells
// before it, until a pass fills nothing. Only the cells that can hold a pattern are visited: at
// first those that are not uniform, then those a fill changed. A fill changes the cells after the
// current one within this pass and those up to it in the next, as a scan of every cell would see
// them, so the result is that of the full scan: a carved grid is mostly empty, and the scan was
// the whole mesh extraction's cost.
std::size_t makeWellComposed(VoxelGrid& grid) {
  const auto index = [&](int i, int j, int k) {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(grid.nx) *
               (static_cast<std::size_t>(j) +
                static_cast<std::size_t>(grid.ny) * static_cast<std::size_t>(k));
  };
  using Cells = std::priority_queue<std::size_t, std::vector<std::size_t>, std::greater<>>;
  std::vector<std::size_t> next;
  // Each cell that contains a voxel: (x, y, z) minus 0 or 1 on each axis.
  const auto cellsAround = [&](int x, int y, int z, auto&& visit) {
    for (int d = 0; d < 8; ++d) {
      const int i = x - (d & 1), j = y - ((d >> 1) & 1), k = z - ((d >> 2) & 1);
      if (i >= 0 && j >= 0 && k >= 0) visit(i, j, k);
    }
  };
  for (int z = 0; z < grid.nz; ++z)
    for (int y = 0; y < grid.ny; ++y)
      for (int x = 0; x < grid.nx; ++x)
        if (grid.at(x, y, z))
          cellsAround(x, y, z, [&](int i, int j, int k) {
            if (!uniformCell(grid, i, j, k)) next.push_back(index(i, j, k));
          });

  std::size_t total = 0;
  while (!next.empty()) {
    Cells pass(std::greater<>{}, std::move(next));
    next.clear();
    std::size_t filled = 0;
    std::size_t previous = std::numeric_limits<std::size_t>::max();
    while (!pass.empty()) {
      const std::size_t cell = pass.top();
      pass.pop();
      if (cell == previous) continue;
      previous = cell;
      const int i = static_cast<int>(cell % static_cast<std::size_t>(grid.nx));
      const std::size_t rest = cell / static_cast<std::size_t>(grid.nx);
      const int j = static_cast<int>(rest % static_cast<std::size_t>(grid.ny));
      const int k = static_cast<int>(rest / static_cast<std::size_t>(grid.ny));
      repairCell(grid, i, j, k, [&](int x, int y, int z) {
        if (grid.at(x, y, z)) return;
        grid.set(x, y, z, true);
        ++filled;
        cellsAround(x, y, z, [&](int ci, int cj, int ck) {
          const std::size_t changed = index(ci, cj, ck);
          if (changed > cell)
            pass.push(changed);
          else
            next.push_back(changed);
        });
      });
    }
    total += filled;
  }
  return total;
}

void taubinSmooth(Mesh& mesh, int iterations, double lambda, double mu) {
  if (iterations <= 0 || mesh.empty()) return;
  std::vector<std::vector<int>> neighbours(mesh.vertexCount());
  for (const auto& t : mesh.triangles)
    for (int c = 0; c < 3; ++c) {
      neighbours[static_cast<std::size_t>(t[c])].push_back(t[(c + 1) % 3]);
      neighbours[static_cast<std::size_t>(t[(c + 1) % 3])].push_back(t[c]);
    }
  for (auto& n : neighbours) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  std::vector<Eigen::Vector3d> moved(mesh.vertexCount());
  auto step = [&](double factor) {
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
      if (neighbours[v].empty()) {
        moved[v] = mesh.vertices[v];
        continue;
      }
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const int n : neighbours[v]) mean += mesh.vertices[static_cast<std::size_t>(n)];
      mean /= static_cast<double>(neighbours[v].size());
      moved[v] = mesh.vertices[v] + factor * (mean - mesh.vertices[v]);
    }
    mesh.vertices.swap(moved);
  };
  for (int i = 0; i < iterations; ++i) {
    step(lambda);
    step(mu);
  }
}

VoxelComponents labelVoxelComponents(const VoxelGrid& grid) {
  const std::size_t nx = grid.nx, nxy = nx * static_cast<std::size_t>(grid.ny);
  // The 26 neighbours' index offsets, for the voxels off the grid's border (most of them): no
  // bounds to check there.
  std::vector<Eigen::Vector3i> steps;
  std::vector<std::ptrdiff_t> offsets;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (dx || dy || dz) {
          steps.emplace_back(dx, dy, dz);
          offsets.push_back(dx + dy * static_cast<std::ptrdiff_t>(nx) +
                            dz * static_cast<std::ptrdiff_t>(nxy));
        }
  VoxelComponents out;
  std::vector<int>& label = out.label;
  std::vector<std::size_t>& sizes = out.sizes;
  label.assign(grid.occupied.size(), -1);
  std::vector<Eigen::Vector3i> stack;
  for (int k = 0; k < grid.nz; ++k)
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i) {
        const std::size_t start = i + nx * j + nxy * k;
        if (!grid.occupied[start] || label[start] >= 0) continue;
        const int component = static_cast<int>(sizes.size());
        sizes.push_back(0);
        stack.assign(1, Eigen::Vector3i(i, j, k));
        label[start] = component;
        while (!stack.empty()) {
          const Eigen::Vector3i v = stack.back();
          stack.pop_back();
          ++sizes.back();
          const std::size_t p = v.x() + nx * v.y() + nxy * v.z();
          if (v.x() > 0 && v.y() > 0 && v.z() > 0 && v.x() + 1 < grid.nx && v.y() + 1 < grid.ny &&
              v.z() + 1 < grid.nz) {
            for (std::size_t d = 0; d < offsets.size(); ++d) {
              const std::size_t n = p + offsets[d];
              if (!grid.occupied[n] || label[n] >= 0) continue;
              label[n] = component;
              stack.push_back(v + steps[d]);
            }
            continue;
          }
          for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
              for (int dx = -1; dx <= 1; ++dx) {
                const Eigen::Vector3i n = v + Eigen::Vector3i(dx, dy, dz);
                if (!grid.at(n.x(), n.y(), n.z())) continue;
                const std::size_t q = n.x() + nx * n.y() + nxy * n.z();
                if (label[q] >= 0) continue;
                label[q] = component;
                stack.push_back(n);
              }
        }
      }
  return out;
}

std::size_t keepLargestComponent(VoxelGrid& grid) {
  const auto [label, sizes] = labelVoxelComponents(grid);
  if (sizes.size() <= 1) return 0;
  const int largest =
      static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  std::size_t removed = 0;
  for (std::size_t v = 0; v < label.size(); ++v)
    if (label[v] >= 0 && label[v] != largest) {
      grid.occupied[v] = false;
      ++removed;
    }
  return removed;
}

std::vector<bool> reachableFromBorder(const VoxelGrid& grid, const std::vector<bool>& passable) {
  const std::size_t nx = grid.nx, ny = grid.ny;
  const auto index = [&](int i, int j, int k) {
    return i + nx * (j + ny * static_cast<std::size_t>(k));
  };
  std::vector<bool> reached(passable.size(), false);
  // A span fill: a seed grows into the whole run of passable voxels along x through it, and the
  // four rows beside the run get one seed per run of theirs it touches. Rows are contiguous in
  // memory, so the fill walks them instead of jumping voxel by voxel (a lattice is mostly the
  // empty space around the object, all of which is reached).
  std::vector<Eigen::Vector3i> seeds;
  const auto seedRow = [&](int i0, int i1, int j, int k) {
    if (j < 0 || k < 0 || j >= grid.ny || k >= grid.nz) return;
    const std::size_t row = index(0, j, k);
    bool in_run = false;
    for (int i = i0; i <= i1; ++i) {
      const bool open = passable[row + i] && !reached[row + i];
      if (open && !in_run) seeds.emplace_back(i, j, k);
      in_run = open;
    }
  };
  for (int k = 0; k < grid.nz; ++k)
    for (int j = 0; j < grid.ny; ++j) {
      if (j == 0 || k == 0 || j + 1 == grid.ny || k + 1 == grid.nz)
        seedRow(0, grid.nx - 1, j, k);
      else {
        seedRow(0, 0, j, k);
        seedRow(grid.nx - 1, grid.nx - 1, j, k);
      }
    }
  while (!seeds.empty()) {
    const Eigen::Vector3i seed = seeds.back();
    seeds.pop_back();
    const int j = seed.y(), k = seed.z();
    const std::size_t row = index(0, j, k);
    if (reached[row + seed.x()] || !passable[row + seed.x()]) continue;
    int i0 = seed.x(), i1 = seed.x();
    while (i0 > 0 && passable[row + i0 - 1] && !reached[row + i0 - 1]) --i0;
    while (i1 + 1 < grid.nx && passable[row + i1 + 1] && !reached[row + i1 + 1]) ++i1;
    for (int i = i0; i <= i1; ++i) reached[row + i] = true;
    seedRow(i0, i1, j - 1, k);
    seedRow(i0, i1, j + 1, k);
    seedRow(i0, i1, j, k - 1);
    seedRow(i0, i1, j, k + 1);
  }
  return reached;
}

std::size_t fillEnclosedVoids(VoxelGrid& grid) {
  std::vector<bool> empty = grid.occupied;
  empty.flip();
  const std::vector<bool> outside = reachableFromBorder(grid, empty);
  std::size_t filled = 0;
  for (std::size_t p = 0; p < grid.occupied.size(); ++p)
    if (!grid.occupied[p] && !outside[p]) {
      grid.occupied[p] = true;
      ++filled;
    }
  return filled;
}

VoxelSurfaceTooLarge::VoxelSurfaceTooLarge(std::size_t triangles_, std::size_t limit_)
    : std::length_error("the voxel surface has " + std::to_string(triangles_) +
                        " triangles, more than the " + std::to_string(limit_) + " allowed"),
      triangles(triangles_),
      limit(limit_) {}

Mesh meshFromOccupancy(const VoxelGrid& grid, const OccupancyMeshOptions& options,
                       OccupancyMeshReport* report) {
  VoxelGrid composed = grid;
  OccupancyMeshReport r;
  if (options.largest_component_only) r.removed_voxels = keepLargestComponent(composed);
  r.filled_voxels = makeWellComposed(composed);
  if (options.fill_enclosed_voids) r.void_voxels = fillEnclosedVoids(composed);
  if (options.max_voxel_triangles > 0) {
    const std::size_t triangles = voxelSurfaceTriangleCount(composed);
    if (triangles > options.max_voxel_triangles)
      throw VoxelSurfaceTooLarge(triangles, options.max_voxel_triangles);
  }
  Mesh mesh = makeVoxelSurface(composed);
  r.voxel_triangles = mesh.triangleCount();
  taubinSmooth(mesh, options.smoothing_iterations, options.taubin_lambda, options.taubin_mu);
  mesh = decimateMesh(mesh, options.target_triangles);
  r.flipped_triangles = orientOutward(mesh).flipped_triangles;
  const MeshTopology topology = analyzeTopology(mesh);
  r.triangles = mesh.triangleCount();
  r.closed = topology.closed();
  r.manifold = topology.manifold();
  r.pieces = static_cast<std::size_t>(topology.components);
  if (report) {
    r.self_intersections = findSelfIntersections(mesh, 0).count;
    *report = r;
  }
  return mesh;
}

}  // namespace srps::modeling
