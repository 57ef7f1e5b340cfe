#pragma once

#include "modeling/robots/robot_model.hpp"
#include "modeling/world/collision_world.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace srps::modeling {

// An object carried by the hand, for clearance: its body in the world (never tested against the
// hand, nor against itself), where it sits on the palm and its extent in its own frame.
struct CarriedObject {
  std::size_t world_body = 0;
  Eigen::Isometry3d palm_T_object = Eigen::Isometry3d::Identity();
  AlignedBox bounds;  // of its vertices, object frame
  // A lift starts with the object resting on its support: that pair is then left out, and the
  // caller proves the motion leaves the support by other means.
  bool ignore_support = false;
};

// What the robot keeps clear of at one configuration, as lower bounds (m): per part, the least
// distance to every world body the part must avoid; per self pair, the least distance between
// the two parts. 0 where they overlap.
struct ClearanceReport {
  std::vector<double> part;
  std::vector<double> self_pair;
  // The body or pair nearest, per part (world body index) and per self pair, for messages.
  std::vector<std::size_t> nearest_body;
};

// Lower bounds on the clearance of the robot's parts, and bounds on how far each part can move
// between two configurations: the two ingredients of proving a joint-space motion free by
// conservative advancement (Schwarzer, Saha and Latombe, "Exact collision checking of robot
// paths", 2002). The parts are the arm links that have collision capsules (each its own part),
// the hand in its fixed posture (palm, phalanges and fingertips) and a carried object. A part's
// clearance takes the distance between axis-aligned bounds where that is already large
// (`exact_below` or more) and CollisionWorld::distanceLowerBound otherwise; a carried object is
// represented by its oriented bounding box, which contains it. Distances are to surfaces: a proof
// holds for motions that start outside every body, as the collision checker sees to. Self pairs are
// the ones the collision checker tests while the fingers stand still: arm links two or more apart,
// and the hand against links 1–3.
class RobotClearance {
 public:
  // Keeps references to `robot` and `world`. `hand_may_touch`: world bodies the hand is allowed
  // to touch, left out of the hand's clearance. `support`: the world body a carried object may
  // rest on (see CarriedObject::ignore_support).
  RobotClearance(const RobotModel& robot, const CollisionWorld& world, HandConfiguration hand,
                 std::optional<CarriedObject> carried = std::nullopt,
                 std::vector<std::size_t> hand_may_touch = {},
                 std::optional<std::size_t> support = std::nullopt, double exact_below = 0.05);

  const RobotModel& robot() const { return robot_; }
  const CollisionWorld& world() const { return world_; }
  std::size_t partCount() const { return parts_.size(); }
  const std::string& partName(std::size_t part) const { return parts_[part].name; }
  std::size_t selfPairCount() const { return self_pairs_.size(); }
  std::pair<std::size_t, std::size_t> selfPair(std::size_t pair) const { return self_pairs_[pair]; }

  // Per part, an upper bound on how far any of its points moves along the straight joint-space
  // segment from `from` to `to`: Σ_i reach_i · |Δq_i|.
  void displacements(const PumaJoints& from, const PumaJoints& to, std::vector<double>& out) const;
  // Per self pair, an upper bound on how much their distance can change along the segment: the
  // joints up to the nearer part's link move both rigidly and leave it as it is, so only the
  // joints between the two links count, each with the farther part's reach.
  void selfPairDisplacements(const PumaJoints& from, const PumaJoints& to,
                             std::vector<double>& out) const;

  void clearance(const PumaJoints& q, ClearanceReport& out) const;

  // Where the carried object is at q (nullopt without one).
  std::optional<Eigen::Isometry3d> carriedPose(const PumaJoints& q) const;

 private:
  struct Part {
    std::string name;
    std::array<double, 6> reach{};
    int link = 0;  // arm link, RobotModel::kHandLink, or 0 for the carried object
  };

  const RobotModel& robot_;
  const CollisionWorld& world_;
  HandConfiguration hand_;
  std::optional<CarriedObject> carried_;
  std::vector<std::size_t> hand_may_touch_;
  std::optional<std::size_t> support_;
  double exact_below_;
  std::vector<Part> parts_;
  std::vector<std::pair<std::size_t, std::size_t>> self_pairs_;
  std::vector<AlignedBox> world_bounds_;
};

}  // namespace srps::modeling
