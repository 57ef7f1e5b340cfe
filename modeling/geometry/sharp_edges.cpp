#include "modeling/geometry/sharp_edges.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace srps::modeling {
namespace {

double segmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

SharpEdges::SharpEdges(const Mesh& mesh, const MeshTopology& topology, double crease_angle,
                       double cell)
    : cell_(cell) {
  if (!(cell > 0.0) || !std::isfinite(cell))
    throw std::invalid_argument("sharp edges: the grid cell must be positive");
  const double cos_crease = std::cos(crease_angle);
  for (const MeshTopology::Edge& edge : topology.edges) {
    bool sharp = edge.triangles.size() != 2;
    if (!sharp) {
      const Eigen::Vector3d n0 = mesh.areaNormal(static_cast<std::size_t>(edge.triangles[0]));
      const Eigen::Vector3d n1 = mesh.areaNormal(static_cast<std::size_t>(edge.triangles[1]));
      const double lengths = n0.norm() * n1.norm();
      sharp = lengths > 0.0 && n0.dot(n1) < cos_crease * lengths;
    }
    if (!sharp) continue;
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(edge.a)];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(edge.b)];
    const int index = static_cast<int>(segments_.size());
    segments_.emplace_back(a, b);
    // Register the segment in every cell its bounding box touches.
    const Eigen::Vector3i lo = cellOf(a.cwiseMin(b)), hi = cellOf(a.cwiseMax(b));
    for (int x = lo.x(); x <= hi.x(); ++x)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int z = lo.z(); z <= hi.z(); ++z) grid_[key({x, y, z})].push_back(index);
  }
  if (grid_.empty()) return;
  Eigen::Vector3i low = Eigen::Vector3i::Constant(std::numeric_limits<int>::max());
  Eigen::Vector3i high = Eigen::Vector3i::Constant(std::numeric_limits<int>::min());
  for (const auto& [a, b] : segments_) {
    low = low.cwiseMin(cellOf(a.cwiseMin(b)));
    high = high.cwiseMax(cellOf(a.cwiseMax(b)));
  }
  const Eigen::Array3d size = (high - low).cast<double>().array() + 1.0;
  constexpr double kMaxCells = 1 << 22;  // 4 MB of flags
  if (size.prod() > kMaxCells) return;
  occupied_low_ = low;
  occupied_size_ = size.cast<int>().matrix();
  occupied_.assign(static_cast<std::size_t>(size.prod()), 0);
  for (const auto& [a, b] : segments_) {
    const Eigen::Vector3i lo = cellOf(a.cwiseMin(b)) - low, hi = cellOf(a.cwiseMax(b)) - low;
    for (int x = lo.x(); x <= hi.x(); ++x)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int z = lo.z(); z <= hi.z(); ++z)
          occupied_[(static_cast<std::size_t>(x) * static_cast<std::size_t>(occupied_size_.y()) +
                     static_cast<std::size_t>(y)) *
                        static_cast<std::size_t>(occupied_size_.z()) +
                    static_cast<std::size_t>(z)] = 1;
  }
}

inline bool SharpEdges::mayHold(const Eigen::Vector3i& cell) const {
  if (occupied_.empty()) return !grid_.empty();
  const Eigen::Vector3i offset = cell - occupied_low_;
  if ((offset.array() < 0).any() || (offset.array() >= occupied_size_.array()).any()) return false;
  return occupied_[(static_cast<std::size_t>(offset.x()) *
                        static_cast<std::size_t>(occupied_size_.y()) +
                    static_cast<std::size_t>(offset.y())) *
                       static_cast<std::size_t>(occupied_size_.z()) +
                   static_cast<std::size_t>(offset.z())] != 0;
}

SharpEdges::CellKey SharpEdges::key(const Eigen::Vector3i& cell) const {
  constexpr std::int64_t kSpan = 1 << 20;
  return ((static_cast<std::int64_t>(cell.x()) + kSpan) * 2 * kSpan + (cell.y() + kSpan)) * 2 *
             kSpan +
         (cell.z() + kSpan);
}

Eigen::Vector3i SharpEdges::cellOf(const Eigen::Vector3d& point) const {
  return (point / cell_).array().floor().cast<int>();
}

template <typename Visit>
bool SharpEdges::visitNear(const Eigen::Vector3d& point, double reach, Visit visit) const {
  // A segment within `reach` has a point in the cube, and was registered in the cell holding it.
  const Eigen::Vector3i lo = cellOf(point.array() - reach), hi = cellOf(point.array() + reach);
  for (int x = lo.x(); x <= hi.x(); ++x)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int z = lo.z(); z <= hi.z(); ++z) {
        if (!mayHold({x, y, z})) continue;
        const auto found = grid_.find(key({x, y, z}));
        if (found == grid_.end()) continue;
        for (const int index : found->second) {
          const auto& [a, b] = segments_[static_cast<std::size_t>(index)];
          if (visit(a, b)) return true;
        }
      }
  return false;
}

double SharpEdges::distanceToNearest(const Eigen::Vector3d& point, double limit) const {
  double best = limit;
  visitNear(point, limit, [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    best = std::min(best, segmentDistance(point, a, b));
    return false;
  });
  return best;
}

bool SharpEdges::anyNearerThan(const Eigen::Vector3d& point, double distance) const {
  return visitNear(point, distance, [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return segmentDistance(point, a, b) < distance;
  });
}

}  // namespace srps::modeling
