#pragma once

#include "carving/surface_colours.hpp"
#include "carving/visual_hull.hpp"
#include "modeling/geometry/primitive_meshes.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace srps::carving {

// The lattice as an octomap::OcTree of resolution lattice.leaf_size in world coordinates: the
// occupied leaves occupied, the others free (carved), the space outside the lattice unknown (no
// node); pruned, serialised with writeBinary (the .bt format).
std::string octreeBinary(const modeling::VoxelGrid& occupancy, const LeafLattice& lattice);

// The occupied leaves as an octomap::ColorOcTree with the given leaf colours, pruned (blocks of
// uncoloured leaves are one node), serialised with write (the .ot format). Uncoloured leaves keep
// OctoMap's default colour.
std::string colorOctree(const modeling::VoxelGrid& occupancy, const LeafLattice& lattice,
                        const std::vector<LeafColour>& colours);

// Reads a .bt back (for tests and tools): the leaves of `lattice` that the tree holds occupied.
modeling::VoxelGrid readOctreeBinary(const std::string& bytes, const LeafLattice& lattice);

}  // namespace srps::carving
