#pragma once

#include "modeling/geometry/shapes.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace srps::modeling {

// One finger of a dextrous hand like the TUB-PC hand of the paper: an abduction joint and three
// flexion joints (§4: "a finger has 4 degrees of freedom"), a hemispherical fingertip.
// In the finger's base frame z runs along the straight finger and x is the way it curls. Joint 0
// turns about x (the finger swings sideways), then a knuckle link along z; joints 1–3 turn about
// the (abducted) y axis, positive values curling the finger towards x, each followed by its
// phalanx along z. The fingertip sphere is centred at the end of the distal phalanx:
//   base_T_tip = Rx(q0) Tz(l0) Ry(q1) Tz(l1) Ry(q2) Tz(l2) Ry(q3) Tz(l3).
struct FingerDescription {
  std::string name;  // "F1": its phalanges are the SRPS segments F1.1, F1.2, F1.3
  Eigen::Isometry3d palm_T_base = Eigen::Isometry3d::Identity();
  std::array<double, 4> lengths{};  // knuckle, proximal, middle, distal (m)
  std::array<double, 4> q_min{};    // rad
  std::array<double, 4> q_max{};    // rad
};

// The hand: a box palm and its fingers. The palm frame sits at the centre of the palm's grasping
// face with z pointing away from the palm, the direction the hand approaches an object in; the
// box fills z ∈ [−2 half_extents.z, 0].
struct HandDescription {
  std::string name;
  Eigen::Vector3d palm_half_extents = Eigen::Vector3d::Zero();
  double tip_radius = 0.0;      // hemispherical fingertip (m)
  double phalanx_radius = 0.0;  // capsules around the knuckle links and phalanges (m)
  Eigen::Isometry3d flange_T_palm = Eigen::Isometry3d::Identity();  // mounting on the arm
  std::vector<FingerDescription> fingers;
};

using FingerJoints = Eigen::Vector4d;  // q0 abduction, q1..q3 flexion (rad)

// All joints of the hand, finger by finger (12 values for three fingers).
struct HandConfiguration {
  std::vector<FingerJoints> fingers;
};

// The frames of one finger in the palm frame. link_end[k] is the frame at the distal end of link
// k (0 knuckle, 1 proximal, 2 middle, 3 distal); its z is the link's axis, so link_end[3] is the
// fingertip frame with z along the distal phalanx, origin at the fingertip sphere's centre.
struct FingerFrames {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  std::array<Eigen::Isometry3d, 4> link_end;
};

// A collision body of the hand, named by its SRPS segment (PALM, F1.1 … F3.3).
struct HandCapsule {
  std::string segment;
  Capsule capsule;
};

struct HandFingertip {
  std::string segment;  // the distal segment the tip belongs to (F1.3)
  Sphere sphere;
};

// The hand's collision geometry in the world at one configuration. The distal capsules stop one
// tip radius short of the fingertip centre, so that only the fingertip spheres are at the very
// end: a precision grasp touches with those alone.
struct HandBodies {
  OrientedBox palm;
  std::vector<HandCapsule> phalanges;
  std::vector<HandFingertip> fingertips;
};

// A validated hand. Construction throws std::invalid_argument for a hand that cannot exist
// (no fingers, non-positive lengths or radii, q_min > q_max, a base pose that is not rigid).
class HandModel {
 public:
  explicit HandModel(HandDescription description);

  const HandDescription& description() const { return description_; }
  std::size_t fingerCount() const { return description_.fingers.size(); }
  const FingerDescription& finger(std::size_t index) const;
  double tipRadius() const { return description_.tip_radius; }

  // The finger's frames in the palm frame; misuse (a bad index, a non-finite q) throws
  // std::invalid_argument.
  FingerFrames fingerFrames(std::size_t finger, const FingerJoints& q) const;
  Eigen::Vector3d tipCentre(std::size_t finger, const FingerJoints& q) const;  // palm frame

  bool withinLimits(std::size_t finger, const FingerJoints& q, double tolerance = 0.0) const;

  // Every finger straight and centred (all joints 0, clamped into the limits).
  HandConfiguration openConfiguration() const;
  // The posture OPEN moves to (§3: OPEN "straightens the fingers and translates them to the edge
  // of the palm"): this hand's finger bases cannot slide, so each straight finger is turned out
  // at its knuckle as far as the limits allow (the first flexion joint at its lower limit when
  // that is below 0), taking the fingertips out past the palm's edge, clear of what they held.
  // Abduction and the other flexions 0, clamped into the limits.
  HandConfiguration releaseConfiguration() const;

  HandBodies bodies(const Eigen::Isometry3d& world_T_palm,
                    const HandConfiguration& configuration) const;

 private:
  HandDescription description_;
};

}  // namespace srps::modeling
