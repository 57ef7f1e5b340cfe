#pragma once

#include "modeling/geometry/mesh.hpp"
#include "modeling/geometry/mesh_topology.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace srps::modeling {

// The edges where a contact normal is ill-defined: creases sharper than a dihedral angle,
// boundary and non-manifold edges. The grasp planner keeps contacts away from them (§4,
// criterion c). A uniform grid over the edges answers "how far is the nearest one" in time
// independent of the mesh size.
class SharpEdges {
 public:
  // `cell` is the grid spacing: twice the distance asked for keeps a query to eight cells.
  SharpEdges(const Mesh& mesh, const MeshTopology& topology, double crease_angle, double cell);

  std::size_t size() const { return segments_.size(); }

  // Distance from `point` to the nearest sharp edge, or `limit` when none is nearer than it.
  double distanceToNearest(const Eigen::Vector3d& point, double limit) const;
  // Whether a sharp edge lies nearer than `distance` to `point`: distanceToNearest's answer to
  // criterion c), without looking further once one is found.
  bool anyNearerThan(const Eigen::Vector3d& point, double distance) const;

 private:
  // Calls `visit(a, b)` on every segment registered in a cell that the cube of half-side `reach`
  // about `point` touches, until it returns true; whether it did.
  template <typename Visit>
  bool visitNear(const Eigen::Vector3d& point, double reach, Visit visit) const;

  using CellKey = std::int64_t;
  CellKey key(const Eigen::Vector3i& cell) const;
  Eigen::Vector3i cellOf(const Eigen::Vector3d& point) const;

  // Whether `cell` holds a segment, from the occupancy bitmap when there is one.
  bool mayHold(const Eigen::Vector3i& cell) const;

  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> segments_;
  double cell_ = 1.0;
  std::unordered_map<CellKey, std::vector<int>> grid_;
  // One flag per cell of the box around the occupied cells, so that a query asks the hash map only
  // for cells that hold a segment: most contacts have none near, and their eight hash lookups
  // were most of the test's time. Left empty when the box would be too large.
  Eigen::Vector3i occupied_low_ = Eigen::Vector3i::Zero();
  Eigen::Vector3i occupied_size_ = Eigen::Vector3i::Zero();
  std::vector<std::uint8_t> occupied_;
};

}  // namespace srps::modeling
