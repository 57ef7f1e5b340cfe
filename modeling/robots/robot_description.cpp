#include "modeling/robots/robot_description.hpp"

#include "modeling/geometry/roll_pitch_yaw.hpp"
#include <yaml-cpp/yaml.h>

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

constexpr double kDegree = std::numbers::pi / 180.0;

// Reads one description file and turns every problem into a RobotDescriptionError that names
// the file, the field path and, where yaml-cpp knows it, the line and column (1-based).
class DescriptionReader {
 public:
  explicit DescriptionReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what,
                         const YAML::Node& where) const {
    std::string message = file_ + ": " + (field.empty() ? "" : field + ": ") + what;
    if (where.IsDefined()) {
      const YAML::Mark mark = where.Mark();
      if (!mark.is_null())
        message += " (line " + std::to_string(mark.line + 1) + ", column " +
                   std::to_string(mark.column + 1) + ")";
    }
    throw RobotDescriptionError(message);
  }

  static std::string describeNode(const YAML::Node& node) {
    switch (node.Type()) {
      case YAML::NodeType::Null:
        return "nothing";
      case YAML::NodeType::Scalar:
        return "'" + node.Scalar() + "'";
      case YAML::NodeType::Sequence:
        return "a sequence";
      case YAML::NodeType::Map:
        return "a mapping";
      default:
        return "an undefined value";
    }
  }

  // The mapping `node` may hold only `allowed` keys: a misspelt key would otherwise be ignored
  // and its default used without a word.
  void requireMapping(const YAML::Node& node, const std::string& field,
                      std::initializer_list<const char*> allowed) const {
    if (!node.IsMap()) fail(field, "expected a mapping, got " + describeNode(node), node);
    for (const auto& entry : node) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "";
      bool known = false;
      for (const char* name : allowed) known = known || key == name;
      if (!known) {
        std::string list;
        for (const char* name : allowed) list += std::string(list.empty() ? "" : ", ") + name;
        fail(field.empty() ? key : field + "." + key,
             "unknown field (expected one of: " + list + ")", entry.first);
      }
    }
  }

  YAML::Node required(const YAML::Node& parent, const char* key, const std::string& field) const {
    const YAML::Node node = parent[key];
    if (!node.IsDefined()) fail(field, "missing", parent);
    return node;
  }

  double number(const YAML::Node& node, const std::string& field) const {
    double value = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value))
      fail(field, "expected a number, got " + describeNode(node), node);
    if (!std::isfinite(value))
      fail(field, "expected a finite number, got " + describeNode(node), node);
    return value;
  }

  std::string text(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(field, "expected a string, got " + describeNode(node), node);
    return node.Scalar();
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& field,
                              std::size_t count) const {
    if (!node.IsSequence() || node.size() != count)
      fail(field,
           "expected a sequence of " + std::to_string(count) + " numbers, got " +
               (node.IsSequence() ? std::to_string(node.size()) + " entries" : describeNode(node)),
           node);
    std::vector<double> values;
    for (std::size_t i = 0; i < count; ++i)
      values.push_back(number(node[i], field + "[" + std::to_string(i) + "]"));
    return values;
  }

  // { translation: [x, y, z] (m), rpy: [roll, pitch, yaw] (deg) } with
  // R = Rz(yaw) Ry(pitch) Rx(roll), the fixed-axis roll–pitch–yaw of URDF.
  Eigen::Isometry3d pose(const YAML::Node& node, const std::string& field) const {
    requireMapping(node, field, {"translation", "rpy"});
    const std::vector<double> t =
        numbers(required(node, "translation", field + ".translation"), field + ".translation", 3);
    const std::vector<double> rpy =
        numbers(required(node, "rpy", field + ".rpy"), field + ".rpy", 3);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = rotationFromRpy(rpy[0] * kDegree, rpy[1] * kDegree, rpy[2] * kDegree);
    pose.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
    return pose;
  }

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

  DhChain chain(const YAML::Node& root) const {
    requireMapping(root, "", {"convention", "base", "tool", "joints"});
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
      throw RobotDescriptionError(file_ + ": " + error.what());
    }
  }

 private:
  std::string file_;
};

}  // namespace

DhChain loadDhChain(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw RobotDescriptionError(file + ": cannot open: " + std::strerror(errno));
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw RobotDescriptionError(file + ": cannot read: is a directory");
  DescriptionReader reader(file);
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::ParserException& error) {
    std::string message = file + ": invalid YAML: " + error.msg;
    if (!error.mark.is_null())
      message += " (line " + std::to_string(error.mark.line + 1) + ", column " +
                 std::to_string(error.mark.column + 1) + ")";
    throw RobotDescriptionError(message);
  }
  try {
    return reader.chain(root);
  } catch (const YAML::Exception& error) {
    // Anything yaml-cpp raises past parsing is still this file's fault, never a crash.
    throw RobotDescriptionError(file + ": " + error.what());
  }
}

}  // namespace srps::modeling
