#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <string>
#include <vector>

namespace srps::modeling {

// One revolute joint of a serial chain in standard (distal) Denavit–Hartenberg form: frame i sits
// at the distal end of link i and
//   link_{i-1}_T_link_i = A_i = Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i),   θ_i = q_i + theta_offset.
// The joint value q_i is what the controller commands and what the limits bound.
struct DhJoint {
  std::string name;
  double a = 0.0;             // m, along x_i (common normal between z_{i-1} and z_i)
  double alpha = 0.0;         // rad, about x_i (twist from z_{i-1} to z_i)
  double d = 0.0;             // m, along z_{i-1}
  double theta_offset = 0.0;  // rad, added to q_i
  double q_min = 0.0;         // rad
  double q_max = 0.0;         // rad
};

// Every frame of one forward-kinematics evaluation.
struct ChainFrames {
  // base_T_link[i] is base_T_link_{i+1}: the frame at the distal end of link i+1, i = 0..n-1.
  std::vector<Eigen::Isometry3d> base_T_link;
  Eigen::Isometry3d base_T_flange = Eigen::Isometry3d::Identity();  // = base_T_link_n
  Eigen::Isometry3d world_T_tool = Eigen::Isometry3d::Identity();
};

// A serial chain of revolute joints, its mounting in the world and the tool on its flange.
// Construction throws std::invalid_argument for a chain no robot can have (no joints, a
// non-finite parameter, q_min > q_max, a base or tool transform that is not rigid).
class DhChain {
 public:
  explicit DhChain(std::vector<DhJoint> joints,
                   const Eigen::Isometry3d& world_T_base = Eigen::Isometry3d::Identity(),
                   const Eigen::Isometry3d& flange_T_tool = Eigen::Isometry3d::Identity());

  std::size_t dof() const { return joints_.size(); }
  const std::vector<DhJoint>& joints() const { return joints_; }
  const DhJoint& joint(std::size_t index) const;  // 0-based: joint(0) is joint 1

  const Eigen::Isometry3d& world_T_base() const { return world_T_base_; }
  const Eigen::Isometry3d& flange_T_tool() const { return flange_T_tool_; }
  void setWorldTBase(const Eigen::Isometry3d& world_T_base);
  void setFlangeTTool(const Eigen::Isometry3d& flange_T_tool);

  // A_{index+1} = link_{index}_T_link_{index+1} at joint value q (offset applied here).
  Eigen::Isometry3d linkTransform(std::size_t index, double q) const;

  // The joint vectors below must hold dof() finite values; anything else is misuse and throws
  // std::invalid_argument naming the function and the offending joint.
  ChainFrames forwardKinematics(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  Eigen::Isometry3d base_T_flange(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  Eigen::Isometry3d world_T_tool(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  // Whether every q_i lies in [q_min − tolerance, q_max + tolerance].
  bool withinLimits(const Eigen::Ref<const Eigen::VectorXd>& q, double tolerance = 0.0) const;

 private:
  void checkJointVector(const Eigen::Ref<const Eigen::VectorXd>& q, const char* caller) const;

  std::vector<DhJoint> joints_;
  Eigen::Isometry3d world_T_base_;
  Eigen::Isometry3d flange_T_tool_;
};

// Throws std::invalid_argument("<what>: ...") unless `pose` is finite with an orthonormal,
// right-handed rotation (to 1e-9): Eigen::Isometry3d does not enforce it, and a skewed
// "rotation" would silently corrupt every frame composed with it.
void requireRigidTransform(const Eigen::Isometry3d& pose, const std::string& what);

}  // namespace srps::modeling
