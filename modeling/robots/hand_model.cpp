#include "modeling/robots/hand_model.hpp"

#include "modeling/robots/dh_chain.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace srps::modeling {
namespace {

Eigen::Isometry3d rotationAbout(const Eigen::Vector3d& axis, double angle) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  return pose;
}

Eigen::Isometry3d alongZ(double length) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.0, 0.0, length);
  return pose;
}

void requirePositive(double value, const std::string& what) {
  if (!(std::isfinite(value) && value > 0.0))
    throw std::invalid_argument("hand: " + what + " must be a positive length, got " +
                                std::to_string(value));
}

}  // namespace

HandModel::HandModel(HandDescription description) : description_(std::move(description)) {
  if (description_.fingers.empty()) throw std::invalid_argument("hand: it has no fingers");
  for (int axis = 0; axis < 3; ++axis)
    requirePositive(description_.palm_half_extents[axis],
                    "palm half extent " + std::to_string(axis));
  requirePositive(description_.tip_radius, "tip radius");
  requirePositive(description_.phalanx_radius, "phalanx radius");
  if (description_.phalanx_radius > description_.tip_radius)
    throw std::invalid_argument(
        "hand: the phalanx radius exceeds the tip radius, so the fingertip would not be the "
        "first thing to touch");
  requireRigidTransform(description_.flange_T_palm, "hand flange_T_palm");
  for (const FingerDescription& finger : description_.fingers) {
    requireRigidTransform(finger.palm_T_base, "hand finger " + finger.name + " palm_T_base");
    if (finger.lengths[3] <= description_.tip_radius)
      throw std::invalid_argument("hand: finger " + finger.name +
                                  " distal phalanx is not longer than the tip radius");
    for (std::size_t k = 0; k < 4; ++k) {
      requirePositive(finger.lengths[k], "finger " + finger.name + " link " + std::to_string(k));
      if (!(std::isfinite(finger.q_min[k]) && std::isfinite(finger.q_max[k]) &&
            finger.q_min[k] <= finger.q_max[k]))
        throw std::invalid_argument("hand: finger " + finger.name + " joint " + std::to_string(k) +
                                    " has limits [" + std::to_string(finger.q_min[k]) + ", " +
                                    std::to_string(finger.q_max[k]) + "]");
    }
  }
}

const FingerDescription& HandModel::finger(std::size_t index) const {
  if (index >= description_.fingers.size())
    throw std::invalid_argument("hand: finger index " + std::to_string(index) +
                                " out of range (the hand has " +
                                std::to_string(description_.fingers.size()) + ")");
  return description_.fingers[index];
}

FingerFrames HandModel::fingerFrames(std::size_t index, const FingerJoints& q) const {
  const FingerDescription& f = finger(index);
  if (!q.allFinite())
    throw std::invalid_argument("hand: finger " + f.name + " joint values must be finite");
  FingerFrames frames;
  frames.base = f.palm_T_base;
  Eigen::Isometry3d pose =
      f.palm_T_base * rotationAbout(Eigen::Vector3d::UnitX(), q[0]) * alongZ(f.lengths[0]);
  frames.link_end[0] = pose;
  for (int k = 1; k < 4; ++k) {
    pose = pose * rotationAbout(Eigen::Vector3d::UnitY(), q[k]) *
           alongZ(f.lengths[static_cast<std::size_t>(k)]);
    frames.link_end[static_cast<std::size_t>(k)] = pose;
  }
  return frames;
}

Eigen::Vector3d HandModel::tipCentre(std::size_t index, const FingerJoints& q) const {
  return fingerFrames(index, q).link_end[3].translation();
}

bool HandModel::withinLimits(std::size_t index, const FingerJoints& q, double tolerance) const {
  const FingerDescription& f = finger(index);
  for (int k = 0; k < 4; ++k) {
    const auto j = static_cast<std::size_t>(k);
    if (!(q[k] >= f.q_min[j] - tolerance && q[k] <= f.q_max[j] + tolerance)) return false;
  }
  return true;
}

HandConfiguration HandModel::openConfiguration() const {
  HandConfiguration configuration;
  for (const FingerDescription& f : description_.fingers) {
    FingerJoints q;
    for (int k = 0; k < 4; ++k) {
      const auto j = static_cast<std::size_t>(k);
      q[k] = std::clamp(0.0, f.q_min[j], f.q_max[j]);
    }
    configuration.fingers.push_back(q);
  }
  return configuration;
}

HandConfiguration HandModel::releaseConfiguration() const {
  HandConfiguration configuration = openConfiguration();
  for (std::size_t f = 0; f < description_.fingers.size(); ++f)
    if (description_.fingers[f].q_min[1] < 0.0)
      configuration.fingers[f][1] = description_.fingers[f].q_min[1];
  return configuration;
}

HandBodies HandModel::bodies(const Eigen::Isometry3d& world_T_palm,
                             const HandConfiguration& configuration) const {
  if (configuration.fingers.size() != description_.fingers.size())
    throw std::invalid_argument(
        "hand: a configuration of " + std::to_string(configuration.fingers.size()) +
        " fingers for a hand with " + std::to_string(description_.fingers.size()));
  HandBodies bodies;
  bodies.palm.half_extents = description_.palm_half_extents;
  bodies.palm.world_T_box = world_T_palm * alongZ(-description_.palm_half_extents.z());
  const double r = description_.phalanx_radius;
  for (std::size_t i = 0; i < description_.fingers.size(); ++i) {
    const FingerFrames frames = fingerFrames(i, configuration.fingers[i]);
    const std::string& name = description_.fingers[i].name;
    const auto world = [&](const Eigen::Vector3d& palm_point) -> Eigen::Vector3d {
      return world_T_palm * palm_point;
    };
    // The knuckle link moves with the proximal phalanx's abduction, so it is part of segment 1.
    bodies.phalanges.push_back(
        {name + ".1",
         {world(frames.base.translation()), world(frames.link_end[0].translation()), r}});
    for (std::size_t k = 1; k < 4; ++k) {
      Eigen::Vector3d end = frames.link_end[k].translation();
      if (k == 3) end -= description_.tip_radius * frames.link_end[3].linear().col(2);
      bodies.phalanges.push_back({name + "." + std::to_string(k),
                                  {world(frames.link_end[k - 1].translation()), world(end), r}});
    }
    bodies.fingertips.push_back(
        {name + ".3", {world(frames.link_end[3].translation()), description_.tip_radius}});
  }
  return bodies;
}

}  // namespace srps::modeling
