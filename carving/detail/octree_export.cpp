#include "carving/detail/octree_export.hpp"

#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <sstream>

namespace srps::carving {

namespace {

constexpr int kKeyOffset = 32768;  // OctoMap's key of world leaf index 0

octomap::OcTreeKey keyOf(const LeafLattice& lattice, int i, int j, int k) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(lattice.first.x() + i + kKeyOffset),
                            static_cast<octomap::key_type>(lattice.first.y() + j + kKeyOffset),
                            static_cast<octomap::key_type>(lattice.first.z() + k + kKeyOffset));
}

template <typename Tree>
void insertLeaves(Tree& tree, const modeling::VoxelGrid& occupancy, const LeafLattice& lattice) {
  std::size_t index = 0;
  for (int k = 0; k < occupancy.nz; ++k)
    for (int j = 0; j < occupancy.ny; ++j)
      for (int i = 0; i < occupancy.nx; ++i, ++index)
        if (occupancy.occupied[index]) tree.updateNode(keyOf(lattice, i, j, k), true, true);
  tree.updateInnerOccupancy();
}

}  // namespace

std::string octreeBinary(const modeling::VoxelGrid& occupancy, const LeafLattice& lattice) {
  octomap::OcTree tree(lattice.leaf_size);
  insertLeaves(tree, occupancy, lattice);
  tree.prune();
  std::ostringstream out(std::ios::binary);
  out.precision(17);  // the header's "res" line: the default 6 digits would move the leaves
  tree.writeBinary(out);
  return out.str();
}

std::string colorOctree(const modeling::VoxelGrid& occupancy, const LeafLattice& lattice,
                        const std::vector<LeafColour>& colours) {
  octomap::ColorOcTree tree(lattice.leaf_size);
  insertLeaves(tree, occupancy, lattice);
  const std::size_t nx = static_cast<std::size_t>(occupancy.nx),
                    ny = static_cast<std::size_t>(occupancy.ny);
  for (const auto& c : colours) {
    const int i = static_cast<int>(c.leaf % nx), j = static_cast<int>((c.leaf / nx) % ny),
              k = static_cast<int>(c.leaf / (nx * ny));
    tree.setNodeColor(keyOf(lattice, i, j, k), c.rgb[0], c.rgb[1], c.rgb[2]);
  }
  tree.updateInnerOccupancy();
  std::ostringstream out(std::ios::binary);
  out.precision(17);
  tree.write(out);
  return out.str();
}

modeling::VoxelGrid readOctreeBinary(const std::string& bytes, const LeafLattice& lattice) {
  std::istringstream in(bytes, std::ios::binary);
  octomap::OcTree tree(lattice.leaf_size);
  if (!tree.readBinary(in)) throw CarvingError("not an OctoMap binary tree");
  if (std::abs(tree.getResolution() - lattice.leaf_size) > 1e-12 * lattice.leaf_size)
    throw CarvingError("the tree's resolution " + std::to_string(tree.getResolution()) +
                       " differs from the lattice's leaf size " +
                       std::to_string(lattice.leaf_size));
  modeling::VoxelGrid grid = lattice.emptyGrid();
  for (int k = 0; k < grid.nz; ++k)
    for (int j = 0; j < grid.ny; ++j)
      for (int i = 0; i < grid.nx; ++i) {
        const octomap::OcTreeNode* node = tree.search(keyOf(lattice, i, j, k));
        if (node && tree.isNodeOccupied(node)) grid.set(i, j, k, true);
      }
  return grid;
}

}  // namespace srps::carving
