#include "modeling/robots/finger_ik.hpp"

#include "modeling/robots/detail/angle_wrap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

namespace srps::modeling {
namespace {

constexpr double kPi = std::numbers::pi;

// The flexion plane after abduction: u along the finger's curl direction x, v along the
// abducted z from the knuckle. A link at angle φ points along (sin φ, cos φ).
struct PlanarTask {
  double u = 0.0, v = 0.0;
  std::array<double, 3> lengths{};  // proximal, middle, distal
};

struct PlanarSolution {
  std::array<double, 3> q{};
  bool within_limits = false;
};

// The flexions reaching the target with the distal phalanx at absolute angle phi; both elbow
// branches, the better one (within limits if possible).
std::optional<PlanarSolution> solvePlanar(const PlanarTask& task, double phi,
                                          const FingerDescription& finger) {
  const double wu = task.u - task.lengths[2] * std::sin(phi);
  const double wv = task.v - task.lengths[2] * std::cos(phi);
  const double l1 = task.lengths[0], l2 = task.lengths[1];
  const double cosine = (wu * wu + wv * wv - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  if (!(std::abs(cosine) <= 1.0 + 1e-12)) return std::nullopt;
  const double base = std::acos(std::clamp(cosine, -1.0, 1.0));
  // The two elbow branches q2 = ±base share the wrist's direction and, mirrored, the angle the
  // middle link adds (sin, atan2 odd; cos even): each is computed once.
  const double wrist = std::atan2(wu, wv);
  const double elbow = std::atan2(l2 * std::sin(base), l1 + l2 * std::cos(base));
  std::optional<PlanarSolution> best;
  for (const double sign : {1.0, -1.0}) {
    PlanarSolution solution;
    const double q2 = sign * base;
    const double q1 = wrist - sign * elbow;
    solution.q = {wrapAngle(q1), wrapAngle(q2), wrapAngle(phi - q1 - q2)};
    solution.within_limits = true;
    for (std::size_t k = 0; k < 3; ++k)
      solution.within_limits = solution.within_limits && solution.q[k] >= finger.q_min[k + 1] &&
                               solution.q[k] <= finger.q_max[k + 1];
    if (!best || (solution.within_limits && !best->within_limits)) best = solution;
  }
  return best;
}

// Which distal angles φ cannot do, known without solving them. A placement search asks for
// hundreds of thousands of fingertips, nine in ten out of reach or beyond the limits, and
// solving a distal angle costs four transcendental functions; the scan skips the angles this
// screen rules out and solves the others exactly as before, so the answers are the same (the
// screen says "cannot" only with a margin of 1e-6 rad to spare, far above either computation's
// rounding).
// - Bands, once per abduction root: the wrist W = T − l3 (sin φ, cos φ) is at |W|² = |T|² + l3² −
//   2 l3 |T| cos ψ, ψ = φ − θ with θ the target's direction, and the elbow's flexion q2 =
//   ±acos((|W|² − l1² − l2²) / (2 l1 l2)) follows from |W| alone. So reaching (|W| within
//   l1 ± l2) and q2 within its limits each hold on a band of |ψ|.
// - Then, per angle inside both, the elbow E where the circles |E| = l1 and |W − E| = l2 meet,
//   one point per branch, without trigonometry: q1 is E's direction, q3 the turn from W − E to
//   the distal phalanx; a branch with one of them outside its limits' arc cannot do.
class DistalAngleScreen {
 public:
  DistalAngleScreen(const PlanarTask& task, const FingerDescription& finger) : task_(task) {
    const double l1 = task.lengths[0], l2 = task.lengths[1], l3 = task.lengths[2];
    const double t = std::hypot(task.u, task.v);
    // Far from the knuckle only: on it every φ is alike and the bands degenerate.
    if (!(t > 1e-6) || !(l1 > 0.0) || !(l2 > 0.0) || !(l3 > 0.0)) return;
    active_ = true;
    direction_ = std::atan2(task.u, task.v);
    const double a = l1 * l1 + l2 * l2, c = 2.0 * l1 * l2;
    // |W|² over [low, high] ↦ |ψ| over a band.
    const auto band = [&](double low, double high) {
      const double k_low = (t * t + l3 * l3 - high) / (2.0 * l3 * t);
      const double k_high = (t * t + l3 * l3 - low) / (2.0 * l3 * t);
      if (k_high < -1.0 || k_low > 1.0 || low > high) return Band{};
      return Band{true, std::acos(std::min(1.0, k_high)), std::acos(std::max(-1.0, k_low))};
    };
    reach_ = band(a - c * (1.0 + 1e-12), a + c * (1.0 + 1e-12));
    // The elbow angles q2 = +b and q2 = −b (b in [0, π]) within the limits, as one hull of b.
    for (const double sign : {1.0, -1.0}) {
      const double low = std::max(0.0, sign > 0.0 ? finger.q_min[2] : -finger.q_max[2]);
      const double high = std::min(kPi, sign > 0.0 ? finger.q_max[2] : -finger.q_min[2]);
      if (low > high) continue;
      b_low_ = std::min(b_low_, low);
      b_high_ = std::max(b_high_, high);
    }
    if (b_low_ <= b_high_) limits_ = band(a + c * std::cos(b_high_), a + c * std::cos(b_low_));
    proximal_ = Arc::between(finger.q_min[1], finger.q_max[1]);
    elbow_ = Arc::between(finger.q_min[2], finger.q_max[2]);
    distal_ = Arc::between(finger.q_min[3], finger.q_max[3]);
  }

  enum class Sample { unreachable, beyond_limits, solve };
  Sample classify(double phi) const {
    if (!active_) return Sample::solve;
    const double psi = std::abs(wrapAngle(phi - direction_));
    if (reach_.outside(psi)) return Sample::unreachable;
    if (!reach_.inside(psi)) return Sample::solve;
    if (limits_.outside(psi)) return Sample::beyond_limits;
    return branchesBeyondLimits(phi) ? Sample::beyond_limits : Sample::solve;
  }

 private:
  static constexpr double kMargin = 1e-6;
  struct Band {
    bool any = false;
    double low = 0.0, high = 0.0;
    bool outside(double psi) const { return !any || psi < low - kMargin || psi > high + kMargin; }
    bool inside(double psi) const { return any && psi > low + kMargin && psi < high - kMargin; }
  };
  // The directions (sin q, cos q) of the angles q in [low, high], a span under π − 2 margins;
  // wider (or empty) spans rule nothing out.
  struct Arc {
    bool usable = false;
    Eigen::Vector2d middle = Eigen::Vector2d::Zero();
    double cos_outside = -1.0;  // a unit direction with a smaller dot is outside by the margin
    static Arc between(double low, double high) {
      Arc arc;
      const double half = 0.5 * (high - low);
      if (!(half >= 0.0) || !(half + kMargin < 0.5 * kPi)) return arc;
      const double mid = 0.5 * (low + high);
      arc.usable = true;
      arc.middle = Eigen::Vector2d(std::sin(mid), std::cos(mid));
      arc.cos_outside = std::cos(half + kMargin);
      return arc;
    }
    bool outside(const Eigen::Vector2d& unit) const {
      return usable && unit.dot(middle) < cos_outside;
    }
  };

  // Whether both elbow branches at distal angle φ have a joint outside its limits (by the margin).
  bool branchesBeyondLimits(double phi) const {
    const double l1 = task_.lengths[0], l2 = task_.lengths[1], l3 = task_.lengths[2];
    const Eigen::Vector2d distal(std::sin(phi), std::cos(phi));
    const Eigen::Vector2d wrist = Eigen::Vector2d(task_.u, task_.v) - l3 * distal;
    const double d2 = wrist.squaredNorm(), d = std::sqrt(d2);
    if (!(d > 1e-9)) return false;
    const Eigen::Vector2d along = wrist / d;
    // Turning a direction (sin α, cos α) by +Δ adds Δ to α: the +Δ side is (cos α, −sin α).
    const Eigen::Vector2d side(along.y(), -along.x());
    const double reach = (d2 + l1 * l1 - l2 * l2) / (2.0 * d);
    const double height = std::sqrt(std::max(0.0, l1 * l1 - reach * reach));
    const double cosine = (d2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
    for (const int branch : {0, 1}) {
      // q2 = +b bends the elbow back from W's direction (q1 = θ_W − atan2(l2 sin q2, …)).
      const double sign = branch == 0 ? 1.0 : -1.0;
      // The branch's q2 direction: (sin q2, cos q2) = (sign sin b, cos b).
      const Eigen::Vector2d flexion(sign * std::sqrt(std::max(0.0, 1.0 - cosine * cosine)), cosine);
      if (elbow_.outside(flexion)) continue;
      const Eigen::Vector2d elbow = reach * along - sign * height * side;
      if (proximal_.outside(elbow / l1)) continue;
      const Eigen::Vector2d middle = (wrist - elbow) / l2;
      // q3 is the turn from the middle link's direction to the distal one's.
      const Eigen::Vector2d turn(distal.x() * middle.y() - distal.y() * middle.x(),
                                 distal.dot(middle));
      if (distal_.outside(turn)) continue;
      return false;  // this branch may be within its limits: solve it
    }
    return true;
  }

  PlanarTask task_;
  bool active_ = false;
  double direction_ = 0.0;
  Band reach_, limits_;
  double b_low_ = kPi, b_high_ = 0.0;
  Arc proximal_, elbow_, distal_;
};

// The best flexions for one abduction root: the distal angle φ is the redundancy; the best is
// the approach projected into the flexion plane, else the feasible φ nearest it (the approach
// angle grows with |φ − φ*|).
std::optional<FingerIkResult> solveWithAbduction(const FingerDescription& finger, double q0,
                                                 const Eigen::Vector3d& c, const Eigen::Vector3d& d,
                                                 double window, bool& reachable) {
  const Eigen::Matrix3d abducted =
      Eigen::AngleAxisd(q0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d planar_target = abducted.transpose() * c;
  const Eigen::Vector3d planar_approach = abducted.transpose() * d;
  const PlanarTask task{planar_target.x(),
                        planar_target.z() - finger.lengths[0],
                        {finger.lengths[1], finger.lengths[2], finger.lengths[3]}};
  const double preferred = std::atan2(planar_approach.x(), planar_approach.z());
  // 2.5° steps: a feasible range of distal angles narrower than that between two samples is
  // missed, the price of a quick "no" (the common answer inside a placement search).
  constexpr double kStep = kPi / 72.0;
  // The approach angle is at least |φ − φ*|, so only offsets within the window can do.
  const int steps = 2 * static_cast<int>(std::ceil(std::min(window, kPi) / kStep));
  const DistalAngleScreen screen(task, finger);
  std::optional<double> best_offset;
  for (int step = 0; step <= steps && !best_offset; ++step) {
    // Offsets in order of size: 0, +δ, −δ, +2δ, …
    const double offset = (step % 2 == 1 ? 1.0 : -1.0) * kStep * ((step + 1) / 2);
    const DistalAngleScreen::Sample sample = screen.classify(preferred + offset);
    if (sample == DistalAngleScreen::Sample::unreachable) continue;
    if (sample == DistalAngleScreen::Sample::beyond_limits) {
      reachable = true;
      continue;
    }
    const auto planar = solvePlanar(task, preferred + offset, finger);
    if (!planar) continue;
    reachable = true;
    if (planar->within_limits) best_offset = offset;
  }
  if (!best_offset) return std::nullopt;
  // Bisect between the first feasible offset and its infeasible neighbour towards φ*.
  double feasible = *best_offset;
  if (feasible != 0.0) {
    double infeasible = feasible - std::copysign(kStep, feasible);
    for (int i = 0; i < 40; ++i) {
      const double middle = 0.5 * (feasible + infeasible);
      const auto planar = solvePlanar(task, preferred + middle, finger);
      if (planar && planar->within_limits)
        feasible = middle;
      else
        infeasible = middle;
    }
  }
  const auto planar = solvePlanar(task, preferred + feasible, finger);
  FingerIkResult result;
  result.q = FingerJoints(q0, planar->q[0], planar->q[1], planar->q[2]);
  const double phi = preferred + feasible;
  const Eigen::Vector3d axis = abducted * Eigen::Vector3d(std::sin(phi), 0.0, std::cos(phi));
  result.approach_angle = std::acos(std::clamp(axis.dot(d), -1.0, 1.0));
  return result;
}

}  // namespace

const char* describe(FingerIkStatus status) {
  switch (status) {
    case FingerIkStatus::reached:
      return "reached";
    case FingerIkStatus::out_of_reach:
      return "out of reach";
    case FingerIkStatus::joint_limits:
      return "beyond the joint limits";
    case FingerIkStatus::approach_angle:
      return "approach angle too large";
  }
  return "unknown";
}

FingerIkResult solveFingerIk(const HandModel& hand, std::size_t index,
                             const Eigen::Vector3d& palm_tip_centre,
                             const Eigen::Vector3d& palm_approach, const FingerIkOptions& options) {
  const FingerDescription& finger = hand.finger(index);
  FingerIkResult result;
  if (!palm_tip_centre.allFinite() || !(palm_approach.norm() > 0.0)) return result;
  const Eigen::Isometry3d base_T_palm = finger.palm_T_base.inverse();
  const Eigen::Vector3d c = base_T_palm * palm_tip_centre;
  const Eigen::Vector3d d = (base_T_palm.linear() * palm_approach).normalized();

  // Abduction turns about x, so it must bring the target into the x–z plane of the abducted
  // frame: the point fixes it up to a half turn (a finger curled past the palm plane reaches
  // its tip through the second root).
  const double first_root = (std::hypot(c.y(), c.z()) < 1e-12) ? 0.0 : std::atan2(-c.y(), c.z());
  bool any_reachable = false;
  std::optional<FingerIkResult> best;
  for (const double q0 : {first_root, wrapAngle(first_root + kPi)}) {
    if (q0 < finger.q_min[0] || q0 > finger.q_max[0]) continue;
    bool reachable = false;
    const auto candidate =
        solveWithAbduction(finger, q0, c, d, options.max_approach_angle, reachable);
    any_reachable = any_reachable || reachable;
    if (candidate && (!best || candidate->approach_angle < best->approach_angle)) best = candidate;
  }
  if (!best) {
    result.status = any_reachable ? FingerIkStatus::joint_limits : FingerIkStatus::out_of_reach;
    const auto allowed = [&](double q0) { return q0 >= finger.q_min[0] && q0 <= finger.q_max[0]; };
    if (!allowed(first_root) && !allowed(wrapAngle(first_root + kPi))) {
      // No abduction within the limits brings the point into a flexion plane.
      result.status = FingerIkStatus::joint_limits;
    } else if (options.classify_failures) {
      // Would the finger get there with the distal phalanx pointing anywhere at all?
      for (const double q0 : {first_root, wrapAngle(first_root + kPi)}) {
        if (!allowed(q0)) continue;
        bool reachable = false;
        if (solveWithAbduction(finger, q0, c, d, kPi, reachable))
          result.status = FingerIkStatus::approach_angle;
        if (reachable && result.status == FingerIkStatus::out_of_reach)
          result.status = FingerIkStatus::joint_limits;
      }
    }
    return result;
  }
  result = *best;
  result.status = result.approach_angle <= options.max_approach_angle
                      ? FingerIkStatus::reached
                      : FingerIkStatus::approach_angle;
  return result;
}

}  // namespace srps::modeling
