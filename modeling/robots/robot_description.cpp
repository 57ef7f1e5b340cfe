#include "modeling/robots/robot_description.hpp"

#include "modeling/robots/detail/description_reader.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace srps::modeling {
namespace {

class DhChainReader : public DescriptionReader {
 public:
  using DescriptionReader::DescriptionReader;

  DhJoint joint(const YAML::Node& node, const std::string& field) const {
    requireMapping(node, field, {"name", "type", "a", "alpha", "d", "offset", "limits"});
    DhJoint joint;
    if (node["name"]) joint.name = text(node["name"], field + ".name");
    if (node["type"]) {
      const std::string type = text(node["type"], field + ".type");
      if (type != "revolute")
        fail(field + ".type", "expected 'revolute', got '" + type + "' (only revolute joints)",
             node["type"]);
    }
    joint.a = number(required(node, "a", field + ".a"), field + ".a");
    joint.alpha = number(required(node, "alpha", field + ".alpha"), field + ".alpha") * kDegree;
    joint.d = number(required(node, "d", field + ".d"), field + ".d");
    if (node["offset"]) joint.theta_offset = number(node["offset"], field + ".offset") * kDegree;
    const YAML::Node limits_node = required(node, "limits", field + ".limits");
    const std::vector<double> limits = numbers(limits_node, field + ".limits", 2);
    if (limits[0] > limits[1]) {
      std::ostringstream what;
      what << "minimum " << limits[0] << " deg exceeds maximum " << limits[1] << " deg";
      fail(field + ".limits", what.str(), limits_node);
    }
    joint.q_min = limits[0] * kDegree;
    joint.q_max = limits[1] * kDegree;
    return joint;
  }

  std::vector<double> linkRadii(const YAML::Node& root, std::size_t joints) const {
    if (!root["collision"]) return std::vector<double>(joints, kDefaultLinkRadius);
    const YAML::Node collision = root["collision"];
    requireMapping(collision, "collision", {"link_radii"});
    const YAML::Node radii_node = required(collision, "link_radii", "collision.link_radii");
    const std::vector<double> radii = numbers(radii_node, "collision.link_radii", joints);
    for (std::size_t i = 0; i < radii.size(); ++i)
      if (!(radii[i] > 0.0))
        fail("collision.link_radii[" + std::to_string(i) + "]",
             "expected a positive radius in metres, got " + describeNode(radii_node[i]),
             radii_node[i]);
    return radii;
  }

  DhChain chain(const YAML::Node& root) const {
    requireMapping(root, "", {"convention", "base", "tool", "joints", "collision"});
    const YAML::Node convention = required(root, "convention", "convention");
    if (text(convention, "convention") != "standard_dh")
      fail("convention",
           "expected 'standard_dh' (distal DH, A_i = Rz(theta) Tz(d) Tx(a) Rx(alpha)), got '" +
               convention.Scalar() + "'",
           convention);
    const Eigen::Isometry3d world_T_base =
        root["base"] ? pose(root["base"], "base") : Eigen::Isometry3d::Identity();
    const Eigen::Isometry3d flange_T_tool =
        root["tool"] ? pose(root["tool"], "tool") : Eigen::Isometry3d::Identity();
    const YAML::Node joints_node = required(root, "joints", "joints");
    if (!joints_node.IsSequence() || joints_node.size() == 0)
      fail("joints", "expected a non-empty sequence of joints, got " + describeNode(joints_node),
           joints_node);
    std::vector<DhJoint> joints;
    for (std::size_t i = 0; i < joints_node.size(); ++i)
      joints.push_back(joint(joints_node[i], "joints[" + std::to_string(i) + "]"));
    try {
      return DhChain(std::move(joints), world_T_base, flange_T_tool);
    } catch (const std::invalid_argument& error) {
      throw RobotDescriptionError(file() + ": " + error.what());
    }
  }
};

}  // namespace

DhChain loadDhChain(const std::filesystem::path& path) { return loadRobotDescription(path).chain; }

RobotDescription loadRobotDescription(const std::filesystem::path& path) {
  const YAML::Node root = loadDescriptionDocument(path);
  const DhChainReader reader(path.string());
  try {
    DhChain chain = reader.chain(root);
    std::vector<double> radii = reader.linkRadii(root, chain.dof());
    return {std::move(chain), std::move(radii)};
  } catch (const YAML::Exception& error) {
    // Anything yaml-cpp raises past parsing is still this file's fault, never a crash.
    throw RobotDescriptionError(path.string() + ": " + error.what());
  }
}

}  // namespace srps::modeling
