#pragma once

#include "modeling/geometry/shapes.hpp"
#include "modeling/robots/hand_model.hpp"
#include "modeling/robots/puma560.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace srps::modeling {

// The link radii of data/robots/puma560.yaml's collision section, for the built-in chain.
inline std::vector<double> puma560LinkRadii() { return {0.08, 0.075, 0.06, 0.045, 0.04, 0.04}; }

// One collision body of the robot in the world. Arm capsules are named after their link
// ("shoulder", or "elbow.d" / "elbow.a" when a link has both DH offsets); hand bodies after
// their SRPS segment ("PALM", "F1.1" .. "F3.3"; the fingertip sphere shares its distal
// segment's name and has fingertip = true).
struct RobotBody {
  std::string name;
  ProbeShape shape;
  int link = 0;     // 1..6 arm link; kHandLink for every hand body
  int finger = -1;  // 0-based finger of a phalanx or fingertip, −1 for the palm and the arm
  int phalanx = 0;  // 1..3 for a phalanx or fingertip, 0 otherwise
  bool fingertip = false;
};

// The PUMA 560 with the hand on its flange: the arm's IK and FK, its link capsules generated
// from the DH geometry, and the hand's bodies. The chain's tool is the palm frame
// (flange_T_tool = the hand's flange_T_palm), so Cartesian targets are palm poses.
class RobotModel {
 public:
  static constexpr int kHandLink = 7;

  // link_radii: one per joint (RobotDescription::link_radii). Throws std::invalid_argument
  // for a count that does not match or a radius that is not positive.
  RobotModel(const DhChain& chain, std::vector<double> link_radii, HandModel hand);

  const Puma560& arm() const { return arm_; }
  const HandModel& hand() const { return hand_; }
  const std::vector<double>& linkRadii() const { return link_radii_; }

  Eigen::Isometry3d world_T_palm(const PumaJoints& q) const { return arm_.chain().world_T_tool(q); }

  // Every body at one configuration: the arm capsules, then the palm, the phalanges and the
  // fingertips (in HandModel::bodies order). `out` is cleared and refilled, so that a loop
  // reuses its storage.
  void bodies(const PumaJoints& q, const HandConfiguration& hand,
              std::vector<RobotBody>& out) const;
  std::vector<RobotBody> bodies(const PumaJoints& q, const HandConfiguration& hand) const;

  // A bound on how far any point of the robot (arm links and the hand in any finger posture)
  // can lie from the axis of joint i (0-based), for step-size control: a point at distance r
  // from the axis moves at most r·|Δq_i| when joint i turns by Δq_i.
  double reachFromJoint(std::size_t joint) const { return reach_from_joint_[joint]; }
  // Largest Cartesian displacement of any robot point between two arm configurations, bounded
  // as Σ_i reachFromJoint(i)·|Δq_i| (conservative: each joint's motion is counted in full).
  double displacementBound(const PumaJoints& from, const PumaJoints& to) const;
  // The per-body form of reachFromJoint: how far any point of the bodies of `link` (1..6, or
  // kHandLink for the hand in any posture) can lie from the axis of joint i (0-based; 0 for the
  // joints that do not move them). A body's own displacement is at most Σ_i reach[i]·|Δq_i|,
  // much less than displacementBound for the links near the base.
  const std::array<double, 6>& linkReach(int link) const;
  // The same for a body fixed to the flange whose points all lie within `extent` (m) of the
  // flange's origin: a held object.
  std::array<double, 6> attachedReach(double extent) const;
  // The same bound for any point of the hand when its joints move (with the arm still).
  double fingerDisplacementBound(const HandConfiguration& from, const HandConfiguration& to) const;

 private:
  Puma560 arm_;
  std::vector<double> link_radii_;
  HandModel hand_;
  std::vector<double> reach_from_joint_;
  std::array<std::array<double, 6>, 7> link_reach_{};  // arm links 1..6, then the hand
  std::vector<double> finger_reach_;  // per finger joint: the finger beyond it plus the tip
  struct Segment {
    std::string name;
    int link = 0;
    bool along_z = true;  // d along z_{i−1} (else a along x_i)
  };
  std::vector<Segment> segments_;
};

}  // namespace srps::modeling
