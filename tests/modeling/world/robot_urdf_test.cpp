#include "modeling/world/robot_urdf.hpp"

#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/geometry/roll_pitch_yaw.hpp"
#include "modeling/robots/hand_description.hpp"
#include "modeling/robots/robot_description.hpp"

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>

#include <filesystem>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <variant>
#include <vector>

// The URDF is read back by ROS's own parser (urdfdom), and its kinematics and collision shapes
// are composed here from what the parser returns, independently of srps's DH chain and hand
// code: every frame and every shape must agree with RobotModel at random configurations.
namespace {

namespace fs = std::filesystem;
using namespace srps::modeling;

RobotModel shippedRobot(const Eigen::Isometry3d& world_T_base = Eigen::Isometry3d::Identity()) {
  RobotDescription d = loadRobotDescription(fs::path(SRPS_SOURCE_DIR) / "data/robots/puma560.yaml");
  d.chain.setWorldTBase(world_T_base);
  return RobotModel(d.chain, d.link_radii,
                    loadHandModel(fs::path(SRPS_SOURCE_DIR) / "data/robots/hand.yaml"));
}

Eigen::Isometry3d isometryOf(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .toRotationMatrix();
  return t;
}

// world_T_link by walking the parsed tree from the link to the root: each joint contributes its
// origin, then its rotation about its axis by the joint's value (0 when not given).
Eigen::Isometry3d worldTLink(const urdf::ModelInterface& model, const std::string& link,
                             const std::map<std::string, double>& q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  urdf::LinkConstSharedPtr current = model.getLink(link);
  EXPECT_TRUE(current) << link;
  while (current && current->parent_joint) {
    const urdf::Joint& joint = *current->parent_joint;
    Eigen::Isometry3d step = isometryOf(joint.parent_to_joint_origin_transform);
    if (joint.type == urdf::Joint::REVOLUTE) {
      const auto value = q.find(joint.name);
      const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
      step = step * Eigen::AngleAxisd(value == q.end() ? 0.0 : value->second, axis.normalized());
    }
    t = step * t;
    current = model.getLink(joint.parent_link_name);
  }
  return t;
}

struct Configuration {
  PumaJoints arm;
  HandConfiguration hand;
  std::map<std::string, double> urdf;  // the same values by URDF joint name
};

Configuration randomConfiguration(const RobotModel& robot, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto within = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  Configuration c;
  for (std::size_t i = 0; i < 6; ++i) {
    const DhJoint& j = robot.arm().chain().joint(i);
    c.arm[static_cast<int>(i)] = within(j.q_min, j.q_max);
    c.urdf[j.name] = c.arm[static_cast<int>(i)];
  }
  const char* names[] = {"abduction", "flexion1", "flexion2", "flexion3"};
  for (std::size_t f = 0; f < robot.hand().fingerCount(); ++f) {
    const FingerDescription& finger = robot.hand().finger(f);
    FingerJoints q;
    for (int k = 0; k < 4; ++k) {
      q[k] = within(finger.q_min[static_cast<std::size_t>(k)],
                    finger.q_max[static_cast<std::size_t>(k)]);
      c.urdf[finger.name + "_" + names[k]] = q[k];
    }
    c.hand.fingers.push_back(q);
  }
  return c;
}

urdf::ModelInterfaceSharedPtr parsed(const UrdfDocument& document) {
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(document.xml);
  EXPECT_TRUE(model) << "urdfdom could not parse:\n" << document.xml;
  return model;
}

// Every collision shape of the URDF in the world at configuration q.
struct WorldShapes {
  std::vector<Capsule> cylinders;  // as capsules: end centres and radius
  std::vector<Sphere> spheres;
  std::vector<OrientedBox> boxes;
  std::vector<std::string> meshes;
};

WorldShapes worldShapes(const urdf::ModelInterface& model, const std::map<std::string, double>& q) {
  WorldShapes shapes;
  for (const auto& [name, link] : model.links_) {
    const Eigen::Isometry3d world_T_link = worldTLink(model, name, q);
    for (const urdf::CollisionSharedPtr& collision : link->collision_array) {
      const Eigen::Isometry3d pose = world_T_link * isometryOf(collision->origin);
      const urdf::Geometry& geometry = *collision->geometry;
      if (geometry.type == urdf::Geometry::CYLINDER) {
        const auto& c = static_cast<const urdf::Cylinder&>(geometry);
        const Eigen::Vector3d half = 0.5 * c.length * pose.linear().col(2);
        shapes.cylinders.push_back(
            {pose.translation() - half, pose.translation() + half, c.radius});
      } else if (geometry.type == urdf::Geometry::SPHERE) {
        shapes.spheres.push_back(
            {pose.translation(), static_cast<const urdf::Sphere&>(geometry).radius});
      } else if (geometry.type == urdf::Geometry::BOX) {
        const auto& b = static_cast<const urdf::Box&>(geometry);
        shapes.boxes.push_back({pose, 0.5 * Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z)});
      } else if (geometry.type == urdf::Geometry::MESH) {
        shapes.meshes.push_back(static_cast<const urdf::Mesh&>(geometry).filename);
      }
    }
  }
  return shapes;
}

constexpr double kTolerance = 1e-9;

bool hasSphere(const WorldShapes& shapes, const Eigen::Vector3d& centre, double radius) {
  for (const Sphere& s : shapes.spheres)
    if ((s.centre - centre).norm() < kTolerance && std::abs(s.radius - radius) < kTolerance)
      return true;
  return false;
}

bool hasCylinder(const WorldShapes& shapes, const Capsule& capsule) {
  for (const Capsule& c : shapes.cylinders) {
    const bool same =
        (c.a - capsule.a).norm() < kTolerance && (c.b - capsule.b).norm() < kTolerance;
    const bool flipped =
        (c.a - capsule.b).norm() < kTolerance && (c.b - capsule.a).norm() < kTolerance;
    if ((same || flipped) && std::abs(c.radius - capsule.radius) < kTolerance) return true;
  }
  return false;
}

bool sameBox(const OrientedBox& u, const OrientedBox& v) {
  // Box frames may differ by a half turn about an axis; compare the eight corners as sets.
  const auto corners = [](const OrientedBox& b) {
    std::vector<Eigen::Vector3d> out;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d s((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
      out.push_back(b.world_T_box * Eigen::Vector3d(s.cwiseProduct(b.half_extents)));
    }
    return out;
  };
  for (const Eigen::Vector3d& p : corners(u)) {
    bool found = false;
    for (const Eigen::Vector3d& r : corners(v)) found = found || (p - r).norm() < 1e-9;
    if (!found) return false;
  }
  return true;
}

TEST(RobotUrdf, ParsesAndItsFramesAreTheRobotsAtRandomConfigurations) {
  const Eigen::Isometry3d world_T_base = poseFromXyzRpyDegrees(0.2, -0.1, 0.3, 5.0, -10.0, 30.0);
  const RobotModel robot = shippedRobot(world_T_base);
  const UrdfDocument document = robotUrdf(robot);
  const urdf::ModelInterfaceSharedPtr model = parsed(document);
  ASSERT_TRUE(model);
  EXPECT_EQ(model->getRoot()->name, "world");
  // world, base, 6 arm links, flange, palm, and per finger a base and four links.
  EXPECT_EQ(model->links_.size(), 10u + 5u * robot.hand().fingerCount());
  EXPECT_EQ(document.links, model->links_.size());
  EXPECT_EQ(document.joints, model->joints_.size());
  EXPECT_TRUE(document.meshes.empty());
  const urdf::JointConstSharedPtr shoulder = model->getJoint("shoulder");
  ASSERT_TRUE(shoulder);
  EXPECT_EQ(shoulder->type, urdf::Joint::REVOLUTE);
  EXPECT_NEAR(shoulder->limits->lower, -45.0 * std::numbers::pi / 180.0, 1e-12);
  EXPECT_NEAR(shoulder->limits->upper, 225.0 * std::numbers::pi / 180.0, 1e-12);

  std::mt19937 rng(20261224);
  for (int trial = 0; trial < 50; ++trial) {
    const Configuration c = randomConfiguration(robot, rng);
    const Eigen::Isometry3d palm = robot.world_T_palm(c.arm);
    const Eigen::Isometry3d urdf_palm = worldTLink(*model, "palm", c.urdf);
    EXPECT_LT((palm.matrix() - urdf_palm.matrix()).norm(), kTolerance) << "trial " << trial;
    const ChainFrames frames = robot.arm().chain().forwardKinematics(c.arm);
    const Eigen::Isometry3d flange = world_T_base * frames.base_T_flange;
    EXPECT_LT((flange.matrix() - worldTLink(*model, "flange", c.urdf).matrix()).norm(), kTolerance);
    for (std::size_t f = 0; f < robot.hand().fingerCount(); ++f) {
      const std::string& name = robot.hand().finger(f).name;
      const FingerFrames finger = robot.hand().fingerFrames(f, c.hand.fingers[f]);
      const Eigen::Isometry3d distal = worldTLink(*model, name + "_distal", c.urdf);
      const double l3 = robot.hand().finger(f).lengths[3];
      EXPECT_LT(
          (distal * Eigen::Vector3d(0, 0, l3) - palm * finger.link_end[3].translation()).norm(),
          kTolerance)
          << name << " trial " << trial;
      // The distal link's z is the phalanx's axis, as in the hand's own frames.
      EXPECT_LT(
          (distal.linear().col(2) - (palm.linear() * finger.link_end[3].linear()).col(2)).norm(),
          kTolerance);
    }
  }
}

TEST(RobotUrdf, CollisionShapesAreTheSimulatorsBodies) {
  const RobotModel robot = shippedRobot(poseFromXyzRpyDegrees(-0.1, 0.05, 0.0, 0.0, 0.0, 45.0));
  const urdf::ModelInterfaceSharedPtr model = parsed(robotUrdf(robot));
  ASSERT_TRUE(model);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Configuration c = randomConfiguration(robot, rng);
    const WorldShapes shapes = worldShapes(*model, c.urdf);
    std::size_t capsules = 0, boxes = 0, tips = 0;
    for (const RobotBody& body : robot.bodies(c.arm, c.hand)) {
      if (const auto* capsule = std::get_if<Capsule>(&body.shape)) {
        ++capsules;
        EXPECT_TRUE(hasCylinder(shapes, *capsule)) << body.name << " trial " << trial;
        EXPECT_TRUE(hasSphere(shapes, capsule->a, capsule->radius)) << body.name;
        EXPECT_TRUE(hasSphere(shapes, capsule->b, capsule->radius)) << body.name;
      } else if (const auto* sphere = std::get_if<Sphere>(&body.shape)) {
        ++tips;
        EXPECT_TRUE(hasSphere(shapes, sphere->centre, sphere->radius)) << body.name;
      } else {
        ++boxes;
        ASSERT_EQ(shapes.boxes.size(), 1u);
        EXPECT_TRUE(sameBox(shapes.boxes[0], std::get<OrientedBox>(body.shape))) << body.name;
      }
    }
    // Nothing more than the simulator's bodies: a cylinder per capsule, its two end spheres,
    // the fingertips and the palm.
    EXPECT_EQ(shapes.cylinders.size(), capsules);
    EXPECT_EQ(shapes.spheres.size(), 2 * capsules + tips);
    EXPECT_EQ(boxes, 1u);
    EXPECT_EQ(tips, robot.hand().fingerCount());
  }
}

TEST(RobotUrdf, ASceneAddsItsFixedBodiesWhereTheSceneHasThem) {
  Scene scene;
  scene.support =
      Support{"table", HalfSpace{Eigen::Vector3d::UnitZ(), -0.3}, Eigen::Vector3d::UnitZ(), -0.3};
  const OrientedBox wall{poseFromXyzRpyDegrees(1.0, 0.0, 0.0, 0.0, 0.0, 20.0),
                         Eigen::Vector3d(0.01, 0.6, 0.3)};
  const Cylinder post{poseFromXyzRpyDegrees(0.5, 0.4, -0.1, 90.0, 0.0, 0.0), 0.03, 0.4};
  const PlacedMesh block{
      makeBox(Eigen::Vector3d(-0.02, -0.02, 0.0), Eigen::Vector3d(0.02, 0.02, 0.1)),
      poseFromXyzRpyDegrees(0.6, -0.3, -0.3, 0.0, 0.0, 10.0)};
  scene.obstacles = {{"back wall", wall}, {"post", post}, {"block/1", block}};
  const UrdfDocument document = robotUrdf(shippedRobot(), &scene);
  const urdf::ModelInterfaceSharedPtr model = parsed(document);
  ASSERT_TRUE(model);
  for (const char* link :
       {"support_table", "obstacle_back wall", "obstacle_post", "obstacle_block/1"})
    EXPECT_TRUE(model->getLink(link)) << link;

  const urdf::LinkConstSharedPtr table = model->getLink("support_table");
  ASSERT_TRUE(table && table->collision);
  // The half-space becomes a slab whose top face is the plane z = −0.3.
  const auto& slab = static_cast<const urdf::Box&>(*table->collision->geometry);
  const Eigen::Isometry3d slab_pose = isometryOf(table->collision->origin);
  EXPECT_NEAR(slab_pose.translation().z() + 0.5 * slab.dim.z, -0.3, 1e-12);
  EXPECT_GE(slab.dim.x, 10.0);

  const urdf::LinkConstSharedPtr wall_link = model->getLink("obstacle_back wall");
  const auto& wall_box = static_cast<const urdf::Box&>(*wall_link->collision->geometry);
  EXPECT_TRUE(sameBox(
      {worldTLink(*model, "obstacle_back wall", {}) * isometryOf(wall_link->collision->origin),
       0.5 * Eigen::Vector3d(wall_box.dim.x, wall_box.dim.y, wall_box.dim.z)},
      wall));

  const urdf::LinkConstSharedPtr post_link = model->getLink("obstacle_post");
  const auto& cylinder = static_cast<const urdf::Cylinder&>(*post_link->collision->geometry);
  EXPECT_DOUBLE_EQ(cylinder.radius, 0.03);
  EXPECT_DOUBLE_EQ(cylinder.length, 0.4);
  EXPECT_LT(
      (isometryOf(post_link->collision->origin).matrix() - post.world_T_cylinder.matrix()).norm(),
      1e-12);

  // The mesh obstacle goes to its own file, named so that any obstacle name makes a file name.
  ASSERT_EQ(document.meshes.size(), 1u);
  EXPECT_EQ(document.meshes[0].first, "meshes/0_block_1.obj");
  EXPECT_EQ(document.meshes[0].second.vertices, block.mesh.vertices);
  const urdf::LinkConstSharedPtr block_link = model->getLink("obstacle_block/1");
  const auto& mesh = static_cast<const urdf::Mesh&>(*block_link->collision->geometry);
  EXPECT_EQ(mesh.filename, "meshes/0_block_1.obj");
  EXPECT_LT(
      (isometryOf(block_link->collision->origin).matrix() - block.world_T_mesh.matrix()).norm(),
      1e-12);
}

}  // namespace
