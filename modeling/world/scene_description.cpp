#include "modeling/world/scene_description.hpp"

#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/robots/description_reader.hpp"

#include <cctype>
#include <set>
#include <sstream>

namespace srps::modeling {
namespace {

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

class SceneReader : public DescriptionReader {
 public:
  SceneReader(std::string file, std::filesystem::path base) : DescriptionReader(std::move(file)), base_(std::move(base)) {}

  Scene scene(const YAML::Node& root) {
    requireMapping(root, "", {"robot", "support", "obstacles", "objects", "cameras"});
    Scene scene;
    scene.source = file();
    if (root["robot"]) robot(root["robot"], scene);
    if (root["support"]) scene.support = support(root["support"]);
    if (root["obstacles"]) {
      const YAML::Node list = sequence(root["obstacles"], "obstacles");
      for (std::size_t i = 0; i < list.size(); ++i)
        scene.obstacles.push_back(obstacle(list[i], "obstacles[" + std::to_string(i) + "]"));
    }
    if (root["objects"]) {
      const YAML::Node list = sequence(root["objects"], "objects");
      for (std::size_t i = 0; i < list.size(); ++i)
        scene.objects.push_back(object(list[i], "objects[" + std::to_string(i) + "]"));
    }
    if (root["cameras"]) {
      const YAML::Node list = sequence(root["cameras"], "cameras");
      std::set<std::string> seen;
      for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string field = "cameras[" + std::to_string(i) + "]";
        requireMapping(list[i], field, {"name", "file"});
        SceneCamera camera;
        camera.name = name(list[i], field, seen);
        camera.file = path(required(list[i], "file", field + ".file"), field + ".file");
        scene.cameras.push_back(std::move(camera));
      }
    }
    return scene;
  }

 private:
  YAML::Node sequence(const YAML::Node& node, const std::string& field) const {
    if (!node.IsSequence()) fail(field, "expected a sequence, got " + describeNode(node), node);
    return node;
  }

  std::filesystem::path path(const YAML::Node& node, const std::string& field) const {
    const std::string text = this->text(node, field);
    if (text.empty()) fail(field, "expected a file name, got an empty string", node);
    const std::filesystem::path p(text);
    return p.is_absolute() ? p : base_ / p;
  }

  std::string name(const YAML::Node& node, const std::string& field, std::set<std::string>& seen) const {
    const YAML::Node n = required(node, "name", field + ".name");
    const std::string value = text(n, field + ".name");
    if (value.empty()) fail(field + ".name", "expected a name, got an empty string", n);
    if (!seen.insert(lower(value)).second) fail(field + ".name", "the name '" + value + "' is used twice", n);
    return value;
  }

  double positive(const YAML::Node& node, const std::string& field) const {
    const double value = number(node, field);
    if (!(value > 0.0)) fail(field, "expected a positive number, got " + describeNode(node), node);
    return value;
  }

  Eigen::Vector3d size(const YAML::Node& node, const std::string& field) const {
    const std::vector<double> v = numbers(node, field, 3);
    for (std::size_t k = 0; k < 3; ++k)
      if (!(v[k] > 0.0)) fail(field + "[" + std::to_string(k) + "]", "expected a positive size in metres", node[k]);
    return {v[0], v[1], v[2]};
  }

  Eigen::Isometry3d optionalPose(const YAML::Node& parent, const std::string& field) const {
    return parent["pose"] ? pose(parent["pose"], field + ".pose") : Eigen::Isometry3d::Identity();
  }

  Mesh mesh(const YAML::Node& node, const std::string& field) const {
    const std::filesystem::path file = path(node, field);
    try {
      Mesh mesh = loadMesh(file);
      if (mesh.empty()) fail(field, "the mesh " + file.string() + " has no triangles", node);
      return mesh;
    } catch (const MeshFileError& error) {
      fail(field, std::string("cannot load the mesh: ") + error.what(), node);
    }
  }

  void robot(const YAML::Node& node, Scene& scene) const {
    requireMapping(node, "robot", {"description", "hand", "base"});
    if (node["description"]) scene.robot_file = path(node["description"], "robot.description");
    if (node["hand"]) scene.hand_file = path(node["hand"], "robot.hand");
    if (node["base"]) scene.world_T_base = pose(node["base"], "robot.base");
  }

  Support support(const YAML::Node& node) const {
    requireMapping(node, "support", {"name", "plane", "box"});
    Support support;
    if (node["name"]) support.name = text(node["name"], "support.name");
    if (node["plane"].IsDefined() == node["box"].IsDefined())
      fail("support", "expected exactly one of 'plane' (a half-space) or 'box'", node);
    if (node["plane"]) {
      const YAML::Node plane = node["plane"];
      requireMapping(plane, "support.plane", {"height"});
      support.height = number(required(plane, "height", "support.plane.height"), "support.plane.height");
      support.shape = HalfSpace{Eigen::Vector3d::UnitZ(), support.height};
    } else {
      const YAML::Node box_node = node["box"];
      requireMapping(box_node, "support.box", {"pose", "size"});
      OrientedBox box;
      box.world_T_box = optionalPose(box_node, "support.box");
      box.half_extents = 0.5 * size(required(box_node, "size", "support.box.size"), "support.box.size");
      support.up = box.world_T_box.linear().col(2);
      support.height = support.up.dot(box.world_T_box.translation()) + box.half_extents.z();
      support.shape = box;
    }
    return support;
  }

  Obstacle obstacle(const YAML::Node& node, const std::string& field) {
    requireMapping(node, field, {"name", "box", "cylinder", "mesh", "pose"});
    Obstacle obstacle;
    obstacle.name = name(node, field, names_);
    const int kinds = node["box"].IsDefined() + node["cylinder"].IsDefined() + node["mesh"].IsDefined();
    if (kinds != 1) fail(field, "expected exactly one of 'box', 'cylinder' or 'mesh'", node);
    const Eigen::Isometry3d world_T_obstacle = optionalPose(node, field);
    if (node["box"]) {
      const YAML::Node box = node["box"];
      requireMapping(box, field + ".box", {"size"});
      obstacle.shape = OrientedBox{world_T_obstacle, 0.5 * size(required(box, "size", field + ".box.size"), field + ".box.size")};
    } else if (node["cylinder"]) {
      const YAML::Node c = node["cylinder"];
      requireMapping(c, field + ".cylinder", {"radius", "length"});
      obstacle.shape = Cylinder{world_T_obstacle, positive(required(c, "radius", field + ".cylinder.radius"), field + ".cylinder.radius"),
                                positive(required(c, "length", field + ".cylinder.length"), field + ".cylinder.length")};
    } else {
      obstacle.shape = PlacedMesh{mesh(node["mesh"], field + ".mesh"), world_T_obstacle};
    }
    return obstacle;
  }

  SceneObject object(const YAML::Node& node, const std::string& field) {
    requireMapping(node, field, {"name", "mesh", "box", "pose", "mu", "mass", "centre_of_gravity", "stiffness",
                                 "damping", "touchable", "orientation_constraint"});
    SceneObject object;
    object.name = name(node, field, names_);
    if (node["mesh"].IsDefined() == node["box"].IsDefined())
      fail(field, "expected exactly one of 'mesh' (a file) or 'box' (a generated block)", node);
    if (node["mesh"]) {
      object.mesh = mesh(node["mesh"], field + ".mesh");
      object.mesh_source = path(node["mesh"], field + ".mesh").string();
    } else {
      const YAML::Node box = node["box"];
      requireMapping(box, field + ".box", {"size"});
      const Eigen::Vector3d s = size(required(box, "size", field + ".box.size"), field + ".box.size");
      // A block standing on its frame's origin: the footprint centred, the bottom at z = 0.
      object.mesh = makeBox(Eigen::Vector3d(-0.5 * s.x(), -0.5 * s.y(), 0.0), Eigen::Vector3d(0.5 * s.x(), 0.5 * s.y(), s.z()));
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
      const std::vector<double> c = numbers(node["centre_of_gravity"], field + ".centre_of_gravity", 3);
      object.centre_of_gravity = Eigen::Vector3d(c[0], c[1], c[2]);
    } else {
      const auto centroid = volumeCentroid(object.mesh);
      if (!centroid)
        fail(field, "the mesh encloses no positive volume, so its centre of gravity must be given (centre_of_gravity)",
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
          for (auto k = static_cast<std::size_t>(range[0]); k <= static_cast<std::size_t>(range[1]); ++k)
            object.touchable[k] = true;
        }
      } else {
        fail(field + ".touchable", "expected 'all' or a sequence of [first, last] triangle ranges, got " + describeNode(t), t);
      }
    }
    if (node["orientation_constraint"]) object.orientation_constraint = orientationConstraint(node["orientation_constraint"], field + ".orientation_constraint");
    return object;
  }

  // {axis: [x, y, z], max_angle: deg}: the object's axis (its frame) kept within max_angle of up.
  OrientationConstraint orientationConstraint(const YAML::Node& node, const std::string& field) const {
    requireMapping(node, field, {"axis", "max_angle"});
    const std::vector<double> a = numbers(required(node, "axis", field + ".axis"), field + ".axis", 3);
    const Eigen::Vector3d axis(a[0], a[1], a[2]);
    if (!(axis.norm() > 1e-9)) fail(field + ".axis", "expected a non-zero direction", node["axis"]);
    const double degrees = number(required(node, "max_angle", field + ".max_angle"), field + ".max_angle");
    if (!(degrees > 0.0 && degrees < 180.0))
      fail(field + ".max_angle", "expected an angle in degrees between 0 and 180 (exclusive)", node["max_angle"]);
    return OrientationConstraint{axis.normalized(), degrees * 3.14159265358979323846 / 180.0};
  }

  std::filesystem::path base_;
  std::set<std::string> names_;  // obstacles and objects share one namespace
};

Scene read(const YAML::Node& root, const std::string& source, const std::filesystem::path& base) {
  SceneReader reader(source, base);
  try {
    return reader.scene(root);
  } catch (const YAML::Exception& error) {
    throw RobotDescriptionError(source + ": " + error.what());
  }
}

}  // namespace

Scene loadScene(const std::filesystem::path& path) {
  return read(loadDescriptionDocument(path), path.string(), path.parent_path());
}

Scene parseScene(const std::string& text, const std::string& source, const std::filesystem::path& base) {
  return read(parseDescriptionDocument(text, source), source, base);
}

}  // namespace srps::modeling
