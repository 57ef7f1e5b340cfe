#pragma once

#include "carving/visual_hull.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "perception/silhouette.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace srps::carving {

// Colour of a surface leaf (index i + nx (j + ny k) into the occupancy grid).
struct LeafColour {
  std::size_t leaf = 0;
  std::array<std::uint8_t, 3> rgb{};
  std::vector<std::uint16_t> views;  // that saw the leaf (indices into the views): the colour is
                                     // their mean
};

// The mean colour of every surface leaf (an occupied leaf with an empty face neighbour) over the
// views that see it: the camera lies on the outer side of the leaf's exposed faces (the sum of
// their outward normals), the image holds its centre's projection, and no other surface leaf is in
// front of it there. Occlusion is decided with a depth buffer per view into which every surface
// leaf writes its centre's depth over its projected footprint; a leaf is seen where its depth is
// within one leaf diagonal of the nearest (neighbours on a slanted surface are that close). Leaves
// no view sees get no colour. `colours` is parallel to `views`.
std::vector<LeafColour> surfaceColours(const modeling::VoxelGrid& occupancy,
                                       const LeafLattice& lattice,
                                       const std::vector<CarvingView>& views,
                                       const std::vector<perception::ColorImage>& colours);

}  // namespace srps::carving
