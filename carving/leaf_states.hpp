#pragma once

#include "carving/surface_colours.hpp"
#include "modeling/geometry/primitive_meshes.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace srps::carving {

// What the views decided about a leaf of the lattice, OctoMap's three states.
enum class LeafState : std::uint8_t {
  free,      // carved: outside a silhouette, or seen through by stereo or the photo hull
  occupied,  // on the model's surface where rays of at least two views ended (seen, unhidden)
  unknown,   // of the model but no two views saw it: its inside, an underside that a ring of
             // cameras above never sees, leaves outside every view
};

struct LeafStates {
  std::vector<LeafState> state;  // per leaf, in the VoxelGrid's order
  std::size_t free = 0, occupied = 0, unknown = 0;

  LeafState at(std::size_t leaf) const { return state[leaf]; }
};

// The states of the leaves of `occupancy` (the model, on its lattice) from the views that saw
// each surface leaf (`colours`, from surfaceColours): occupied where at least `min_views` did. The
// silhouettes alone never decide that a leaf is occupied: every leaf of a visual hull lies inside
// every silhouette, which says only that the object may be there.
LeafStates decideLeafStates(const modeling::VoxelGrid& occupancy,
                            const std::vector<LeafColour>& colours, int min_views = 2);

// Every leaf decided by `occupancy` alone: its leaves occupied, the others free (a model that
// comes with no views, such as a mesh voxelised or a test's grid).
LeafStates statesOfOccupancy(const modeling::VoxelGrid& occupancy);

// The model's leaves outside its largest 26-connected part, which is the object when the mesh
// keeps only that part (OccupancyMeshOptions::largest_component_only): space the views could not
// clear (pockets between their cones) that is not the object meshed. A planner that keeps the
// robot out of what nobody saw free treats these as obstacles; the object's own unknown leaves
// lie inside its mesh.
modeling::VoxelGrid unclearedSpaceBesideTheObject(const modeling::VoxelGrid& occupancy);

// The leaves in a state as a grid shaped like `occupancy` (for meshes, tests and the planners).
modeling::VoxelGrid leavesIn(const LeafStates& states, LeafState which,
                             const modeling::VoxelGrid& shape);

}  // namespace srps::carving
