#pragma once

#include "modeling/geometry/mesh.hpp"
#include "modeling/geometry/ray_caster.hpp"
#include "modeling/geometry/shapes.hpp"

#include <Eigen/Geometry>

#include <cstddef>
#include <memory>
#include <string>
#include <variant>

namespace srps::modeling {

// How near a probe is to one body, or to the nearest of several.
struct Proximity {
  double distance = 0.0;  // ≥ 0; 0 when the shapes overlap
  bool overlapping = false;
  std::size_t body = 0;  // index in the world
};

// The tolerance FCL's distance queries are asked to stop within (m).
inline constexpr double kDistanceTolerance = 1e-8;

// The static bodies of a scene (objects as triangle meshes, obstacles, the table) behind FCL's
// bounding-volume hierarchies, queried with probe shapes for overlap and clearance. FCL types
// stay in the .cpp. Queries are const and may run concurrently.
class CollisionWorld {
 public:
  CollisionWorld();
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  // Each returns the new body's index. A mesh with no triangles, a non-positive size or a
  // non-finite value throws std::invalid_argument naming the body.
  std::size_t addMesh(const std::string& name, const Mesh& mesh,
                      const Eigen::Isometry3d& world_T_mesh = Eigen::Isometry3d::Identity());
  std::size_t addBox(const std::string& name, const OrientedBox& box);
  std::size_t addCylinder(const std::string& name, const Cylinder& cylinder);
  std::size_t addHalfSpace(const std::string& name, const HalfSpace& half_space);

  std::size_t size() const;
  const std::string& name(std::size_t body) const;
  bool isHalfSpace(std::size_t body) const;

  // The body's axis-aligned bounds in the world; a half-space's are infinite.
  AlignedBox bounds(std::size_t body) const;
  // Moves a mesh, box or cylinder (a held object); a half-space cannot move (throws
  // std::invalid_argument, as does a pose that is not finite).
  void setPose(std::size_t body, const Eigen::Isometry3d& world_T_body);
  const Eigen::Isometry3d& pose(std::size_t body) const;
  // Whether two bodies of this world overlap (FCL narrow phase).
  bool bodiesOverlap(std::size_t first, std::size_t second) const;

  // Clearance between the probe and one body.
  Proximity proximity(const ProbeShape& probe, std::size_t body) const;
  // A lower bound on proximity(probe, body).distance, at most `cap` (any bound of `cap` or more
  // comes back as `cap`). Against a mesh, a sphere's is its centre's distance to the surface less
  // its radius (exact), a capsule's the least of its axis points `spacing` apart less half the
  // spacing and its radius (every axis point lies within half a spacing of one of them), both
  // through the ray-casting hierarchy's closest points, several times cheaper than FCL's distance
  // (a capsule that comes out nearer than `spacing` gets FCL's exact distance instead); everything
  // else is FCL's distance. Distances are to the surface, as FCL's are.
  double distanceLowerBound(const ProbeShape& probe, std::size_t body, double cap,
                            double spacing = 0.004) const;
  // The nearest body; distance +∞ in an empty world.
  Proximity nearest(const ProbeShape& probe) const;
  bool overlaps(const ProbeShape& probe, std::size_t body) const;

  // A quick estimate of proximity(probe, body).distance for ranking many candidate poses before
  // the exact check: against a mesh, the distance from a few points of the probe (a capsule's
  // ends and middle, a sphere's centre, a box's centre less its half-diagonal) found through a
  // ray-casting hierarchy, less the probe's radius, never more than `cap`; against the other
  // bodies the exact distance. Negative values mean "probably overlapping".
  double estimateClearance(const ProbeShape& probe, std::size_t body, double cap) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace srps::modeling
