#include "modeling/world/detail/scene_entry_reader.hpp"

#include "modeling/ascii_case.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/primitive_meshes.hpp"

#include <cmath>

namespace srps::modeling {
YAML::Node SceneEntryReader::sequence(const YAML::Node& node, const std::string& field) const {
  if (!node.IsSequence()) fail(field, "expected a sequence, got " + describeNode(node), node);
  return node;
}

std::filesystem::path SceneEntryReader::path(const YAML::Node& node,
                                             const std::string& field) const {
  const std::string text = this->text(node, field);
  if (text.empty()) fail(field, "expected a file name, got an empty string", node);
  const std::filesystem::path p(text);
  return p.is_absolute() ? p : base_ / p;
}

std::string SceneEntryReader::name(const YAML::Node& node, const std::string& field,
                                   std::set<std::string>& seen) const {
  const YAML::Node n = required(node, "name", field + ".name");
  const std::string value = text(n, field + ".name");
  if (value.empty()) fail(field + ".name", "expected a name, got an empty string", n);
  if (!seen.insert(asciiLower(value)).second)
    fail(field + ".name", "the name '" + value + "' is used twice", n);
  return value;
}

double SceneEntryReader::positive(const YAML::Node& node, const std::string& field) const {
  const double value = number(node, field);
  if (!(value > 0.0)) fail(field, "expected a positive number, got " + describeNode(node), node);
  return value;
}

Eigen::Vector3d SceneEntryReader::size(const YAML::Node& node, const std::string& field) const {
  const std::vector<double> v = numbers(node, field, 3);
  for (std::size_t k = 0; k < 3; ++k)
    if (!(v[k] > 0.0))
      fail(field + "[" + std::to_string(k) + "]", "expected a positive size in metres", node[k]);
  return {v[0], v[1], v[2]};
}

Eigen::Isometry3d SceneEntryReader::optionalPose(const YAML::Node& parent,
                                                 const std::string& field) const {
  return parent["pose"] ? pose(parent["pose"], field + ".pose") : Eigen::Isometry3d::Identity();
}

Mesh SceneEntryReader::mesh(const YAML::Node& node, const std::string& field) const {
  const std::filesystem::path file = path(node, field);
  try {
    Mesh mesh = loadMesh(file);
    if (mesh.empty()) fail(field, "the mesh " + file.string() + " has no triangles", node);
    return mesh;
  } catch (const MeshFileError& error) {
    fail(field, std::string("cannot load the mesh: ") + error.what(), node);
  }
}

SceneObject SceneEntryReader::object(const YAML::Node& node, const std::string& field,
                                     std::set<std::string>& names,
                                     const ObjectEntryKeys& keys) const {
  std::vector<std::string> allowed = {"name",
                                      "mesh",
                                      "scale",
                                      "box",
                                      "mu",
                                      "mass",
                                      "centre_of_gravity",
                                      "stiffness",
                                      "damping",
                                      "touchable",
                                      "orientation_constraint"};
  if (keys.pose) allowed.push_back("pose");
  allowed.insert(allowed.end(), keys.extra.begin(), keys.extra.end());
  requireMapping(node, field, allowed);
  SceneObject object;
  object.name = name(node, field, names);
  if (node["mesh"].IsDefined() == node["box"].IsDefined())
    fail(field, "expected exactly one of 'mesh' (a file) or 'box' (a generated block)", node);
  if (node["mesh"]) {
    object.mesh = mesh(node["mesh"], field + ".mesh");
    object.mesh_source = path(node["mesh"], field + ".mesh").string();
    // A mesh file in other units (millimetres: 0.001) is scaled into metres before anything
    // else, so that the default centre of gravity and every later length are in metres.
    const double scale = node["scale"] ? positive(node["scale"], field + ".scale") : mesh_scale_;
    if (scale != 1.0)
      for (Eigen::Vector3d& v : object.mesh.vertices) v *= scale;
  } else {
    if (node["scale"])
      fail(field + ".scale", "applies to a mesh file only; a box's size is in metres",
           node["scale"]);
    const YAML::Node box = node["box"];
    requireMapping(box, field + ".box", {"size"});
    const Eigen::Vector3d s = size(required(box, "size", field + ".box.size"), field + ".box.size");
    // A block standing on its frame's origin: the footprint centred, the bottom at z = 0.
    object.mesh = makeBox(Eigen::Vector3d(-0.5 * s.x(), -0.5 * s.y(), 0.0),
                          Eigen::Vector3d(0.5 * s.x(), 0.5 * s.y(), s.z()));
    object.mesh_source = "box";
  }
  object.world_T_object = optionalPose(node, field);
  if (node["mu"]) {
    object.mu = number(node["mu"], field + ".mu");
    if (object.mu < 0.0) fail(field + ".mu", "expected a friction coefficient ≥ 0", node["mu"]);
  }
  if (node["mass"]) object.mass = positive(node["mass"], field + ".mass");
  if (node["stiffness"]) object.stiffness = positive(node["stiffness"], field + ".stiffness");
  if (node["damping"]) {
    object.damping = number(node["damping"], field + ".damping");
    if (object.damping < 0.0) fail(field + ".damping", "expected a damping ≥ 0", node["damping"]);
  }
  if (node["centre_of_gravity"]) {
    const std::vector<double> c =
        numbers(node["centre_of_gravity"], field + ".centre_of_gravity", 3);
    object.centre_of_gravity = Eigen::Vector3d(c[0], c[1], c[2]);
  } else {
    const auto centroid = volumeCentroid(object.mesh);
    if (!centroid)
      fail(field,
           "the mesh encloses no positive volume, so its centre of gravity must be given "
           "(centre_of_gravity)",
           node);
    object.centre_of_gravity = *centroid;
  }
  const std::size_t triangles = object.mesh.triangleCount();
  object.touchable.assign(triangles, true);
  if (node["touchable"]) {
    const YAML::Node t = node["touchable"];
    if (t.IsScalar() && t.Scalar() == "all") {
    } else if (t.IsSequence()) {
      object.touchable.assign(triangles, false);
      for (std::size_t i = 0; i < t.size(); ++i) {
        const std::string item = field + ".touchable[" + std::to_string(i) + "]";
        const std::vector<double> range = numbers(t[i], item, 2);
        if (range[0] != std::floor(range[0]) || range[1] != std::floor(range[1]) || range[0] < 0 ||
            range[0] > range[1] || range[1] >= static_cast<double>(triangles))
          fail(item,
               "expected a range [first, last] of triangle indices with 0 ≤ first ≤ last < " +
                   std::to_string(triangles),
               t[i]);
        for (auto k = static_cast<std::size_t>(range[0]); k <= static_cast<std::size_t>(range[1]);
             ++k)
          object.touchable[k] = true;
      }
    } else {
      fail(field + ".touchable",
           "expected 'all' or a sequence of [first, last] triangle ranges, got " + describeNode(t),
           t);
    }
  }
  if (node["orientation_constraint"])
    object.orientation_constraint =
        orientationConstraint(node["orientation_constraint"], field + ".orientation_constraint");
  return object;
}

OrientationConstraint SceneEntryReader::orientationConstraint(const YAML::Node& node,
                                                              const std::string& field) const {
  requireMapping(node, field, {"axis", "max_angle"});
  const std::vector<double> a =
      numbers(required(node, "axis", field + ".axis"), field + ".axis", 3);
  const Eigen::Vector3d axis(a[0], a[1], a[2]);
  if (!(axis.norm() > 1e-9)) fail(field + ".axis", "expected a non-zero direction", node["axis"]);
  const double degrees =
      number(required(node, "max_angle", field + ".max_angle"), field + ".max_angle");
  if (!(degrees > 0.0 && degrees < 180.0))
    fail(field + ".max_angle", "expected an angle in degrees between 0 and 180 (exclusive)",
         node["max_angle"]);
  return OrientationConstraint{axis.normalized(), degrees * 3.14159265358979323846 / 180.0};
}

}  // namespace srps::modeling
