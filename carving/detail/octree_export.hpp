#pragma once

#include "carving/leaf_states.hpp"
#include "carving/surface_colours.hpp"
#include "carving/visual_hull.hpp"
#include "modeling/geometry/primitive_meshes.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace srps::carving {

// The lattice as an octomap::OcTree of resolution lattice.leaf_size in world coordinates, in the
// three states the views decided: occupied and free leaves with one observation's log-odds each,
// unknown leaves and the space outside the lattice without a node; pruned, serialised with
// writeBinary (the .bt format). Throws CarvingError when `states` is not of the lattice.
std::string octreeBinary(const LeafStates& states, const LeafLattice& lattice);

// The occupied leaves as an octomap::ColorOcTree with the given leaf colours, pruned (blocks of
// uncoloured leaves are one node), serialised with write (the .ot format). Uncoloured leaves keep
// OctoMap's default colour.
std::string colorOctree(const modeling::VoxelGrid& occupancy, const LeafLattice& lattice,
                        const std::vector<LeafColour>& colours);

// Reads a .bt back (for tests and tools): the state of each leaf of `lattice` in the tree (no
// node: unknown).
LeafStates readOctreeBinary(const std::string& bytes, const LeafLattice& lattice);

}  // namespace srps::carving
