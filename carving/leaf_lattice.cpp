#include "carving/leaf_lattice.hpp"

#include "carving/carving_view.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace srps::carving {
namespace {

// OctoMap keys are 16 bits centred on 0: world leaf indices must stay in [-32768, 32767].
constexpr long kKeyHalfRange = 32768;

}  // namespace

modeling::AlignedBox LeafLattice::box() const {
  modeling::AlignedBox b;
  b.min = leaf_size * first.cast<double>();
  b.max = leaf_size * (first + count).cast<double>();
  return b;
}

modeling::VoxelGrid LeafLattice::emptyGrid() const {
  return modeling::VoxelGrid(count.x(), count.y(), count.z(), leaf_size, box().min);
}

LeafLattice makeLattice(const modeling::AlignedBox& volume, int resolution) {
  if (!volume.min.allFinite() || !volume.max.allFinite() ||
      (volume.max.array() <= volume.min.array()).any()) {
    std::ostringstream s;
    s.precision(17);
    s << "working volume (" << volume.min.transpose() << ") .. (" << volume.max.transpose()
      << ") is empty or not finite";
    throw CarvingError(s.str());
  }
  if (resolution < 1)
    throw CarvingError("resolution must be at least 1, got " + std::to_string(resolution));
  LeafLattice lattice;
  lattice.leaf_size = (volume.max - volume.min).maxCoeff() / resolution;
  for (int a = 0; a < 3; ++a) {
    const double lo = std::floor(volume.min[a] / lattice.leaf_size);
    const double hi = std::ceil(volume.max[a] / lattice.leaf_size);
    if (lo < -kKeyHalfRange || hi > kKeyHalfRange)
      throw CarvingError("working volume is beyond the octree's key range at leaf size " +
                         std::to_string(lattice.leaf_size) +
                         " m (more than 32768 leaves from the origin)");
    lattice.first[a] = static_cast<int>(lo);
    lattice.count[a] = std::max(1, static_cast<int>(hi - lo));
  }
  // Top-level blocks a quarter of the longest side or so: enough blocks for the threads to share,
  // large enough for the hierarchy to pay.
  int level = 0;
  while ((2 << level) * 4 <= lattice.count.maxCoeff()) ++level;
  lattice.block_level = level;
  return lattice;
}

}  // namespace srps::carving
