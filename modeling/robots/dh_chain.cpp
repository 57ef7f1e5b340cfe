#include "modeling/robots/dh_chain.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace srps::modeling {
namespace {

std::string jointLabel(std::size_t index, const DhJoint& joint) {
  std::string label = "joint " + std::to_string(index + 1);
  if (!joint.name.empty()) label += " '" + joint.name + "'";
  return label;
}

std::string full(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

}  // namespace

void requireRigidTransform(const Eigen::Isometry3d& pose, const std::string& what) {
  if (!pose.matrix().allFinite())
    throw std::invalid_argument(what + ": transform has a non-finite entry");
  const Eigen::Matrix3d rotation = pose.linear();
  const double orthogonality =
      (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthogonality > 1e-9 || rotation.determinant() < 0.0) {
    std::ostringstream out;
    out.precision(17);
    out << what
        << ": rotation is not orthonormal and right-handed (|RᵀR − I|max = " << orthogonality
        << ", det = " << rotation.determinant() << "):\n"
        << pose.matrix();
    throw std::invalid_argument(out.str());
  }
}

DhChain::DhChain(std::vector<DhJoint> joints, const Eigen::Isometry3d& world_T_base,
                 const Eigen::Isometry3d& flange_T_tool)
    : joints_(std::move(joints)) {
  if (joints_.empty()) throw std::invalid_argument("DhChain: a chain needs at least one joint");
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const DhJoint& joint = joints_[i];
    const std::pair<const char*, double> fields[] = {{"a", joint.a},
                                                     {"alpha", joint.alpha},
                                                     {"d", joint.d},
                                                     {"theta_offset", joint.theta_offset}};
    for (const auto& [field, value] : fields)
      if (!std::isfinite(value))
        throw std::invalid_argument("DhChain: " + jointLabel(i, joint) + ": " + field +
                                    " is not finite (" + full(value) + ")");
    // Infinite limits are allowed (a continuous joint); NaN or an empty interval is not.
    if (std::isnan(joint.q_min) || std::isnan(joint.q_max) || joint.q_min > joint.q_max)
      throw std::invalid_argument("DhChain: " + jointLabel(i, joint) + ": limits [" +
                                  full(joint.q_min) + ", " + full(joint.q_max) +
                                  "] rad are not an interval");
  }
  setWorldTBase(world_T_base);
  setFlangeTTool(flange_T_tool);
}

const DhJoint& DhChain::joint(std::size_t index) const {
  if (index >= joints_.size())
    throw std::out_of_range("DhChain::joint: index " + std::to_string(index) + " of a " +
                            std::to_string(joints_.size()) + "-joint chain");
  return joints_[index];
}

void DhChain::setWorldTBase(const Eigen::Isometry3d& world_T_base) {
  requireRigidTransform(world_T_base, "DhChain: world_T_base");
  world_T_base_ = world_T_base;
}

void DhChain::setFlangeTTool(const Eigen::Isometry3d& flange_T_tool) {
  requireRigidTransform(flange_T_tool, "DhChain: flange_T_tool");
  flange_T_tool_ = flange_T_tool;
}

Eigen::Isometry3d DhChain::linkTransform(std::size_t index, double q) const {
  const DhJoint& j = joint(index);
  // Rz(θ) Tz(d) Tx(a) Rx(α) multiplied out once: the columns are x_i, y_i, z_i of frame i and
  // its origin, all in frame i−1 (standard DH, Spong/Corke form).
  const double theta = q + j.theta_offset;
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(j.alpha), sa = std::sin(j.alpha);
  Eigen::Isometry3d link;
  link.matrix() << ct, -st * ca, st * sa, j.a * ct,  //
      st, ct * ca, -ct * sa, j.a * st,               //
      0.0, sa, ca, j.d,                              //
      0.0, 0.0, 0.0, 1.0;
  return link;
}

void DhChain::checkJointVector(const Eigen::Ref<const Eigen::VectorXd>& q,
                               const char* caller) const {
  if (static_cast<std::size_t>(q.size()) != joints_.size())
    throw std::invalid_argument(std::string(caller) + ": expected " +
                                std::to_string(joints_.size()) + " joint values, got " +
                                std::to_string(q.size()));
  for (Eigen::Index i = 0; i < q.size(); ++i)
    if (!std::isfinite(q[i]))
      throw std::invalid_argument(std::string(caller) + ": " +
                                  jointLabel(static_cast<std::size_t>(i), joints_[i]) +
                                  " value is not finite (" + full(q[i]) + ")");
}

ChainFrames DhChain::forwardKinematics(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  checkJointVector(q, "DhChain::forwardKinematics");
  ChainFrames frames;
  frames.base_T_link.reserve(joints_.size());
  Eigen::Isometry3d base_T_link = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    base_T_link = base_T_link * linkTransform(i, q[static_cast<Eigen::Index>(i)]);
    frames.base_T_link.push_back(base_T_link);
  }
  frames.base_T_flange = base_T_link;
  frames.world_T_tool = world_T_base_ * base_T_link * flange_T_tool_;
  return frames;
}

Eigen::Isometry3d DhChain::base_T_flange(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  checkJointVector(q, "DhChain::base_T_flange");
  Eigen::Isometry3d base_T_link = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < joints_.size(); ++i)
    base_T_link = base_T_link * linkTransform(i, q[static_cast<Eigen::Index>(i)]);
  return base_T_link;
}

Eigen::Isometry3d DhChain::world_T_tool(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  return world_T_base_ * base_T_flange(q) * flange_T_tool_;
}

bool DhChain::withinLimits(const Eigen::Ref<const Eigen::VectorXd>& q, double tolerance) const {
  checkJointVector(q, "DhChain::withinLimits");
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const double value = q[static_cast<Eigen::Index>(i)];
    if (value < joints_[i].q_min - tolerance || value > joints_[i].q_max + tolerance) return false;
  }
  return true;
}

}  // namespace srps::modeling
