#include "modeling/world/scene_description.hpp"

#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/world/detail/scene_entry_reader.hpp"

#include <cctype>
#include <set>
#include <sstream>

namespace srps::modeling {
namespace {

class SceneReader : public SceneEntryReader {
 public:
  SceneReader(std::string file, std::filesystem::path base)
      : SceneEntryReader(std::move(file), std::move(base)) {}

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
        scene.objects.push_back(object(list[i], "objects[" + std::to_string(i) + "]", names_));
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
      support.height =
          number(required(plane, "height", "support.plane.height"), "support.plane.height");
      support.shape = HalfSpace{Eigen::Vector3d::UnitZ(), support.height};
    } else {
      const YAML::Node box_node = node["box"];
      requireMapping(box_node, "support.box", {"pose", "size"});
      OrientedBox box;
      box.world_T_box = optionalPose(box_node, "support.box");
      box.half_extents =
          0.5 * size(required(box_node, "size", "support.box.size"), "support.box.size");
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
    const int kinds =
        node["box"].IsDefined() + node["cylinder"].IsDefined() + node["mesh"].IsDefined();
    if (kinds != 1) fail(field, "expected exactly one of 'box', 'cylinder' or 'mesh'", node);
    const Eigen::Isometry3d world_T_obstacle = optionalPose(node, field);
    if (node["box"]) {
      const YAML::Node box = node["box"];
      requireMapping(box, field + ".box", {"size"});
      obstacle.shape =
          OrientedBox{world_T_obstacle,
                      0.5 * size(required(box, "size", field + ".box.size"), field + ".box.size")};
    } else if (node["cylinder"]) {
      const YAML::Node c = node["cylinder"];
      requireMapping(c, field + ".cylinder", {"radius", "length"});
      obstacle.shape = Cylinder{
          world_T_obstacle,
          positive(required(c, "radius", field + ".cylinder.radius"), field + ".cylinder.radius"),
          positive(required(c, "length", field + ".cylinder.length"), field + ".cylinder.length")};
    } else {
      obstacle.shape = PlacedMesh{mesh(node["mesh"], field + ".mesh"), world_T_obstacle};
    }
    return obstacle;
  }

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

Scene parseScene(const std::string& text, const std::string& source,
                 const std::filesystem::path& base) {
  return read(parseDescriptionDocument(text, source), source, base);
}

}  // namespace srps::modeling
