#include "modeling/world/scene_writer.hpp"

#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/world/scene_description.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <string>

namespace srps::modeling {
namespace {

void expectSamePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                    const std::string& what) {
  EXPECT_LT((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), 1e-12) << what;
}

// Every field loadScene fills, compared between the scene written and the scene read back.
void expectSameScene(const Scene& a, const Scene& b) {
  EXPECT_EQ(std::filesystem::weakly_canonical(a.robot_file),
            std::filesystem::weakly_canonical(b.robot_file));
  EXPECT_EQ(std::filesystem::weakly_canonical(a.hand_file),
            std::filesystem::weakly_canonical(b.hand_file));
  expectSamePose(a.world_T_base, b.world_T_base, "robot base");
  ASSERT_EQ(a.support.has_value(), b.support.has_value());
  if (a.support) {
    EXPECT_EQ(a.support->name, b.support->name);
    EXPECT_NEAR(a.support->height, b.support->height, 1e-12);
    EXPECT_LT((a.support->up - b.support->up).norm(), 1e-12);
    ASSERT_EQ(a.support->shape.index(), b.support->shape.index());
  }
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    const Obstacle& x = a.obstacles[i];
    const Obstacle& y = b.obstacles[i];
    EXPECT_EQ(x.name, y.name);
    ASSERT_EQ(x.shape.index(), y.shape.index()) << x.name;
    if (const auto* box = std::get_if<OrientedBox>(&x.shape)) {
      expectSamePose(box->world_T_box, std::get<OrientedBox>(y.shape).world_T_box, x.name);
      EXPECT_LT((box->half_extents - std::get<OrientedBox>(y.shape).half_extents).norm(), 1e-15)
          << x.name;
    } else if (const auto* cylinder = std::get_if<Cylinder>(&x.shape)) {
      expectSamePose(cylinder->world_T_cylinder, std::get<Cylinder>(y.shape).world_T_cylinder,
                     x.name);
      EXPECT_EQ(cylinder->radius, std::get<Cylinder>(y.shape).radius);
      EXPECT_EQ(cylinder->length, std::get<Cylinder>(y.shape).length);
    } else {
      const auto& m = std::get<PlacedMesh>(x.shape);
      expectSamePose(m.world_T_mesh, std::get<PlacedMesh>(y.shape).world_T_mesh, x.name);
      EXPECT_EQ(m.mesh.vertices, std::get<PlacedMesh>(y.shape).mesh.vertices) << x.name;
    }
  }
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const SceneObject& x = a.objects[i];
    const SceneObject& y = b.objects[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.mesh.vertices, y.mesh.vertices) << x.name;  // PLY doubles: bit for bit
    EXPECT_EQ(x.mesh.triangles, y.mesh.triangles) << x.name;
    expectSamePose(x.world_T_object, y.world_T_object, x.name);
    EXPECT_EQ(x.mu, y.mu);
    EXPECT_EQ(x.mass, y.mass);
    EXPECT_EQ(x.centre_of_gravity, y.centre_of_gravity);
    EXPECT_EQ(x.stiffness, y.stiffness);
    EXPECT_EQ(x.damping, y.damping);
    EXPECT_EQ(x.touchable, y.touchable) << x.name;
    ASSERT_EQ(x.orientation_constraint.has_value(), y.orientation_constraint.has_value()) << x.name;
    if (x.orientation_constraint) {
      EXPECT_LT((x.orientation_constraint->axis - y.orientation_constraint->axis).norm(), 1e-15);
      EXPECT_NEAR(x.orientation_constraint->max_angle, y.orientation_constraint->max_angle, 1e-15);
    }
  }
  ASSERT_EQ(a.cameras.size(), b.cameras.size());
  for (std::size_t i = 0; i < a.cameras.size(); ++i) {
    EXPECT_EQ(a.cameras[i].name, b.cameras[i].name);
    EXPECT_EQ(std::filesystem::weakly_canonical(a.cameras[i].file),
              std::filesystem::weakly_canonical(b.cameras[i].file));
  }
}

TEST(SceneWriter, TheShippedSceneReadsBackAsItself) {
  const Scene shipped = loadScene(std::string(SRPS_SOURCE_DIR) + "/data/scenes/table_block.yaml");
  const std::filesystem::path file = test::scratchDir("scene-writer-shipped") / "cell.yaml";
  saveScene(shipped, file);
  EXPECT_TRUE(std::filesystem::exists(file.parent_path() / "cell_block.ply"));
  expectSameScene(shipped, loadScene(file));
}

TEST(SceneWriter, EveryKindOfBodyAndObjectFieldReadsBackAsItself) {
  Scene scene = loadScene(std::string(SRPS_SOURCE_DIR) + "/data/scenes/table_block.yaml");
  scene.world_T_base.translation() = Eigen::Vector3d(0.1, -0.2, 0.05);
  scene.world_T_base.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Support floor;
  floor.name = "floor \"B\"";
  floor.height = -0.25;
  floor.shape = HalfSpace{Eigen::Vector3d::UnitZ(), -0.25};
  scene.support = floor;
  Cylinder post;
  post.world_T_cylinder.translation() = Eigen::Vector3d(0.4, 0.3, -0.1);
  post.world_T_cylinder.linear() =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  post.radius = 0.0125;
  post.length = 0.3;
  scene.obstacles.push_back({"post", post});
  PlacedMesh ball{makeIcosphere(Eigen::Vector3d::Zero(), 0.03, 1), Eigen::Isometry3d::Identity()};
  ball.world_T_mesh.translation() = Eigen::Vector3d(0.5, -0.3, -0.2);
  scene.obstacles.push_back({"ball", ball});
  SceneObject& block = scene.objects.front();
  block.touchable.assign(block.touchable.size(), false);
  block.touchable[2] = block.touchable[3] = block.touchable[7] = true;
  block.orientation_constraint =
      OrientationConstraint{Eigen::Vector3d(0, 0.6, 0.8), 12.5 * std::numbers::pi / 180.0};
  block.centre_of_gravity = Eigen::Vector3d(0.001, -0.002, 0.0371);
  scene.cameras.push_back({"left", std::string(SRPS_SOURCE_DIR) + "/data/scenes/table_block.yaml"});

  const std::filesystem::path file =
      test::scratchDir("scene-writer-kinds") / "nested" / "cell.yaml";
  std::filesystem::create_directories(file.parent_path());
  saveScene(scene, file);
  expectSameScene(scene, loadScene(file));
}

}  // namespace
}  // namespace srps::modeling
