#pragma once

// A YCB object standing on the table of tableAndBlock (its top at z = −0.3), 0.6 m in front of
// the robot, its z axis to stay within 15° of up while held: the scene of the GRASPIN tests and
// benchmark. Masses are the YCB set's published ones (Calli et al., "The YCB object and model
// set", 2015).
#include "tests/control/simulation_support.hpp"

#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_measures.hpp"

#include <filesystem>
#include <numbers>
#include <ostream>

namespace srps::control::test {

struct YcbObject {
  const char* file;
  double mass;  // kg
};

// Test listings name the object rather than dumping the parameter's bytes.
inline void PrintTo(const YcbObject& object, std::ostream* out) { *out << object.file; }

inline constexpr YcbObject kYcbObjects[] = {{"YcbBanana.obj", 0.066},
                                            {"YcbCrackerBox.obj", 0.411},
                                            {"YcbMustardBottle.obj", 0.603},
                                            {"YcbPowerDrill.obj", 0.895},
                                            {"YcbTomatoSoupCan.obj", 0.349}};

inline modeling::Scene ycbOnTable(const std::filesystem::path& mesh_file, double mass) {
  modeling::Scene scene = tableAndBlock();
  scene.objects.clear();
  modeling::SceneObject object;
  object.name = "ycb";
  object.mesh = modeling::loadMesh(mesh_file);
  const modeling::AlignedBox bounds = modeling::boundingBox(object.mesh);
  const Eigen::Vector3d footprint = 0.5 * (bounds.min + bounds.max);
  object.world_T_object.translation() =
      Eigen::Vector3d(0.6 - footprint.x(), -0.1 - footprint.y(), -0.3 - bounds.min.z());
  object.mass = mass;
  object.mu = 0.5;
  object.centre_of_gravity = *modeling::volumeCentroid(object.mesh);
  object.touchable.assign(object.mesh.triangleCount(), true);
  object.orientation_constraint =
      modeling::OrientationConstraint{Eigen::Vector3d::UnitZ(), 15.0 * std::numbers::pi / 180.0};
  scene.objects.push_back(object);
  return scene;
}

}  // namespace srps::control::test
