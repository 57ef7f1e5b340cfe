#include "modeling/robots/puma560.hpp"

#include "modeling/robots/detail/angle_wrap.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace srps::modeling {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kDegree = kPi / 180.0;

// A wrist centre this close (m) outside the workspace is taken as on its boundary: it is
// rounding in the pose, not a request for the impossible.
constexpr double kReachSlack = 1e-10;
// Joint values this close (rad) outside a limit are clamped onto it for the same reason.
constexpr double kLimitSlack = 1e-10;
// |sin θ5| below which θ4 is numerically undetermined and the reference value is used.
constexpr double kWristDegenerate = 1e-12;

std::string full(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

// The representative of `value` + 2πk inside [q_min, q_max], or nullopt when no shift fits.
// Of several, the one nearest `target` (the joint range of the PUMA's joint 6 exceeds a turn).
std::optional<double> fitIntoLimits(double value, double q_min, double q_max, double target) {
  // The common case, answered without divisions: the value itself is within the limits and no
  // whole turn brings it nearer the target.
  if (value >= q_min - kLimitSlack && value <= q_max + kLimitSlack &&
      std::abs(target - value) < kPi)
    return std::clamp(value, q_min, q_max);
  const double k_low = std::ceil((q_min - kLimitSlack - value) / kTwoPi);
  const double k_high = std::floor((q_max + kLimitSlack - value) / kTwoPi);
  if (k_low > k_high) return std::nullopt;
  const double k = std::clamp(std::round((target - value) / kTwoPi), k_low, k_high);
  return std::clamp(value + kTwoPi * k, q_min, q_max);
}

// base_R_3 = Rz(θ1) Ry(−θ23), written out (θ1 by its cosine and sine).
Eigen::Matrix3d armRotation(double c1, double s1, double theta23) {
  const double c23 = std::cos(theta23), s23 = std::sin(theta23);
  Eigen::Matrix3d r;
  r << c1 * c23, -s1, -c1 * s23,  //
      s1 * c23, c1, -s1 * s23,    //
      s23, 0.0, c23;
  return r;
}

void requireFinite(const PumaJoints& q, const char* what) {
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(q[i]))
      throw std::invalid_argument(std::string("Puma560: ") + what + "[" + std::to_string(i) +
                                  "] is not finite (" + full(q[i]) + ")");
}

}  // namespace

DhChain puma560Chain() {
  // Corke, Robotics Toolbox, mdl_puma560 (standard DH), without the pedestal.
  std::vector<DhJoint> joints = {
      {"waist", 0.0, kPi / 2, 0.0, 0.0, -160 * kDegree, 160 * kDegree},
      {"shoulder", 0.4318, 0.0, 0.0, 0.0, -45 * kDegree, 225 * kDegree},
      {"elbow", 0.0203, -kPi / 2, 0.15005, 0.0, -225 * kDegree, 45 * kDegree},
      {"wrist_roll", 0.0, kPi / 2, 0.4318, 0.0, -110 * kDegree, 170 * kDegree},
      {"wrist_bend", 0.0, -kPi / 2, 0.0, 0.0, -100 * kDegree, 100 * kDegree},
      {"flange", 0.0, 0.0, 0.0, 0.0, -266 * kDegree, 266 * kDegree},
  };
  return DhChain(std::move(joints));
}

std::string_view describe(IkStatus status) {
  switch (status) {
    case IkStatus::Solved:
      return "solved";
    case IkStatus::WristCentreTooFar:
      return "wrist centre out of reach";
    case IkStatus::WristCentreTooNear:
      return "wrist centre too close to the shoulder";
    case IkStatus::WristCentreInsideOffset:
      return "wrist centre closer to the joint-1 axis than the shoulder offset";
    case IkStatus::OutsideJointLimits:
      return "no solution within the joint limits";
  }
  return "unknown IK status";
}

Puma560::Puma560(DhChain chain, SingularityTolerances tolerances)
    : chain_(std::move(chain)), tolerances_(tolerances) {
  if (chain_.dof() != 6)
    throw std::invalid_argument("Puma560: the chain has " + std::to_string(chain_.dof()) +
                                " joints, the PUMA 560 has 6");
  // The closed form below rests on this structure: joints 2 and 3 parallel and perpendicular
  // to joint 1, and the last three axes meeting in one point (a spherical wrist).
  const double alphas[6] = {kPi / 2, 0.0, -kPi / 2, kPi / 2, -kPi / 2, 0.0};
  for (std::size_t i = 0; i < 6; ++i)
    if (std::abs(wrapAngle(chain_.joint(i).alpha - alphas[i])) > 1e-9)
      throw std::invalid_argument("Puma560: joint " + std::to_string(i + 1) + " alpha is " +
                                  full(chain_.joint(i).alpha) + " rad, the PUMA structure needs " +
                                  full(alphas[i]));
  const struct {
    const char* name;
    double value;
  } zeros[] = {{"joint 1 a", chain_.joint(0).a}, {"joint 2 d", chain_.joint(1).d},
               {"joint 4 a", chain_.joint(3).a}, {"joint 5 a", chain_.joint(4).a},
               {"joint 5 d", chain_.joint(4).d}, {"joint 6 a", chain_.joint(5).a}};
  for (const auto& zero : zeros)
    if (std::abs(zero.value) > 1e-12)
      throw std::invalid_argument(std::string("Puma560: ") + zero.name + " is " + full(zero.value) +
                                  " m, the PUMA structure needs 0");
  a2_ = chain_.joint(1).a;
  a3_ = chain_.joint(2).a;
  d1_ = chain_.joint(0).d;
  d3_ = chain_.joint(2).d;
  d4_ = chain_.joint(3).d;
  d6_ = chain_.joint(5).d;
  // A negative a2 would mirror the elbow-up/down labels below; no PUMA is built that way.
  if (!(a2_ > 1e-9))
    throw std::invalid_argument("Puma560: joint 2 a is " + full(a2_) +
                                " m, the upper arm length must be positive");
  forearm_ = std::hypot(a3_, d4_);
  forearm_angle_ = std::atan2(d4_, a3_);
  if (!(tolerances_.shoulder >= 0 && tolerances_.elbow >= 0 && tolerances_.wrist >= 0))
    throw std::invalid_argument("Puma560: singularity tolerances must be non-negative");
}

Eigen::Isometry3d Puma560::flangePoseFor(const Eigen::Isometry3d& world_T_tool) const {
  requireRigidTransform(world_T_tool, "Puma560::flangePoseFor: world_T_tool");
  return chain_.world_T_base().inverse(Eigen::Isometry) * world_T_tool *
         chain_.flange_T_tool().inverse(Eigen::Isometry);
}

SingularityReport Puma560::report(double shoulder_distance, double elbow_distance,
                                  double wrist_measure) const {
  SingularityReport r;
  r.shoulder_distance = shoulder_distance;
  r.elbow_distance = elbow_distance;
  r.wrist_measure = wrist_measure;
  r.shoulder = shoulder_distance <= tolerances_.shoulder;
  r.elbow = elbow_distance <= tolerances_.elbow;
  r.wrist = wrist_measure <= tolerances_.wrist;
  return r;
}

SingularityReport Puma560::singularities(const PumaJoints& q) const {
  requireFinite(q, "singularities: q");
  double theta[6];
  for (int i = 0; i < 6; ++i)
    theta[i] = q[i] + chain_.joint(static_cast<std::size_t>(i)).theta_offset;
  const double theta23 = theta[1] + theta[2];
  // Reach of the wrist centre along x1, the same expression the solver inverts.
  const double reach = a2_ * std::cos(theta[1]) + a3_ * std::cos(theta23) - d4_ * std::sin(theta23);
  return report(std::abs(reach), forearm_ * std::abs(std::sin(theta[2] + forearm_angle_)),
                std::abs(std::sin(theta[4])));
}

IkResult Puma560::inverseKinematics(const Eigen::Isometry3d& base_T_flange) const {
  return solve(base_T_flange, chain_.joint(3).theta_offset);
}

IkResult Puma560::inverseKinematics(const Eigen::Isometry3d& base_T_flange,
                                    const PumaJoints& q_reference) const {
  requireFinite(q_reference, "inverseKinematics: q_reference");
  return solve(base_T_flange, q_reference[3] + chain_.joint(3).theta_offset);
}

// Derivation (standard DH, A_i = Rz(θi) Tz(di) Tx(ai) Rx(αi)). With a4 = a5 = d5 = 0 the
// origins of frames 4, 5 and 6 before d6 coincide: the wrist centre is
// p = base_p_flange − d6·z6, and it depends on θ1..θ3 only. Multiplying out A1 A2 A3 Tz(d4):
//   p = Rz(θ1) (X, −d3, 0) + (0, 0, d1 + Y),
//   X = a2 c2 + a3 c23 − d4 s23,   Y = a2 s2 + a3 s23 + d4 c23,
// so (1) joint 1: ρ² = px² + py² = X² + d3², X = ±√(ρ² − d3²) (left/right) and
// θ1 = atan2(py, px) − atan2(−d3, X); (2) in the arm plane (X, Y) is a two-link arm of
// lengths a2 and ℓ = √(a3² + d4²) whose second link points at θ2 + θ3 + β, β = atan2(d4, a3):
// γ = θ3 + β = ±acos((X² + Y² − a2² − ℓ²) / (2 a2 ℓ)) (elbow up/down), and
// θ2 = atan2(Y, X) − atan2(ℓ sin γ, a2 + ℓ cos γ). (3) The wrist: R03 = Rz(θ1) Ry(−θ23) and
// R36 = R03ᵀ R06 = Rz(θ4) Ry(−θ5) Rz(θ6) (A4 A5 A6 with α4 = π/2, α5 = −π/2), a ZYZ Euler
// set with a mirrored middle angle: its third column (−c4 s5, −s4 s5, c5) gives θ4 up to the
// half-turn flip, and Rz(−θ4) R36 = Ry(−θ5) Rz(θ6) gives θ5 and θ6 exactly whatever θ4 is, so
// the pose is reproduced even where θ4 is poorly determined (θ5 near 0).
IkResult Puma560::solve(const Eigen::Isometry3d& base_T_flange, double theta4_if_singular) const {
  requireRigidTransform(base_T_flange, "Puma560::inverseKinematics: base_T_flange");
  const Eigen::Matrix3d base_R_flange = base_T_flange.linear();
  const Eigen::Vector3d wrist =
      base_T_flange.translation() - d6_ * base_R_flange.col(2) - Eigen::Vector3d(0, 0, d1_);

  IkResult result;
  const double rho = std::hypot(wrist.x(), wrist.y());
  const double offset = std::abs(d3_);
  if (rho < offset - kReachSlack) {
    result.status = IkStatus::WristCentreInsideOffset;
    result.workspace_violation = offset - rho;
    return result;
  }
  // (ρ − d)(ρ + d) rather than ρ² − d² keeps X accurate near the shoulder singularity.
  const double reach = std::sqrt(std::max(0.0, (rho - offset) * (rho + offset)));
  const double height = wrist.z();
  const double r = std::hypot(reach, height);
  const double r_max = std::abs(a2_) + forearm_;
  const double r_min = std::abs(std::abs(a2_) - forearm_);
  if (r > r_max + kReachSlack) {
    result.status = IkStatus::WristCentreTooFar;
    result.workspace_violation = r - r_max;
    return result;
  }
  if (r < r_min - kReachSlack) {
    result.status = IkStatus::WristCentreTooNear;
    result.workspace_violation = r_min - r;
    return result;
  }
  const double cos_gamma =
      std::clamp((r * r - a2_ * a2_ - forearm_ * forearm_) / (2.0 * a2_ * forearm_), -1.0, 1.0);
  const double gamma_magnitude = std::acos(cos_gamma);
  const double elbow_distance = forearm_ * std::sin(gamma_magnitude);
  const double phi = std::atan2(wrist.y(), wrist.x());

  result.solutions.reserve(8);
  for (ShoulderConfig shoulder : {ShoulderConfig::Left, ShoulderConfig::Right}) {
    const double side = shoulder == ShoulderConfig::Left ? 1.0 : -1.0;
    const double x = side * reach;
    const double theta1 = phi - std::atan2(-d3_, x);
    const double c1 = std::cos(theta1), s1 = std::sin(theta1);
    for (ElbowConfig elbow : {ElbowConfig::Up, ElbowConfig::Down}) {
      // The elbow is above the shoulder–wrist line when (wrist × elbow) in the (x1, z0) plane
      // has the sign of X, and that cross product is −a2 ℓ sin γ.
      const double gamma = (elbow == ElbowConfig::Up ? -side : side) * gamma_magnitude;
      const double theta3 = gamma - forearm_angle_;
      const double theta2 = std::atan2(height, x) - std::atan2(forearm_ * std::sin(gamma),
                                                               a2_ + forearm_ * std::cos(gamma));
      const double theta23 = theta2 + theta3;
      const Eigen::Matrix3d r36 = armRotation(c1, s1, theta23).transpose() * base_R_flange;
      const double wrist_measure = std::hypot(r36(0, 2), r36(1, 2));
      const double theta4_noflip = wrist_measure < kWristDegenerate
                                       ? theta4_if_singular
                                       : std::atan2(-r36(1, 2), -r36(0, 2));
      const SingularityReport singularity = report(reach, elbow_distance, wrist_measure);
      // The entries of Rz(−θ4) R36 = Ry(−θ5) Rz(θ6) that hold θ5 and θ6; the flipped wrist is
      // (θ4 + π, −θ5, θ6 + π), the same rotation.
      const double c4 = std::cos(theta4_noflip), s4 = std::sin(theta4_noflip);
      const double theta5_noflip = std::atan2(-(c4 * r36(0, 2) + s4 * r36(1, 2)), r36(2, 2));
      const double theta6_noflip =
          std::atan2(c4 * r36(1, 0) - s4 * r36(0, 0), c4 * r36(1, 1) - s4 * r36(0, 1));
      for (WristConfig wrist_config : {WristConfig::NoFlip, WristConfig::Flip}) {
        const bool flip = wrist_config == WristConfig::Flip;
        const double theta4 = theta4_noflip + (flip ? kPi : 0.0);
        const double theta5 = flip ? -theta5_noflip : theta5_noflip;
        const double theta6 = theta6_noflip + (flip ? kPi : 0.0);
        const double theta[6] = {theta1, theta2, theta3, theta4, theta5, theta6};

        IkSolution solution;
        solution.configuration = {shoulder, elbow, wrist_config};
        solution.singularity = singularity;
        solution.within_limits = true;
        for (std::size_t i = 0; i < 6; ++i) {
          const DhJoint& joint = chain_.joint(i);
          const double q = wrapAngle(theta[i] - joint.theta_offset);
          const std::optional<double> fitted = fitIntoLimits(q, joint.q_min, joint.q_max, 0.0);
          solution.q[static_cast<Eigen::Index>(i)] = fitted.value_or(q);
          solution.joint_within_limits[i] = fitted.has_value();
          solution.within_limits = solution.within_limits && fitted.has_value();
        }
        result.solutions.push_back(solution);
      }
    }
  }
  return result;
}

NearestIkResult Puma560::nearestSolution(const Eigen::Isometry3d& base_T_flange,
                                         const PumaJoints& q_reference,
                                         const PumaJoints& weights) const {
  requireFinite(q_reference, "nearestSolution: q_reference");
  requireFinite(weights, "nearestSolution: weights");
  if ((weights.array() < 0.0).any())
    throw std::invalid_argument("Puma560: nearestSolution: weights must be non-negative");

  NearestIkResult nearest;
  IkResult all = inverseKinematics(base_T_flange, q_reference);
  if (!all.reachable()) {
    nearest.status = all.status;
    return nearest;
  }
  for (IkSolution& candidate : all.solutions) {
    if (!candidate.within_limits) continue;
    double distance = 0.0;
    for (std::size_t i = 0; i < 6; ++i) {
      const auto index = static_cast<Eigen::Index>(i);
      const DhJoint& joint = chain_.joint(i);
      candidate.q[index] =
          *fitIntoLimits(candidate.q[index], joint.q_min, joint.q_max, q_reference[index]);
      const double delta = candidate.q[index] - q_reference[index];
      distance += weights[index] * delta * delta;
    }
    if (!nearest.solution || distance < nearest.weighted_distance) {
      nearest.solution = candidate;
      nearest.weighted_distance = distance;
    }
  }
  nearest.status = nearest.solution ? IkStatus::Solved : IkStatus::OutsideJointLimits;
  return nearest;
}

}  // namespace srps::modeling
