#pragma once

#include "modeling/robots/robot_model.hpp"
#include "modeling/world/collision_world.hpp"

#include <Eigen/Geometry>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace srps::modeling {

// Two bodies that overlap: a robot body and a world body, two robot bodies, or the held object
// and a world body. `first` is always the moving one.
struct CollisionPair {
  std::string first;
  std::string second;
};

// What a configuration is checked against, besides the fixed world.
struct CollisionQuery {
  // World bodies the hand (palm, phalanges, fingertips) may touch: the object being grasped or
  // held. The arm links may touch nothing.
  std::vector<std::size_t> hand_may_touch;
  // The object carried by the hand, at this pose: checked against every other world body (the
  // support with `rest_tolerance`), never against the hand.
  std::optional<std::size_t> held;
  Eigen::Isometry3d world_T_held = Eigen::Isometry3d::Identity();
  const Mesh* held_mesh = nullptr;  // its mesh in its own frame, for the support test
};

// The robot (arm capsules and the hand) against a CollisionWorld and itself. Broad phase:
// axis-aligned bounds of every robot body against the world bodies' bounds, computed once;
// narrow phase: FCL for pairs whose bounds overlap. Self-collision: arm links two or more
// apart in the chain, and the hand against links 1–3 (links 4–6 carry the wrist and touch the
// palm by design).
class RobotCollisionChecker {
 public:
  // Penetration of a held object into the support that is still resting on it (m).
  static constexpr double kRestTolerance = 1e-3;

  // Keeps references: both must outlive the checker. `support` is the world index of the
  // support, whose top plane is up·x = height.
  RobotCollisionChecker(const RobotModel& robot, CollisionWorld& world,
                        std::optional<std::size_t> support = std::nullopt,
                        const Eigen::Vector3d& support_up = Eigen::Vector3d::UnitZ(),
                        double support_height = 0.0);

  // The first collision at (q, hand), or nullopt; bodies() holds the robot bodies afterwards.
  std::optional<CollisionPair> check(const PumaJoints& q, const HandConfiguration& hand,
                                     const CollisionQuery& query);

  const std::vector<RobotBody>& bodies() const { return bodies_; }

  // Whether one robot body (as computed by the last check, or any) overlaps one world body.
  bool overlaps(const RobotBody& body, std::size_t world_body) const;

  // Call after moving a world body other than through CollisionQuery::held.
  void refreshBounds();

 private:
  std::optional<CollisionPair> checkHeld(const CollisionQuery& query);

  const RobotModel& robot_;
  CollisionWorld& world_;
  std::optional<std::size_t> support_;
  Eigen::Vector3d support_up_;
  double support_height_;
  std::vector<AlignedBox> world_bounds_;
  std::vector<RobotBody> bodies_;
  std::vector<AlignedBox> body_bounds_;
};

// Axis-aligned bounds of a probe shape.
AlignedBox boundsOf(const ProbeShape& shape);

// Whether two bodies of the hand must not overlap: parts of different fingers, and the palm with
// a middle or distal phalanx or a fingertip (the knuckles and proximal phalanges start on it).
bool handPartsMustStayApart(const RobotBody& u, const RobotBody& v);

// Whether two probe shapes overlap (capsules, spheres and boxes; exact for capsules and spheres,
// the box cases by a convex 1-D search along the capsule axis).
bool shapesOverlap(const ProbeShape& first, const ProbeShape& second);

}  // namespace srps::modeling
