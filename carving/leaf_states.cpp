#include "carving/leaf_states.hpp"

#include "carving/carving_view.hpp"
#include "modeling/geometry/mesh_from_occupancy.hpp"

#include <algorithm>

#include <string>

namespace srps::carving {

LeafStates decideLeafStates(const modeling::VoxelGrid& occupancy,
                            const std::vector<LeafColour>& colours, int min_views) {
  LeafStates out;
  out.state.resize(occupancy.occupied.size());
  for (std::size_t p = 0; p < out.state.size(); ++p)
    out.state[p] = occupancy.occupied[p] ? LeafState::unknown : LeafState::free;
  for (const LeafColour& colour : colours) {
    if (colour.leaf >= out.state.size() || !occupancy.occupied[colour.leaf])
      throw CarvingError("leaf " + std::to_string(colour.leaf) +
                         " has a colour but is not a leaf of the model");
    if (static_cast<int>(colour.views.size()) >= min_views)
      out.state[colour.leaf] = LeafState::occupied;
  }
  for (const LeafState s : out.state) {
    out.free += s == LeafState::free;
    out.occupied += s == LeafState::occupied;
    out.unknown += s == LeafState::unknown;
  }
  return out;
}

LeafStates statesOfOccupancy(const modeling::VoxelGrid& occupancy) {
  LeafStates out;
  out.state.reserve(occupancy.occupied.size());
  for (const bool occupied : occupancy.occupied) {
    out.state.push_back(occupied ? LeafState::occupied : LeafState::free);
    ++(occupied ? out.occupied : out.free);
  }
  return out;
}

modeling::VoxelGrid unclearedSpaceBesideTheObject(const modeling::VoxelGrid& occupancy) {
  const modeling::VoxelComponents parts = modeling::labelVoxelComponents(occupancy);
  modeling::VoxelGrid out = occupancy;
  if (parts.sizes.empty()) return out;
  const int largest = static_cast<int>(std::max_element(parts.sizes.begin(), parts.sizes.end()) -
                                       parts.sizes.begin());
  for (std::size_t p = 0; p < out.occupied.size(); ++p)
    out.occupied[p] = parts.label[p] >= 0 && parts.label[p] != largest;
  return out;
}

modeling::VoxelGrid leavesIn(const LeafStates& states, LeafState which,
                             const modeling::VoxelGrid& shape) {
  if (states.state.size() != shape.occupied.size())
    throw CarvingError("leaf states for " + std::to_string(states.state.size()) +
                       " leaves on a grid of " + std::to_string(shape.occupied.size()));
  modeling::VoxelGrid out = shape;
  for (std::size_t p = 0; p < states.state.size(); ++p) out.occupied[p] = states.state[p] == which;
  return out;
}

}  // namespace srps::carving
