#include "modeling/world/robot_urdf.hpp"

#include "modeling/geometry/roll_pitch_yaw.hpp"
#include "modeling/markup_text.hpp"
#include "modeling/number_text.hpp"

#include <Eigen/Geometry>

#include <array>
#include <string>
#include <variant>
#include <vector>

namespace srps::modeling {

namespace {

std::string triple(const Eigen::Vector3d& v) {
  return exactDecimal(v.x()) + " " + exactDecimal(v.y()) + " " + exactDecimal(v.z());
}

std::string originElement(const Eigen::Isometry3d& pose) {
  return "<origin xyz=\"" + triple(pose.translation()) + "\" rpy=\"" +
         triple(rpyFromRotation(pose.linear())) + "\"/>";
}

Eigen::Isometry3d translation(const Eigen::Vector3d& t) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = t;
  return pose;
}

// One <collision>/<visual> shape of a link, in the link's frame.
struct LinkShape {
  Eigen::Isometry3d link_T_shape = Eigen::Isometry3d::Identity();
  std::string geometry;  // the element inside <geometry>
};

void addSphere(std::vector<LinkShape>& shapes, const Eigen::Vector3d& centre, double radius) {
  shapes.push_back({translation(centre), "<sphere radius=\"" + exactDecimal(radius) + "\"/>"});
}

// A capsule as URDF can say it: the cylinder between the end centres and a sphere at each end.
void addCapsule(std::vector<LinkShape>& shapes, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                double radius) {
  const Eigen::Vector3d axis = b - a;
  const double length = axis.norm();
  if (length > 0.0) {
    Eigen::Isometry3d pose = translation(0.5 * (a + b));
    pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis)
                        .normalized()
                        .toRotationMatrix();
    shapes.push_back({pose, "<cylinder radius=\"" + exactDecimal(radius) + "\" length=\"" +
                                exactDecimal(length) + "\"/>"});
  }
  addSphere(shapes, a, radius);
  if (length > 0.0) addSphere(shapes, b, radius);
}

void addBox(std::vector<LinkShape>& shapes, const Eigen::Isometry3d& pose,
            const Eigen::Vector3d& half_extents) {
  shapes.push_back({pose, "<box size=\"" + triple(2.0 * half_extents) + "\"/>"});
}

class UrdfWriter {
 public:
  explicit UrdfWriter(const std::string& robot_name) {
    xml_ = "<?xml version=\"1.0\"?>\n<!-- written by srps robot urdf -->\n<robot name=\"" +
           markupEscaped(robot_name) + "\">\n";
  }

  void link(const std::string& name, const std::vector<LinkShape>& shapes = {}) {
    ++links_;
    if (shapes.empty()) {
      xml_ += "  <link name=\"" + markupEscaped(name) + "\"/>\n";
      return;
    }
    xml_ += "  <link name=\"" + markupEscaped(name) + "\">\n";
    for (const char* element : {"visual", "collision"}) {
      for (const LinkShape& shape : shapes) {
        xml_ += std::string("    <") + element + ">" + originElement(shape.link_T_shape) +
                "<geometry>" + shape.geometry + "</geometry></" + element + ">\n";
      }
    }
    xml_ += "  </link>\n";
  }

  void fixedJoint(const std::string& name, const std::string& parent, const std::string& child,
                  const Eigen::Isometry3d& parent_T_child) {
    ++joints_;
    xml_ += "  <joint name=\"" + markupEscaped(name) + "\" type=\"fixed\">" +
            originElement(parent_T_child) + "<parent link=\"" + markupEscaped(parent) +
            "\"/><child link=\"" + markupEscaped(child) + "\"/></joint>\n";
  }

  void revoluteJoint(const std::string& name, const std::string& parent, const std::string& child,
                     const Eigen::Isometry3d& parent_T_joint, const Eigen::Vector3d& axis,
                     double lower, double upper, double velocity) {
    ++joints_;
    xml_ += "  <joint name=\"" + markupEscaped(name) + "\" type=\"revolute\">" +
            originElement(parent_T_joint) + "<parent link=\"" + markupEscaped(parent) +
            "\"/><child link=\"" + markupEscaped(child) + "\"/><axis xyz=\"" + triple(axis) +
            "\"/><limit lower=\"" + exactDecimal(lower) + "\" upper=\"" + exactDecimal(upper) +
            "\" effort=\"0\" velocity=\"" + exactDecimal(velocity) + "\"/></joint>\n";
  }

  UrdfDocument finish(std::vector<std::pair<std::string, Mesh>> meshes) {
    xml_ += "</robot>\n";
    return {std::move(xml_), std::move(meshes), links_, joints_};
  }

 private:
  std::string xml_;
  std::size_t links_ = 0;
  std::size_t joints_ = 0;
};

// The arm: link i (1-based) is DH frame i−1 turned by θ_i, so joint i's origin is the previous
// link's fixed part Tz(d) Tx(a) Rx(α) followed by this joint's offset; the capsules of link i
// run from its origin d along z, then a along x, as RobotModel::bodies places them.
void writeArm(UrdfWriter& urdf, const RobotModel& robot, double speed) {
  const DhChain& chain = robot.arm().chain();
  urdf.link("base_link");
  urdf.fixedJoint("world_to_base", "world", "base_link", chain.world_T_base());
  std::string parent = "base_link";
  Eigen::Isometry3d parent_T_previous_frame = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < chain.dof(); ++i) {
    const DhJoint& j = chain.joint(i);
    const std::string link = j.name + "_link";
    const double r = robot.linkRadii()[i];
    std::vector<LinkShape> shapes;
    const Eigen::Vector3d knee(0.0, 0.0, j.d);
    if (j.d != 0.0) addCapsule(shapes, Eigen::Vector3d::Zero(), knee, r);
    if (j.a != 0.0) addCapsule(shapes, knee, Eigen::Vector3d(j.a, 0.0, j.d), r);
    urdf.link(link, shapes);
    const Eigen::Isometry3d joint_origin =
        parent_T_previous_frame * Eigen::AngleAxisd(j.theta_offset, Eigen::Vector3d::UnitZ());
    urdf.revoluteJoint(j.name, parent, link, joint_origin, Eigen::Vector3d::UnitZ(), j.q_min,
                       j.q_max, speed);
    // The rest of this joint's DH transform, A_i = Rz(θ_i) · (Tz(d) Tx(a) Rx(α)).
    parent_T_previous_frame = Eigen::Translation3d(0.0, 0.0, j.d) *
                              Eigen::Translation3d(j.a, 0.0, 0.0) *
                              Eigen::AngleAxisd(j.alpha, Eigen::Vector3d::UnitX());
    parent = link;
  }
  urdf.link("flange");
  urdf.fixedJoint("flange_fixed", parent, "flange", parent_T_previous_frame);
}

// The hand on the flange, finger links as in HandModel::fingerFrames: base_T_tip =
// Rx(q0) Tz(l0) Ry(q1) Tz(l1) Ry(q2) Tz(l2) Ry(q3) Tz(l3); capsules as in HandModel::bodies (the
// knuckle link moves with the abduction joint; the distal capsule stops a tip radius short of the
// fingertip sphere's centre).
void writeHand(UrdfWriter& urdf, const RobotModel& robot, double speed) {
  const HandDescription& hand = robot.hand().description();
  std::vector<LinkShape> palm;
  addBox(palm, translation(Eigen::Vector3d(0.0, 0.0, -hand.palm_half_extents.z())),
         hand.palm_half_extents);
  urdf.link("palm", palm);
  urdf.fixedJoint("palm_mount", "flange", "palm", hand.flange_T_palm);
  static constexpr std::array<const char*, 4> kLinks = {"knuckle", "proximal", "middle", "distal"};
  static constexpr std::array<const char*, 4> kJoints = {"abduction", "flexion1", "flexion2",
                                                         "flexion3"};
  const double r = hand.phalanx_radius;
  for (const FingerDescription& finger : hand.fingers) {
    const std::string base = finger.name + "_base";
    urdf.link(base);
    urdf.fixedJoint(finger.name + "_mount", "palm", base, finger.palm_T_base);
    std::string parent = base;
    for (std::size_t k = 0; k < 4; ++k) {
      const std::string link = finger.name + "_" + kLinks[k];
      std::vector<LinkShape> shapes;
      const double length = finger.lengths[k];
      if (k == 3) {
        addCapsule(shapes, Eigen::Vector3d::Zero(),
                   Eigen::Vector3d(0.0, 0.0, length - hand.tip_radius), r);
        addSphere(shapes, Eigen::Vector3d(0.0, 0.0, length), hand.tip_radius);
      } else {
        addCapsule(shapes, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, length), r);
      }
      urdf.link(link, shapes);
      const Eigen::Isometry3d origin =
          k == 0 ? Eigen::Isometry3d::Identity()
                 : translation(Eigen::Vector3d(0.0, 0.0, finger.lengths[k - 1]));
      urdf.revoluteJoint(finger.name + "_" + kJoints[k], parent, link, origin,
                         k == 0 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY(),
                         finger.q_min[k], finger.q_max[k], speed);
      parent = link;
    }
  }
}

// A file name for a body's mesh: its name with anything but letters, digits, '-' and '_' made
// '_', after its index, so that two names never give one file.
std::string fileStem(const std::string& name, std::size_t index) {
  std::string stem = std::to_string(index) + "_";
  for (char c : name) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '-' || c == '_';
    stem += plain ? c : '_';
  }
  return stem;
}

void writeScene(UrdfWriter& urdf, const Scene& scene,
                std::vector<std::pair<std::string, Mesh>>& meshes) {
  if (scene.support) {
    const Support& support = *scene.support;
    std::vector<LinkShape> shapes;
    if (const auto* box = std::get_if<OrientedBox>(&support.shape)) {
      addBox(shapes, box->world_T_box, box->half_extents);
    } else {
      constexpr double kSlabHalfSide = 10.0;
      constexpr double kSlabHalfThickness = 0.05;
      Eigen::Isometry3d pose = translation((support.height - kSlabHalfThickness) * support.up);
      pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), support.up)
                          .normalized()
                          .toRotationMatrix();
      addBox(shapes, pose, Eigen::Vector3d(kSlabHalfSide, kSlabHalfSide, kSlabHalfThickness));
    }
    const std::string link = "support_" + support.name;
    urdf.link(link, shapes);
    urdf.fixedJoint(link + "_fixed", "world", link, Eigen::Isometry3d::Identity());
  }
  for (const Obstacle& obstacle : scene.obstacles) {
    std::vector<LinkShape> shapes;
    if (const auto* box = std::get_if<OrientedBox>(&obstacle.shape)) {
      addBox(shapes, box->world_T_box, box->half_extents);
    } else if (const auto* cylinder = std::get_if<Cylinder>(&obstacle.shape)) {
      shapes.push_back({cylinder->world_T_cylinder,
                        "<cylinder radius=\"" + exactDecimal(cylinder->radius) + "\" length=\"" +
                            exactDecimal(cylinder->length) + "\"/>"});
    } else {
      const auto& placed = std::get<PlacedMesh>(obstacle.shape);
      const std::string file = "meshes/" + fileStem(obstacle.name, meshes.size()) + ".obj";
      shapes.push_back({placed.world_T_mesh, "<mesh filename=\"" + markupEscaped(file) + "\"/>"});
      meshes.emplace_back(file, placed.mesh);
    }
    const std::string link = "obstacle_" + obstacle.name;
    urdf.link(link, shapes);
    urdf.fixedJoint(link + "_fixed", "world", link, Eigen::Isometry3d::Identity());
  }
}

}  // namespace

UrdfDocument robotUrdf(const RobotModel& robot, const Scene* scene, const UrdfJointSpeeds& speeds) {
  UrdfWriter urdf("srps_robot");
  urdf.link("world");
  writeArm(urdf, robot, speeds.arm);
  writeHand(urdf, robot, speeds.finger);
  std::vector<std::pair<std::string, Mesh>> meshes;
  if (scene) writeScene(urdf, *scene, meshes);
  return urdf.finish(std::move(meshes));
}

}  // namespace srps::modeling
