// The scene YAML: the shipped example, defaults, and one named error (file, field, line) per
// way a file can be wrong.
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/robots/robot_description.hpp"
#include "modeling/world/scene_description.hpp"
#include "tests/support/test_data.hpp"
#include "tests/support/thrown_message.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

namespace srps::modeling {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

TEST(Scene, ShippedTableBlockSceneLoads) {
  const Scene scene = loadScene(fs::path(SRPS_SOURCE_DIR) / "data/scenes/table_block.yaml");
  ASSERT_TRUE(scene.support);
  EXPECT_EQ(scene.support->name, "table");
  EXPECT_NEAR(scene.support->height, -0.3, 1e-12);  // box centre −0.32 + half height 0.02
  ASSERT_EQ(scene.objects.size(), 1u);
  const SceneObject& block = scene.objects[0];
  EXPECT_EQ(block.name, "block");
  EXPECT_EQ(block.mesh.triangleCount(), 12u);
  // Default centre of gravity: the volume centroid of a 50 × 50 × 100 mm block on its origin.
  EXPECT_NEAR((block.centre_of_gravity - Eigen::Vector3d(0.0, 0.0, 0.05)).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(block.mu, 0.8);
  EXPECT_DOUBLE_EQ(block.stiffness, 2000.0);
  EXPECT_EQ(std::count(block.touchable.begin(), block.touchable.end(), true), 12);
  EXPECT_TRUE(fs::exists(scene.robot_file));
  EXPECT_TRUE(fs::exists(scene.hand_file));
  ASSERT_EQ(scene.obstacles.size(), 1u);
  EXPECT_NE(scene.findObject("BLOCK"), nullptr);
}

TEST(Scene, MeshObjectsResolveAgainstTheSceneFileAndTakeTriangleRanges) {
  const fs::path dir = test::scratchDir("scene_mesh");
  saveMesh(makeBox(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.02, 0.04, 0.06)), dir / "part.ply");
  std::ofstream(dir / "scene.yaml") << "support: {plane: {height: 0.0}}\n"
                                       "objects:\n"
                                       "  - name: part\n"
                                       "    mesh: part.ply\n"
                                       "    touchable: [[0, 3], [10, 11]]\n"
                                       "    centre_of_gravity: [0.01, 0.01, 0.01]\n"
                                       "cameras:\n"
                                       "  - {name: left, file: cams/left.yaml}\n";
  const Scene scene = loadScene(dir / "scene.yaml");
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(std::count(scene.objects[0].touchable.begin(), scene.objects[0].touchable.end(), true),
            6);
  EXPECT_FALSE(scene.objects[0].touchable[4]);
  EXPECT_TRUE(scene.objects[0].touchable[11]);
  EXPECT_EQ(scene.cameras.at(0).file, dir / "cams/left.yaml");
  EXPECT_TRUE(std::holds_alternative<HalfSpace>(scene.support->shape));
  EXPECT_TRUE(scene.robot_file.empty());  // the built-in robot
}

std::string errorOf(const std::string& yaml) {
  return srps::test::thrownMessage<RobotDescriptionError>(
      [&] { parseScene(yaml, "bad.yaml", "."); });
}

TEST(Scene, ErrorsNameTheFileTheFieldAndTheLine) {
  EXPECT_EQ(errorOf("support: {plane: {height: 0}}\nobstacle: []\n"),
            "bad.yaml: obstacle: unknown field (expected one of: robot, support, obstacles, "
            "objects, cameras) (line 2, column 1)");
  EXPECT_THAT(
      errorOf("objects:\n  - name: a\n    box: {size: [0.1, -0.1, 0.1]}\n"),
      HasSubstr("bad.yaml: objects[0].box.size[1]: expected a positive size in metres (line 3"));
  EXPECT_THAT(errorOf("objects:\n  - name: a\n    box: {size: [0.1, 0.1, 0.1]}\n    mu: -1\n"),
              HasSubstr("objects[0].mu: expected a friction coefficient ≥ 0 (line 4, column 9)"));
  EXPECT_THAT(errorOf("objects:\n  - name: a\n    box: {size: [0.1, 0.1, 0.1]}\n  - name: A\n    "
                      "box: {size: [0.1, 0.1, 0.1]}\n"),
              HasSubstr("objects[1].name: the name 'A' is used twice (line 4"));
  EXPECT_THAT(errorOf("objects:\n  - name: a\n    mesh: missing.off\n"),
              HasSubstr("objects[0].mesh: cannot load the mesh: "));
  EXPECT_THAT(
      errorOf(
          "objects:\n  - name: a\n    box: {size: [0.1, 0.1, 0.1]}\n    touchable: [[0, 12]]\n"),
      HasSubstr("objects[0].touchable[0]: expected a range [first, last] of triangle indices with "
                "0 ≤ first ≤ last < 12 (line 4"));
  EXPECT_THAT(errorOf("support: {plane: {height: 0}, box: {size: [1, 1, 1]}}\n"),
              HasSubstr("support: expected exactly one of 'plane' (a half-space) or 'box'"));
  EXPECT_THAT(errorOf("obstacles:\n  - name: post\n    cylinder: {radius: 0.1}\n"),
              HasSubstr("obstacles[0].cylinder.length: missing (line 3"));
  EXPECT_THAT(
      errorOf("robot: {base: {translation: [0, 0], rpy: [0, 0, 0]}}\n"),
      HasSubstr("robot.base.translation: expected a sequence of 3 numbers, got 2 entries (line 1"));
  EXPECT_THAT(errorOf("objects: [\n"), HasSubstr("bad.yaml: invalid YAML"));
  const std::string box = "objects:\n  - name: a\n    box: {size: [0.1, 0.1, 0.1]}\n";
  EXPECT_THAT(
      errorOf(box + "    orientation_constraint: {axis: [0, 0, 0], max_angle: 15}\n"),
      HasSubstr("objects[0].orientation_constraint.axis: expected a non-zero direction (line 4"));
  EXPECT_THAT(errorOf(box + "    orientation_constraint: {axis: [0, 0, 1], max_angle: 0}\n"),
              HasSubstr("objects[0].orientation_constraint.max_angle: expected an angle in degrees "
                        "between 0 and 180"));
  EXPECT_THAT(errorOf(box + "    orientation_constraint: {axis: [0, 0, 1]}\n"),
              HasSubstr("objects[0].orientation_constraint.max_angle: missing"));
}

TEST(Scene, AnOrientationConstraintIsAUnitAxisAndAnAngleInRadians) {
  const Scene scene = parseScene(
      "objects:\n  - name: cup\n    box: {size: [0.1, 0.1, 0.1]}\n"
      "    orientation_constraint: {axis: [0, 0, 2], max_angle: 15}\n  - name: plate\n    box: "
      "{size: [0.1, 0.1, 0.1]}\n",
      "cups.yaml", ".");
  ASSERT_TRUE(scene.objects[0].orientation_constraint);
  EXPECT_EQ(scene.objects[0].orientation_constraint->axis, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(scene.objects[0].orientation_constraint->max_angle,
              15.0 * 3.14159265358979323846 / 180.0, 1e-15);
  EXPECT_FALSE(scene.objects[1].orientation_constraint);
}

TEST(RobotDescription, CollisionRadiiAreReadAndCheckedStrictly) {
  const RobotDescription shipped =
      loadRobotDescription(fs::path(SRPS_SOURCE_DIR) / "data/robots/puma560.yaml");
  ASSERT_EQ(shipped.link_radii.size(), 6u);
  EXPECT_DOUBLE_EQ(shipped.link_radii[1], 0.075);
  const fs::path dir = test::scratchDir("robot_collision");
  std::string yaml = test::slurp(fs::path(SRPS_SOURCE_DIR) / "data/robots/puma560.yaml");
  const std::size_t at = yaml.find("link_radii: [0.08");
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, std::string("link_radii: [0.08").size(), "link_radii: [0.0");
  std::ofstream(dir / "robot.yaml") << yaml;
  EXPECT_THAT(srps::test::thrownMessage<RobotDescriptionError>(
                  [&] { loadRobotDescription(dir / "robot.yaml"); }),
              HasSubstr("robot.yaml: collision.link_radii[0]: expected a positive "
                        "radius in metres, got '0.0' (line"));
}

}  // namespace
}  // namespace srps::modeling
