#pragma once

#include "modeling/robots/dh_chain.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <string_view>
#include <vector>

namespace srps::modeling {

using PumaJoints = Eigen::Matrix<double, 6, 1>;  // q1..q6, rad

// The PUMA 560 in the standard DH parameters of Corke's Robotics Toolbox (mdl_puma560, no
// pedestal): a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318 m, α = (π/2, 0, −π/2, π/2,
// −π/2, 0), zero offsets, the toolbox's joint limits; base and tool at identity.
// data/robots/puma560.yaml describes the same chain.
DhChain puma560Chain();

// The three binary choices that separate the eight arm solutions of one flange pose.
enum class ShoulderConfig {
  Left,   // the wrist centre lies ahead of the shoulder along x1 (Corke's 'l')
  Right,  // behind it: joint 1 turned about half a turn from the left solution ('r')
};
// Up and down are physical: seen in the arm plane (x1, z0), the elbow (joint-3 axis) is above
// or below the line from the shoulder (joint-2 axis) to the wrist centre. For the left arm this
// is the toolbox's 'u'/'d'; its ikine6s names the right arm's branches by the sign of the
// shoulder angle instead, so its 'ru' is Right + Down here.
enum class ElbowConfig {
  Up,
  Down,
};
enum class WristConfig {
  NoFlip,  // θ5 ≥ 0 (Corke's 'n')
  Flip,    // θ5 < 0: joints 4 and 6 turned half a turn, joint 5 mirrored ('f')
};

struct ArmConfiguration {
  ShoulderConfig shoulder = ShoulderConfig::Left;
  ElbowConfig elbow = ElbowConfig::Up;
  WristConfig wrist = WristConfig::NoFlip;
  bool operator==(const ArmConfiguration&) const = default;
};

// How close a configuration is to each of the PUMA's three singularities, and whether it is at
// one (measure below the tolerance). The measures are distances, so a planner can keep its own
// margin; the flags use the tolerances the solver was built with.
struct SingularityReport {
  // Distance (m) from the wrist centre to the plane through the joint-1 and joint-2 axes. At 0
  // the wrist centre sits on the joint-1 axis as seen in the arm plane (its distance from z0 is
  // just the shoulder offset d3): joint 1 then moves it only within the arm plane, as joints 2
  // and 3 do, nothing moves it across, and the left and right solutions merge. With d3 ≠ 0 the
  // wrist centre can never be on z0 itself.
  double shoulder_distance = 0.0;
  // Distance (m), in the arm plane, from the wrist centre to the line through the joint-2 and
  // joint-3 axes: 0 when the arm is fully stretched or folded and the elbow-up and elbow-down
  // solutions merge.
  double elbow_distance = 0.0;
  // |sin θ5|: 0 when the joint-4 and joint-6 axes line up and only θ4 + θ6 is determined.
  double wrist_measure = 0.0;
  bool shoulder = false;
  bool elbow = false;
  bool wrist = false;
  bool any() const { return shoulder || elbow || wrist; }
};

struct SingularityTolerances {
  double shoulder = 1e-6;  // m
  double elbow = 1e-6;     // m
  double wrist = 1e-6;     // |sin θ5|
};

struct IkSolution {
  // Each q_i is shifted by 2πk into its limits where some shift fits (the representative of
  // smallest magnitude if several do), else left in (−π, π] and flagged.
  PumaJoints q = PumaJoints::Zero();
  ArmConfiguration configuration;
  bool within_limits = false;                 // all six joints
  std::array<bool, 6> joint_within_limits{};  // which ones, for messages
  SingularityReport singularity;
};

enum class IkStatus {
  Solved,
  // Out of the workspace, judged by the wrist centre alone (the wrist reaches every
  // orientation there):
  WristCentreTooFar,   // farther from the joint-2 axis than the stretched arm, a2 + ℓ
  WristCentreTooNear,  // nearer to it than the folded arm, |a2 − ℓ|, ℓ = √(a3² + d4²)
  WristCentreInsideOffset,  // nearer to the joint-1 axis than the shoulder offset |d3|
  // Reachable, but no solution lies within the joint limits (only nearestSolution says so).
  OutsideJointLimits,
};

// "solved", "wrist centre out of reach", ... for messages such as "(IK: ...)".
std::string_view describe(IkStatus status);

struct IkResult {
  IkStatus status = IkStatus::Solved;
  // All eight arm solutions when solved, indexed 4·shoulder + 2·elbow + wrist in the order the
  // enums list them (index 0: left, up, no flip); empty otherwise. Some may be outside the
  // joint limits; at a singularity some coincide.
  std::vector<IkSolution> solutions;
  // How far outside the workspace the wrist centre is (m); 0 when solved.
  double workspace_violation = 0.0;
  bool reachable() const { return status == IkStatus::Solved; }
};

struct NearestIkResult {
  IkStatus status = IkStatus::Solved;
  std::optional<IkSolution> solution;  // set exactly when status == Solved
  double weighted_distance = 0.0;      // of the chosen solution from the reference, rad²
};

// Closed-form inverse kinematics of the PUMA 560 (a 6R arm with shoulder offset d3, elbow
// offset a3 and a spherical wrist), for any chain with that structure: the link lengths,
// a pedestal d1, a flange offset d6, joint offsets and limits are read from the chain.
class Puma560 {
 public:
  // Weights of the joint distance in nearestSolution: joints 1–3 swing the whole arm (most of
  // the moving mass and swept volume), the wrist joints only the hand, so a wrist turn costs a
  // quarter of a proximal one of the same angle.
  static PumaJoints defaultWeights() {
    return (PumaJoints() << 1.0, 1.0, 1.0, 0.25, 0.25, 0.25).finished();
  }

  // Throws std::invalid_argument when the chain does not have the PUMA structure (6 joints,
  // α = (π/2, 0, −π/2, π/2, −π/2, 0), a1 = d2 = a4 = a5 = d5 = a6 = 0, a2 > 0), naming the
  // parameter that differs.
  explicit Puma560(DhChain chain = puma560Chain(), SingularityTolerances tolerances = {});

  const DhChain& chain() const { return chain_; }
  const SingularityTolerances& tolerances() const { return tolerances_; }

  Eigen::Isometry3d base_T_flange(const PumaJoints& q) const { return chain_.base_T_flange(q); }
  // The flange pose that puts the tool at world_T_tool, given the chain's base and tool.
  Eigen::Isometry3d flangePoseFor(const Eigen::Isometry3d& world_T_tool) const;

  // All eight solutions for a flange pose in the base frame. At a wrist singularity θ4 is taken
  // from q_reference (zero by default) and θ6 absorbs the rest. Throws std::invalid_argument for
  // a pose that is not a rigid transform.
  IkResult inverseKinematics(const Eigen::Isometry3d& base_T_flange) const;
  IkResult inverseKinematics(const Eigen::Isometry3d& base_T_flange,
                             const PumaJoints& q_reference) const;

  // The within-limits solution that minimises Σ w_i (q_i − q_reference_i)², each joint taking
  // the 2πk representative within its limits closest to the reference (joint 6 spans more than
  // a turn). Unreachable poses and poses with no solution inside the limits come back as status.
  NearestIkResult nearestSolution(const Eigen::Isometry3d& base_T_flange,
                                  const PumaJoints& q_reference,
                                  const PumaJoints& weights = defaultWeights()) const;

  // Singularity measures of a configuration (independent of the joint limits).
  SingularityReport singularities(const PumaJoints& q) const;

 private:
  IkResult solve(const Eigen::Isometry3d& base_T_flange, double theta4_if_singular) const;
  SingularityReport report(double shoulder_distance, double elbow_distance,
                           double wrist_measure) const;

  DhChain chain_;
  SingularityTolerances tolerances_;
  // Lengths of the chain, cached for the solver (m).
  double a2_ = 0.0, a3_ = 0.0, d1_ = 0.0, d3_ = 0.0, d4_ = 0.0, d6_ = 0.0;
  double forearm_ = 0.0;        // √(a3² + d4²): elbow axis to wrist centre
  double forearm_angle_ = 0.0;  // atan2(d4, a3): from x3 to the elbow–wrist-centre vector
};

}  // namespace srps::modeling
