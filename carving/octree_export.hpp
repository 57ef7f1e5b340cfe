#pragma once

#include "carving/visual_hull.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "perception/silhouette.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace srps::carving {

// Colour of a surface leaf (index i + nx (j + ny k) into the occupancy grid).
struct LeafColour {
  std::size_t leaf = 0;
  std::array<std::uint8_t, 3> rgb{};
};

// The mean colour of every surface leaf (an occupied leaf with an empty face neighbour) over the
// views whose image holds its centre's projection and that face it: the camera lies on the outer
// side of the leaf's exposed faces (the sum of their outward normals). Occlusion by other parts of
// the model is not tested. `colours` is parallel to `views`.
std::vector<LeafColour> surfaceColours(const modeling::VoxelGrid& occupancy,
                                       const LeafLattice& lattice,
                                       const std::vector<CarvingView>& views,
                                       const std::vector<perception::ColorImage>& colours);

// The occupied leaves as an octomap::OcTree of resolution lattice.leaf_size in world coordinates,
// pruned, serialised with writeBinary (the .bt format).
std::string octreeBinary(const modeling::VoxelGrid& occupancy, const LeafLattice& lattice);

// The same as an octomap::ColorOcTree with the given leaf colours, serialised with write (the .ot
// format). Interior leaves keep OctoMap's default colour.
std::string colorOctree(const modeling::VoxelGrid& occupancy, const LeafLattice& lattice,
                        const std::vector<LeafColour>& colours);

// Reads a .bt back (for tests and tools): the leaves of `lattice` that the tree holds occupied.
modeling::VoxelGrid readOctreeBinary(const std::string& bytes, const LeafLattice& lattice);

}  // namespace srps::carving
