#pragma once

#include "modeling/robots/hand_model.hpp"

#include <Eigen/Core>

#include <cstddef>

namespace srps::modeling {

enum class FingerIkStatus {
  reached,
  out_of_reach,    // no joint values put the fingertip centre there
  joint_limits,    // only joint values outside the limits do
  approach_angle,  // only with the distal phalanx farther than allowed from the approach direction
};

const char* describe(FingerIkStatus status);

struct FingerIkOptions {
  // The largest angle between the distal phalanx and the direction the fingertip pushes in:
  // past it the contact moves off the hemispherical tip towards the side of the phalanx.
  double max_approach_angle = 1.2217304763960306;  // 70°
  // Whether a failure is told apart (out of reach, limits, approach) by a second, coarse scan of
  // every distal angle; a search that only needs "reached or not" turns it off.
  bool classify_failures = true;
};

struct FingerIkResult {
  FingerIkStatus status = FingerIkStatus::out_of_reach;
  FingerJoints q = FingerJoints::Zero();
  double approach_angle = 0.0;  // rad, between the distal axis and the requested approach
};

// Joint values that put the fingertip sphere's centre at `palm_tip_centre` (palm frame) with the
// distal phalanx as close as the limits allow to `palm_approach` (unit, palm frame: the
// direction the tip pushes, the contact's inward normal). Placing the centre one tip radius
// out along the surface normal from the contact point keeps the sphere tangent to the surface
// there. The task is redundant (4 joints for a point): the abduction is fixed by the point, the
// three flexions by the point and the distal direction, which is chosen nearest the approach.
FingerIkResult solveFingerIk(const HandModel& hand, std::size_t finger,
                             const Eigen::Vector3d& palm_tip_centre,
                             const Eigen::Vector3d& palm_approach,
                             const FingerIkOptions& options = {});

}  // namespace srps::modeling
