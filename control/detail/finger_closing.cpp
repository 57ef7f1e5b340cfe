#include "control/detail/finger_closing.hpp"

#include "control/contact_force.hpp"

#include <algorithm>

namespace srps::control {
namespace {

// The hand model's bodies list four capsules per finger: the knuckle link and the proximal
// phalanx (both segment 1), the middle (2) and the distal (3) phalanges. The phalanx the j-th
// capsule of a finger belongs to:
int phalanxOfCapsule(std::size_t j, std::size_t per_finger) {
  return std::max(static_cast<int>(j) - static_cast<int>(per_finger) + 4, 1);
}

}  // namespace

std::optional<std::size_t> objectOfWorldBody(const std::vector<std::size_t>& object_bodies,
                                             std::size_t body) {
  for (std::size_t i = 0; i < object_bodies.size(); ++i)
    if (object_bodies[i] == body) return i;
  return std::nullopt;
}

std::string segmentName(const modeling::HandModel& hand, int finger, int phalanx) {
  if (finger < 0) return "PALM";
  return hand.finger(static_cast<std::size_t>(finger)).name + "." + std::to_string(phalanx);
}

FingerProbe probeFinger(const HandSurroundings& around, const modeling::HandConfiguration& hand,
                        std::size_t finger, const modeling::FingerJoints& q,
                        const SegmentMask& allowed) {
  const modeling::HandModel& model = around.robot.hand();
  FingerProbe result;
  modeling::HandConfiguration configuration = hand;
  configuration.fingers[finger] = q;
  const modeling::HandBodies bodies = model.bodies(around.world_T_palm, configuration);
  const std::size_t per_finger = bodies.phalanges.size() / model.fingerCount();
  const int f = static_cast<int>(finger);
  for (std::size_t j = 0; j < per_finger && !result.collision; ++j) {
    const int k = phalanxOfCapsule(j, per_finger);
    const modeling::Capsule& capsule = bodies.phalanges[per_finger * finger + j].capsule;
    const std::string name = segmentName(model, f, k);
    for (std::size_t w = 0; w < around.world.size(); ++w) {
      const modeling::RobotBody body{name, capsule, modeling::RobotModel::kHandLink};
      if (!around.checker.overlaps(body, w)) continue;
      const auto object = objectOfWorldBody(around.object_bodies, w);
      if (!object) {
        result.collision = "collision between " + name + " and " + around.world.name(w);
        result.bodies = {name, around.world.name(w)};
        break;
      }
      if (!allowed[1 + 3 * finger + static_cast<std::size_t>(k - 1)]) {
        result.collision =
            name + " touches '" + around.world.name(w) + "' (TOUCH does not allow it)";
        result.bodies = {name, around.world.name(w)};
        result.disallowed = true;
        break;
      }
      if (result.phalanx_contact == 0 || k < result.phalanx_contact) {
        result.phalanx_contact = k;
        result.phalanx_object = *object;
      }
    }
  }
  if (result.collision) return result;
  // The other fingers and the palm: a finger closing onto them stops there, as on an object.
  const std::vector<modeling::RobotBody> robot_bodies =
      around.robot.bodies(around.arm, configuration);
  for (const modeling::RobotBody& u : robot_bodies) {
    if (u.link != modeling::RobotModel::kHandLink || u.finger != f) continue;
    for (const modeling::RobotBody& v : robot_bodies)
      if (v.link == modeling::RobotModel::kHandLink && v.finger != f &&
          modeling::handPartsMustStayApart(u, v) && modeling::shapesOverlap(u.shape, v.shape)) {
        result.blocked_by = u.name + " against " + v.name;
        return result;
      }
  }
  const modeling::Sphere& tip = bodies.fingertips[finger].sphere;
  for (std::size_t w = 0; w < around.world.size(); ++w) {
    const modeling::RobotBody body{segmentName(model, f, 3), tip, modeling::RobotModel::kHandLink};
    if (!around.checker.overlaps(body, w)) continue;
    const auto object = objectOfWorldBody(around.object_bodies, w);
    if (!object) {
      result.collision =
          "collision between " + body.name + " (fingertip) and " + around.world.name(w);
      result.bodies = {body.name, around.world.name(w)};
      return result;
    }
    const modeling::SceneObject& touched = around.scene.objects[*object];
    const Eigen::Isometry3d object_T_world = around.object_poses[*object].inverse();
    result.tip =
        fingertipForce(*around.surfaces[*object], {object_T_world * tip.centre, tip.radius},
                       {touched.stiffness, touched.damping});
    if (result.tip) {
      const std::vector<bool>& touchable = touched.touchable;
      const auto triangle = static_cast<std::size_t>(result.tip->contact.triangle);
      if (!touchable.empty() && triangle < touchable.size() && !touchable[triangle]) {
        result.collision = body.name + " (fingertip) touches '" + touched.name + "' on triangle " +
                           std::to_string(triangle) + ", which the scene marks untouchable";
        result.bodies = {body.name, touched.name};
        result.disallowed = true;
        result.tip.reset();
        return result;
      }
      result.tip_object = *object;
      break;
    }
  }
  return result;
}

std::optional<RigidTouch> phalanxTouch(const HandSurroundings& around,
                                       const modeling::HandConfiguration& hand, std::size_t finger,
                                       int phalanx, std::size_t object) {
  const modeling::HandBodies at = around.robot.hand().bodies(around.world_T_palm, hand);
  const std::size_t per_finger = at.phalanges.size() / around.robot.hand().fingerCount();
  const Eigen::Isometry3d object_T_world = around.object_poses[object].inverse();
  std::optional<RigidTouch> nearest;
  for (std::size_t j = 0; j < per_finger; ++j) {
    if (phalanxOfCapsule(j, per_finger) != phalanx) continue;
    const modeling::Capsule& capsule = at.phalanges[per_finger * finger + j].capsule;
    const auto touch = touchOfSegment(*around.surfaces[object], object_T_world * capsule.a,
                                      object_T_world * capsule.b);
    if (touch && (!nearest || touch->surface.distance < nearest->surface.distance)) nearest = touch;
  }
  return nearest;
}

std::vector<PalmTouch> palmTouches(const HandSurroundings& around,
                                   const modeling::HandConfiguration& hand, double reach) {
  std::vector<PalmTouch> touches;
  const modeling::OrientedBox palm = around.robot.hand().bodies(around.world_T_palm, hand).palm;
  for (std::size_t object = 0; object < around.scene.objects.size(); ++object) {
    if (around.world.proximity(palm, around.object_bodies[object]).distance > reach) continue;
    modeling::OrientedBox local = palm;
    local.world_T_box = around.object_poses[object].inverse() * palm.world_T_box;
    if (const auto touch = touchOfBoxFace(*around.surfaces[object], local))
      touches.push_back({object, *touch});
  }
  return touches;
}

}  // namespace srps::control
