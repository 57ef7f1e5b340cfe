#pragma once

// Reading the entries that scene files and object libraries share: named objects with a mesh and
// their physical properties, and the helpers behind them. Internal to modeling (yaml-cpp stays
// out of the public headers); every problem is a RobotDescriptionError naming the file, the
// field and the line.

#include "modeling/geometry/mesh.hpp"
#include "modeling/robots/detail/description_reader.hpp"
#include "modeling/world/scene.hpp"

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace srps::modeling {

// Which keys an object entry may carry beside the physical properties.
struct ObjectEntryKeys {
  bool pose = true;                // a scene places its objects; a library does not
  std::vector<std::string> extra;  // read by the caller (a library's `symmetry`)
};

class SceneEntryReader : public DescriptionReader {
 public:
  // Relative paths resolve against `base`; meshes are scaled by `mesh_scale` unless an entry
  // gives its own `scale`.
  SceneEntryReader(std::string file, std::filesystem::path base, double mesh_scale = 1.0)
      : DescriptionReader(std::move(file)), base_(std::move(base)), mesh_scale_(mesh_scale) {}

  // An `objects[]` entry: name (unique in `names`, ignoring case), exactly one of mesh or box,
  // optional scale, pose, mu, mass, centre_of_gravity, stiffness, damping, touchable and
  // orientation_constraint (docs/simulation.md).
  SceneObject object(const YAML::Node& node, const std::string& field, std::set<std::string>& names,
                     const ObjectEntryKeys& keys = {}) const;
  Mesh mesh(const YAML::Node& node, const std::string& field) const;

  YAML::Node sequence(const YAML::Node& node, const std::string& field) const;
  std::filesystem::path path(const YAML::Node& node, const std::string& field) const;
  std::string name(const YAML::Node& node, const std::string& field,
                   std::set<std::string>& seen) const;
  double positive(const YAML::Node& node, const std::string& field) const;
  Eigen::Vector3d size(const YAML::Node& node, const std::string& field) const;
  Eigen::Isometry3d optionalPose(const YAML::Node& parent, const std::string& field) const;

 private:
  // {axis: [x, y, z], max_angle: deg}: the object's axis (its frame) kept within max_angle of up.
  OrientationConstraint orientationConstraint(const YAML::Node& node,
                                              const std::string& field) const;

  std::filesystem::path base_;
  double mesh_scale_ = 1.0;
};

}  // namespace srps::modeling
