#include "modeling/world/scene_writer.hpp"

#include "modeling/atomic_file.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/roll_pitch_yaw.hpp"
#include "modeling/number_text.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

namespace srps::modeling {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

std::string triple(const Eigen::Vector3d& v) {
  return "[" + exactDecimal(v.x()) + ", " + exactDecimal(v.y()) + ", " + exactDecimal(v.z()) + "]";
}

std::string pose(const Eigen::Isometry3d& pose) {
  return "{translation: " + triple(pose.translation()) +
         ", rpy: " + triple(rpyFromRotation(pose.linear()) / kDegree) + "}";
}

// Names are written as YAML double-quoted strings, so that any name reads back as itself.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string relativeTo(const std::filesystem::path& path, const std::filesystem::path& folder) {
  if (path.empty()) return "";
  const std::filesystem::path absolute = std::filesystem::absolute(path).lexically_normal();
  const std::filesystem::path relative =
      absolute.lexically_relative(std::filesystem::absolute(folder).lexically_normal());
  return quoted((relative.empty() ? absolute : relative).generic_string());
}

}  // namespace

void saveScene(const Scene& scene, const std::filesystem::path& file) {
  const std::filesystem::path folder =
      file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  const std::string stem = file.stem().string();
  const auto meshFile = [&](const std::string& name, const Mesh& mesh) {
    const std::string leaf = stem + "_" + name + ".ply";
    saveMesh(mesh, folder / leaf);
    return quoted(leaf);
  };

  std::ostringstream out;
  out << "# Written by srps (modeling::saveScene); the format is in docs/simulation.md. Lengths in "
         "metres,\n"
         "# angles in degrees (rpy: R = Rz(yaw) Ry(pitch) Rx(roll)), paths relative to this "
         "file.\n\n";
  out << "robot:\n";
  if (!scene.robot_file.empty())
    out << "  description: " << relativeTo(scene.robot_file, folder) << "\n";
  if (!scene.hand_file.empty()) out << "  hand: " << relativeTo(scene.hand_file, folder) << "\n";
  out << "  base: " << pose(scene.world_T_base) << "\n";

  if (scene.support) {
    const Support& support = *scene.support;
    out << "\nsupport:\n  name: " << quoted(support.name) << "\n";
    if (const auto* box = std::get_if<OrientedBox>(&support.shape))
      out << "  box:\n    pose: " << pose(box->world_T_box)
          << "\n    size: " << triple(2.0 * box->half_extents) << "\n";
    else
      out << "  plane: {height: " << exactDecimal(support.height) << "}\n";
  }

  out << "\nobstacles:" << (scene.obstacles.empty() ? " []\n" : "\n");
  for (const Obstacle& obstacle : scene.obstacles) {
    out << "  - name: " << quoted(obstacle.name) << "\n";
    if (const auto* box = std::get_if<OrientedBox>(&obstacle.shape)) {
      out << "    pose: " << pose(box->world_T_box)
          << "\n    box: {size: " << triple(2.0 * box->half_extents) << "}\n";
    } else if (const auto* cylinder = std::get_if<Cylinder>(&obstacle.shape)) {
      out << "    pose: " << pose(cylinder->world_T_cylinder)
          << "\n    cylinder: {radius: " << exactDecimal(cylinder->radius)
          << ", length: " << exactDecimal(cylinder->length) << "}\n";
    } else {
      const auto& placed = std::get<PlacedMesh>(obstacle.shape);
      out << "    pose: " << pose(placed.world_T_mesh)
          << "\n    mesh: " << meshFile(obstacle.name, placed.mesh) << "\n";
    }
  }

  out << "\nobjects:" << (scene.objects.empty() ? " []\n" : "\n");
  for (const SceneObject& object : scene.objects) {
    out << "  - name: " << quoted(object.name)
        << "\n    mesh: " << meshFile(object.name, object.mesh)
        << "\n    pose: " << pose(object.world_T_object) << "\n    mu: " << exactDecimal(object.mu)
        << "\n    mass: " << exactDecimal(object.mass)
        << "\n    centre_of_gravity: " << triple(object.centre_of_gravity)
        << "\n    stiffness: " << exactDecimal(object.stiffness)
        << "\n    damping: " << exactDecimal(object.damping) << "\n    touchable: ";
    bool all = true;
    for (const bool t : object.touchable) all = all && t;
    if (all) {
      out << "all\n";
    } else {
      // Runs of touchable triangles as [first, last] ranges.
      out << "[";
      bool first = true;
      for (std::size_t i = 0; i < object.touchable.size();) {
        if (!object.touchable[i]) {
          ++i;
          continue;
        }
        std::size_t last = i;
        while (last + 1 < object.touchable.size() && object.touchable[last + 1]) ++last;
        out << (first ? "" : ", ") << "[" << i << ", " << last << "]";
        first = false;
        i = last + 1;
      }
      out << "]\n";
    }
    if (object.orientation_constraint)
      out << "    orientation_constraint: {axis: " << triple(object.orientation_constraint->axis)
          << ", max_angle: " << exactDecimal(object.orientation_constraint->max_angle / kDegree)
          << "}\n";
  }

  out << "\ncameras:" << (scene.cameras.empty() ? " []\n" : "\n");
  for (const SceneCamera& camera : scene.cameras)
    out << "  - name: " << quoted(camera.name) << "\n    file: " << relativeTo(camera.file, folder)
        << "\n";
  writeFileAtomically(file, out.str());
}

}  // namespace srps::modeling
