#pragma once

// Reading srps's YAML descriptions (robots, hands, and the scene and library entries that
// modeling/world reads with it): every problem becomes a RobotDescriptionError naming the file,
// the field path and the line and column. Internal to modeling: yaml-cpp stays out of the
// installed headers.

#include "modeling/geometry/roll_pitch_yaw.hpp"
#include "modeling/robots/robot_description.hpp"

#include <yaml-cpp/yaml.h>
#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace srps::modeling {

inline constexpr double kDegree = 0.017453292519943295;  // π / 180

// Reads one description file and turns every problem into a RobotDescriptionError that names
// the file, the field path and, where yaml-cpp knows it, the line and column (1-based).
class DescriptionReader {
 public:
  explicit DescriptionReader(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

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
    requireMapping(node, field, std::vector<std::string>(allowed.begin(), allowed.end()));
  }
  void requireMapping(const YAML::Node& node, const std::string& field,
                      const std::vector<std::string>& allowed) const {
    if (!node.IsMap()) fail(field, "expected a mapping, got " + describeNode(node), node);
    for (const auto& entry : node) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "";
      bool known = false;
      for (const std::string& name : allowed) known = known || key == name;
      if (!known) {
        std::string list;
        for (const std::string& name : allowed) list += (list.empty() ? "" : ", ") + name;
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

 private:
  std::string file_;
};

// Parses the YAML document in `path`; unreadable files and syntax errors throw
// RobotDescriptionError with the position.
YAML::Node loadDescriptionDocument(const std::filesystem::path& path);
// The same for a document held in memory; `source` names it in messages.
YAML::Node parseDescriptionDocument(const std::string& text, const std::string& source);

}  // namespace srps::modeling
