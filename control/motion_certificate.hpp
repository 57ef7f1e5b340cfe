#pragma once

#include "modeling/robots/puma560.hpp"
#include "modeling/world/robot_clearance.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace srps::control {

// A limit on how far a carried object's axis may tilt from up (the scene's orientation
// constraint, with the object's axis expressed in the palm frame).
struct TiltLimit {
  Eigen::Vector3d palm_axis = Eigen::Vector3d::UnitZ();  // unit, palm frame
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();         // unit, world
  double max_angle = 0.0;                                // rad
};

// How far (rad) the limited axis points from up with the palm at world_R_palm.
double tiltFromUp(const TiltLimit& limit, const Eigen::Matrix3d& world_R_palm);

struct MotionCertificateOptions {
  // Every part keeps at least this far from what it must avoid along the whole motion (m). It
  // also absorbs the distance solver's tolerance.
  double min_clearance = 0.001;
  // Bisection depth at which a segment that is still not proven counts as unprovable: its
  // clearance is then within a hair of min_clearance somewhere.
  int max_depth = 40;
  std::optional<TiltLimit> tilt;
};

enum class CertificateStatus {
  free,       // proven: nothing comes nearer than min_clearance, the tilt stays within its limit
  collides,   // a configuration on the motion overlaps something
  too_close,  // a configuration on the motion comes nearer than min_clearance
  tilts,      // a configuration on the motion tilts the carried object past its limit
};

struct MotionCertificate {
  CertificateStatus status = CertificateStatus::free;
  bool proven() const { return status == CertificateStatus::free; }
  // For a failure: the configuration where it was found, the segment it lies on (index of its
  // first waypoint) and what came too near ("hand and table", "elbow.a and shelf").
  modeling::PumaJoints at = modeling::PumaJoints::Zero();
  std::size_t segment = 0;
  std::string what;
  double least_clearance = 0.0;  // m, the smallest lower bound evaluated
  std::size_t evaluations = 0;   // clearance evaluations made
};

// Proves straight joint-space segments free by bisection on conservative advancement: a segment
// from a to b is free when, for every part, clearance(a) + clearance(b) − displacement(a, b)
// ≥ 2 · min_clearance (a point of the part at fraction t has moved at most t·D from a and
// (1 − t)·D from b, so it keeps at least the average less D / 2); for a self pair the
// displacement is the bound on how much the two parts' distance changes (only the joints between
// their links count); and likewise for the tilt margin, which changes at most Σ|Δq_i| (the
// palm's turn is bounded by the joints' turns). A segment that does not pass is split at its
// middle, recursively. The proof covers the continuous motion, not samples of it.
class MotionCertifier {
 public:
  MotionCertifier(const modeling::RobotClearance& clearance, MotionCertificateOptions options = {});

  // The polyline through `waypoints` (at least one), segment by segment.
  MotionCertificate certify(const std::vector<modeling::PumaJoints>& waypoints) const;
  MotionCertificate certify(const modeling::PumaJoints& from, const modeling::PumaJoints& to) const;

  // The tilt of the carried object's axis from up at q (rad), 0 without a limit.
  double tilt(const modeling::PumaJoints& q) const;

 private:
  struct Sample;
  Sample evaluate(const modeling::PumaJoints& q, MotionCertificate& certificate) const;
  bool segment(const Sample& a, const Sample& b, int depth, MotionCertificate& certificate) const;
  std::optional<CertificateStatus> failure(const Sample& s, MotionCertificate& certificate) const;

  const modeling::RobotClearance& clearance_;
  MotionCertificateOptions options_;
};

const char* describe(CertificateStatus status);

}  // namespace srps::control
