#pragma once

#include "modeling/geometry/mesh.hpp"

#include <Eigen/Core>

#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace srps::modeling {

// A ray hit: the triangle, the distance along the (unit) ray direction and the barycentric
// weights of the triangle's three corners at the hit point.
struct RayHit {
  double distance = 0.0;
  int triangle = -1;
  Eigen::Vector3d barycentric = Eigen::Vector3d::Zero();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

// The point of the mesh nearest a query point.
struct ClosestPoint {
  double distance = 0.0;
  int triangle = -1;
  Eigen::Vector3d barycentric = Eigen::Vector3d::Zero();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

// Ray and nearest-point queries against one mesh through a bounding-volume hierarchy.
// The caster keeps its own copy of the geometry: the mesh may change or go away afterwards.
// Queries are const and may run concurrently from several threads.
class RayCaster {
 public:
  explicit RayCaster(const Mesh& mesh);
  ~RayCaster();
  RayCaster(RayCaster&&) noexcept;
  RayCaster& operator=(RayCaster&&) noexcept;
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  static constexpr double kUnbounded = std::numeric_limits<double>::infinity();

  // Nearest hit with distance in (0, max_distance]; `direction` need not be unit length,
  // distances are in the mesh's units along the normalised direction.
  std::optional<RayHit> firstHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                 double max_distance = kUnbounded) const;

  // Every crossing of the surface along the ray, nearest first. The grasp star (§4) takes the
  // last one as the farthest penetration point P'.
  std::vector<RayHit> allHits(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                              double max_distance = kUnbounded) const;

  // Nearest surface point within max_distance, if any. `near_triangle`, when given, is a face
  // expected near the query (the answer to a query close by): the search starts from its distance
  // and stays local. The answer is the same; of faces at exactly the same distance (sharing the
  // nearest edge or vertex) the hint is the one reported.
  std::optional<ClosestPoint> closestPoint(const Eigen::Vector3d& query,
                                           double max_distance = kUnbounded,
                                           int near_triangle = -1) const;

  // The nearest point of every triangle within `radius` of the query, nearest first: where a
  // fingertip sphere seated in a concave corner touches the faces around it.
  std::vector<ClosestPoint> pointsWithin(const Eigen::Vector3d& query, double radius) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace srps::modeling
