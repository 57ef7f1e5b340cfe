#include "modeling/robots/robot_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace srps::modeling {
namespace {

DhChain withPalmTool(DhChain chain, const HandModel& hand) {
  chain.setFlangeTTool(hand.description().flange_T_palm);
  return chain;
}

// How far the hand reaches from the flange in any posture: the palm's far corners, or a finger
// base plus the stretched finger and its tip.
double handReach(const HandModel& hand) {
  const HandDescription& d = hand.description();
  const Eigen::Isometry3d& flange_T_palm = d.flange_T_palm;
  double reach = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d palm_point((corner & 1 ? 1 : -1) * d.palm_half_extents.x(),
                                     (corner & 2 ? 1 : -1) * d.palm_half_extents.y(),
                                     corner & 4 ? 0.0 : -2.0 * d.palm_half_extents.z());
    reach = std::max(reach, (flange_T_palm * palm_point).norm());
  }
  for (const FingerDescription& f : d.fingers) {
    double length = d.tip_radius;
    for (double l : f.lengths) length += l;
    reach = std::max(reach, (flange_T_palm * f.palm_T_base.translation()).norm() + length);
  }
  return reach;
}

}  // namespace

RobotModel::RobotModel(const DhChain& chain, std::vector<double> link_radii, HandModel hand)
    : arm_(withPalmTool(chain, hand)), link_radii_(std::move(link_radii)), hand_(std::move(hand)) {
  if (link_radii_.size() != arm_.chain().dof())
    throw std::invalid_argument("robot model: " + std::to_string(link_radii_.size()) +
                                " link radii for " + std::to_string(arm_.chain().dof()) + " links");
  for (double r : link_radii_)
    if (!(std::isfinite(r) && r > 0.0))
      throw std::invalid_argument("robot model: a link radius must be positive, got " +
                                  std::to_string(r));
  for (std::size_t i = 0; i < arm_.chain().dof(); ++i) {
    const DhJoint& j = arm_.chain().joint(i);
    const int link = static_cast<int>(i) + 1;
    const bool both = j.d != 0.0 && j.a != 0.0;
    if (j.d != 0.0) segments_.push_back({both ? j.name + ".d" : j.name, link, true});
    if (j.a != 0.0) segments_.push_back({both ? j.name + ".a" : j.name, link, false});
  }
  const double max_radius = *std::max_element(link_radii_.begin(), link_radii_.end());
  const double hand_reach = handReach(hand_);
  reach_from_joint_.assign(arm_.chain().dof(), 0.0);
  double beyond = hand_reach + max_radius;
  for (std::size_t i = arm_.chain().dof(); i-- > 0;) {
    const DhJoint& j = arm_.chain().joint(i);
    beyond += std::abs(j.a) + std::abs(j.d);
    reach_from_joint_[i] = beyond;
  }
  // From the axis of joint i to any point of a body beyond it: the DH lengths from there to the
  // body, but for joint i's own offset d_i, which runs along that axis, and the body's extent.
  const auto along = [&](std::size_t i, std::size_t last) {
    double reach = std::abs(arm_.chain().joint(i).a);
    for (std::size_t j = i + 1; j <= last; ++j)
      reach += std::abs(arm_.chain().joint(j).a) + std::abs(arm_.chain().joint(j).d);
    return reach;
  };
  for (std::size_t link = 1; link <= 6; ++link)
    for (std::size_t i = 0; i < link; ++i)
      link_reach_[link - 1][i] = along(i, link - 1) + link_radii_[link - 1];
  for (std::size_t i = 0; i < 6; ++i) link_reach_[6][i] = along(i, 5) + hand_reach + max_radius;
  for (const FingerDescription& f : hand_.description().fingers) {
    double beyond_finger = hand_.tipRadius();
    std::array<double, 4> reach{};
    for (std::size_t k = 4; k-- > 0;) {
      beyond_finger += f.lengths[k];
      reach[k] = beyond_finger;
    }
    // Joint k turns everything from link k on: reach[k] from its axis at most.
    finger_reach_.insert(finger_reach_.end(), {reach[0], reach[1], reach[2], reach[3]});
  }
}

void RobotModel::bodies(const PumaJoints& q, const HandConfiguration& hand,
                        std::vector<RobotBody>& out) const {
  out.clear();
  const ChainFrames frames = arm_.chain().forwardKinematics(q);
  const Eigen::Isometry3d& world_T_base = arm_.chain().world_T_base();
  Eigen::Isometry3d world_T_previous = world_T_base;
  std::size_t segment = 0;
  for (std::size_t i = 0; i < arm_.chain().dof(); ++i) {
    const DhJoint& j = arm_.chain().joint(i);
    const Eigen::Isometry3d world_T_link = world_T_base * frames.base_T_link[i];
    const Eigen::Vector3d start = world_T_previous.translation();
    const Eigen::Vector3d knee = start + j.d * world_T_previous.linear().col(2);
    const double r = link_radii_[i];
    if (j.d != 0.0)
      out.push_back({segments_[segment++].name, Capsule{start, knee, r}, static_cast<int>(i) + 1});
    if (j.a != 0.0)
      out.push_back({segments_[segment++].name, Capsule{knee, world_T_link.translation(), r},
                     static_cast<int>(i) + 1});
    world_T_previous = world_T_link;
  }
  const Eigen::Isometry3d world_T_palm =
      world_T_base * frames.base_T_flange * hand_.description().flange_T_palm;
  const HandBodies hand_bodies = hand_.bodies(world_T_palm, hand);
  out.push_back({"PALM", hand_bodies.palm, kHandLink});
  // Four capsules per finger: the knuckle link and the proximal phalanx (segment 1), then 2, 3.
  const std::size_t per_finger =
      hand_bodies.phalanges.size() / std::max<std::size_t>(hand_.fingerCount(), 1);
  for (std::size_t k = 0; k < hand_bodies.phalanges.size(); ++k) {
    const int j = static_cast<int>(k % per_finger) - static_cast<int>(per_finger) + 4;
    out.push_back({hand_bodies.phalanges[k].segment, hand_bodies.phalanges[k].capsule, kHandLink,
                   static_cast<int>(k / per_finger), std::max(j, 1)});
  }
  for (std::size_t f = 0; f < hand_bodies.fingertips.size(); ++f)
    out.push_back({hand_bodies.fingertips[f].segment, hand_bodies.fingertips[f].sphere, kHandLink,
                   static_cast<int>(f), 3, true});
}

std::vector<RobotBody> RobotModel::bodies(const PumaJoints& q,
                                          const HandConfiguration& hand) const {
  std::vector<RobotBody> out;
  bodies(q, hand, out);
  return out;
}

double RobotModel::displacementBound(const PumaJoints& from, const PumaJoints& to) const {
  double bound = 0.0;
  for (int i = 0; i < 6; ++i)
    bound += reach_from_joint_[static_cast<std::size_t>(i)] * std::abs(to[i] - from[i]);
  return bound;
}

const std::array<double, 6>& RobotModel::linkReach(int link) const {
  if (link < 1 || link > kHandLink)
    throw std::invalid_argument("robot model: no link " + std::to_string(link));
  return link_reach_[static_cast<std::size_t>(link - 1)];
}

std::array<double, 6> RobotModel::attachedReach(double extent) const {
  std::array<double, 6> reach{};
  for (std::size_t i = 0; i < 6; ++i) {
    reach[i] = std::abs(arm_.chain().joint(i).a) + extent;
    for (std::size_t j = i + 1; j < 6; ++j)
      reach[i] += std::abs(arm_.chain().joint(j).a) + std::abs(arm_.chain().joint(j).d);
  }
  return reach;
}

double RobotModel::fingerDisplacementBound(const HandConfiguration& from,
                                           const HandConfiguration& to) const {
  double bound = 0.0;
  for (std::size_t f = 0; f < from.fingers.size() && f < to.fingers.size(); ++f) {
    double finger = 0.0;
    for (int k = 0; k < 4; ++k)
      finger += finger_reach_[4 * f + static_cast<std::size_t>(k)] *
                std::abs(to.fingers[f][k] - from.fingers[f][k]);
    bound = std::max(bound, finger);
  }
  return bound;
}

}  // namespace srps::modeling
