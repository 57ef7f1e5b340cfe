#include "carving/detail/octree_export.hpp"

#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>

#include <array>
#include <cmath>
#include <sstream>
#include <string>

namespace srps::carving {

namespace {

constexpr int kKeyOffset = 32768;  // OctoMap's key of world leaf index 0
constexpr int kTreeDepth = 16;     // OctoMap's: keys of 16 bits

octomap::OcTreeKey keyOf(const LeafLattice& lattice, int i, int j, int k) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(lattice.first.x() + i + kKeyOffset),
                            static_cast<octomap::key_type>(lattice.first.y() + j + kKeyOffset),
                            static_cast<octomap::key_type>(lattice.first.z() + k + kKeyOffset));
}

// What a block of leaves holds, or-ed together from its leaves.
enum : std::uint8_t { kFree = 1, kOccupied = 2, kUnknown = 4, kColoured = 8 };

// The states of the octree's blocks at every depth, from the lattice's leaves (level 0) up to the
// root (level 16: one block of 2^16 leaves a side). Outside the lattice is unknown. A block
// of one state, fully inside the lattice and with no coloured leaf, becomes one octree leaf: the
// tree comes out as OctoMap's prune() would leave it, without a node per lattice leaf first.
class BlockStates {
 public:
  // `leaf_states`: kFree, kOccupied or kUnknown per leaf of the lattice, kColoured or-ed in.
  BlockStates(std::vector<std::uint8_t> leaf_states, const LeafLattice& lattice) {
    Level base;
    base.first = lattice.first + Eigen::Vector3i::Constant(kKeyOffset);
    base.count = lattice.count;
    base.states = std::move(leaf_states);
    levels_.push_back(std::move(base));
    for (int level = 1; level <= kTreeDepth; ++level) {
      const Level& below = levels_.back();
      Level up;
      up.first = below.first.unaryExpr([](int v) { return v >> 1; });
      const Eigen::Vector3i last =
          (below.first + below.count - Eigen::Vector3i::Ones()).unaryExpr([](int v) {
            return v >> 1;
          });
      up.count = last - up.first + Eigen::Vector3i::Ones();
      up.states.assign(static_cast<std::size_t>(up.count.prod()), 0);
      for (int z = 0; z < up.count.z(); ++z)
        for (int y = 0; y < up.count.y(); ++y)
          for (int x = 0; x < up.count.x(); ++x) {
            std::uint8_t state = 0;
            const Eigen::Vector3i block = up.first + Eigen::Vector3i(x, y, z);
            for (int c = 0; c < 8; ++c) state |= stateOf(below, childBlock(block, c));
            up.states[static_cast<std::size_t>(x + up.count.x() * (y + up.count.y() * z))] = state;
          }
      levels_.push_back(std::move(up));
    }
  }

  std::uint8_t state(int level, const Eigen::Vector3i& block) const {
    return stateOf(levels_[static_cast<std::size_t>(level)], block);
  }

  // OctoMap's child index: bit 0 x, bit 1 y, bit 2 z.
  static Eigen::Vector3i childBlock(const Eigen::Vector3i& block, int child) {
    return 2 * block + Eigen::Vector3i(child & 1, (child >> 1) & 1, (child >> 2) & 1);
  }

 private:
  struct Level {
    Eigen::Vector3i first = Eigen::Vector3i::Zero();  // in blocks of this level, key space
    Eigen::Vector3i count = Eigen::Vector3i::Zero();
    std::vector<std::uint8_t> states;
  };

  static std::uint8_t stateOf(const Level& level, const Eigen::Vector3i& block) {
    const Eigen::Vector3i p = block - level.first;
    if ((p.array() < 0).any() || (p.array() >= level.count.array()).any()) return kUnknown;
    return level.states[static_cast<std::size_t>(p.x() + level.count.x() *
                                                             (p.y() + level.count.y() * p.z()))];
  }

  std::vector<Level> levels_;
};

// An OctoMap tree grown top-down from the block states (OctoMap's own insertion walks from the
// root once per leaf and keeps every leaf until prune()).
template <typename Tree>
class LatticeTree : public Tree {
 public:
  using Node = typename Tree::NodeType;
  using Tree::Tree;

  void grow(const BlockStates& states) {
    this->clear();
    if (states.state(kTreeDepth, Eigen::Vector3i::Zero()) == kUnknown) return;
    this->root = new Node();
    ++this->tree_size;
    growBelow(this->root, kTreeDepth, Eigen::Vector3i::Zero(), states);
    this->size_changed = true;
    this->updateInnerOccupancy();
  }

 private:
  void growBelow(Node* node, int level, const Eigen::Vector3i& block, const BlockStates& states) {
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3i child_block = BlockStates::childBlock(block, c);
      const std::uint8_t state = states.state(level - 1, child_block);
      if (state == kUnknown) continue;
      Node* child = this->createNodeChild(node, static_cast<unsigned>(c));
      if (state == kFree || state == kOccupied || level - 1 == 0)
        // One observation's worth of evidence, as updateNode gives a leaf.
        child->setLogOdds((state & kOccupied) ? this->getProbHitLog() : this->getProbMissLog());
      else
        growBelow(child, level - 1, child_block, states);
    }
  }
};

}  // namespace

std::string octreeBinary(const LeafStates& states, const LeafLattice& lattice) {
  if (states.state.size() != lattice.leafCount())
    throw CarvingError("octreeBinary: " + std::to_string(states.state.size()) +
                       " leaf states for a lattice of " + std::to_string(lattice.leafCount()) +
                       " leaves");
  std::vector<std::uint8_t> leaf_states(states.state.size());
  for (std::size_t p = 0; p < leaf_states.size(); ++p)
    leaf_states[p] = states.state[p] == LeafState::occupied ? kOccupied
                     : states.state[p] == LeafState::free   ? kFree
                                                            : kUnknown;
  LatticeTree<octomap::OcTree> tree(lattice.leaf_size);
  tree.grow(BlockStates(std::move(leaf_states), lattice));
  std::ostringstream out(std::ios::binary);
  out.precision(17);  // the header's "res" line: the default 6 digits would move the leaves
  tree.writeBinary(out);
  return out.str();
}

std::string colorOctree(const modeling::VoxelGrid& occupancy, const LeafLattice& lattice,
                        const std::vector<LeafColour>& colours) {
  std::vector<std::uint8_t> leaf_states(occupancy.occupied.size());
  for (std::size_t p = 0; p < leaf_states.size(); ++p)
    leaf_states[p] = occupancy.occupied[p] ? kOccupied : kUnknown;
  for (const LeafColour& colour : colours) leaf_states[colour.leaf] |= kColoured;
  LatticeTree<octomap::ColorOcTree> tree(lattice.leaf_size);
  tree.grow(BlockStates(std::move(leaf_states), lattice));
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

LeafStates readOctreeBinary(const std::string& bytes, const LeafLattice& lattice) {
  std::istringstream in(bytes, std::ios::binary);
  octomap::OcTree tree(lattice.leaf_size);
  if (!tree.readBinary(in)) throw CarvingError("not an OctoMap binary tree");
  if (std::abs(tree.getResolution() - lattice.leaf_size) > 1e-12 * lattice.leaf_size)
    throw CarvingError("the tree's resolution " + std::to_string(tree.getResolution()) +
                       " differs from the lattice's leaf size " +
                       std::to_string(lattice.leaf_size));
  LeafStates states;
  states.state.reserve(lattice.leafCount());
  for (int k = 0; k < lattice.count.z(); ++k)
    for (int j = 0; j < lattice.count.y(); ++j)
      for (int i = 0; i < lattice.count.x(); ++i) {
        const octomap::OcTreeNode* node = tree.search(keyOf(lattice, i, j, k));
        const LeafState state = !node                       ? LeafState::unknown
                                : tree.isNodeOccupied(node) ? LeafState::occupied
                                                            : LeafState::free;
        states.state.push_back(state);
        states.free += state == LeafState::free;
        states.occupied += state == LeafState::occupied;
        states.unknown += state == LeafState::unknown;
      }
  return states;
}

}  // namespace srps::carving
