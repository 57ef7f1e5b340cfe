#pragma once

#include "control/detail/rigid_contact.hpp"
#include "control/simulator.hpp"

#include "modeling/geometry/fingertip_contact.hpp"
#include "modeling/robots/robot_model.hpp"
#include "modeling/world/collision_world.hpp"
#include "modeling/world/robot_collision.hpp"
#include "modeling/world/scene.hpp"

#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace srps::control {

// What a closing finger can meet, as the simulator holds it while a GRASP runs: the arm stands
// still, the objects stay where they are, only the fingers move.
struct HandSurroundings {
  const modeling::Scene& scene;
  const modeling::RobotModel& robot;
  const modeling::CollisionWorld& world;
  const modeling::RobotCollisionChecker& checker;
  const std::vector<std::size_t>& object_bodies;  // the world body of each scene object
  const std::vector<std::unique_ptr<modeling::ContactSurface>>& surfaces;  // object frames
  const std::vector<Eigen::Isometry3d>& object_poses;                      // world_T_object
  modeling::PumaJoints arm;
  Eigen::Isometry3d world_T_palm;
};

// The scene object whose world body is `body` (nullopt: an obstacle or the support).
std::optional<std::size_t> objectOfWorldBody(const std::vector<std::size_t>& object_bodies,
                                             std::size_t body);

// "F1.3": the finger's name and the phalanx (1 proximal … 3 distal); "PALM" for finger −1.
std::string segmentName(const modeling::HandModel& hand, int finger, int phalanx);

// One finger's bodies against the world at a joint step: what it touches and what it collides
// with.
struct FingerProbe {
  std::optional<std::string> collision;  // with an obstacle, the support or a body not allowed
  bool disallowed = false;         // the collision is a contact TOUCH or the scene does not allow
  modeling::CollisionPair bodies;  // of the collision
  std::optional<std::string> blocked_by;  // another finger or the palm in the finger's way
  int phalanx_contact = 0;  // the most proximal phalanx overlapping an object (0: none)
  std::size_t phalanx_object = 0;
  std::optional<FingertipForce> tip;
  std::size_t tip_object = 0;
};

// Finger `finger` at joints `q`, the other fingers as in `hand`. Phalanges may overlap objects
// only where `allowed` lets them; the fingertip may touch any object face the scene marks
// touchable, and its penetration gives the force of eq. (2).
FingerProbe probeFinger(const HandSurroundings& around, const modeling::HandConfiguration& hand,
                        std::size_t finger, const modeling::FingerJoints& q,
                        const SegmentMask& allowed);

// Where phalanx `phalanx` of `finger`, the hand at `hand`, touches scene object `object` (the
// surface point nearest the phalanx's axis, in the object's frame).
std::optional<RigidTouch> phalanxTouch(const HandSurroundings& around,
                                       const modeling::HandConfiguration& hand, std::size_t finger,
                                       int phalanx, std::size_t object);

// The palm bears on every object it rests against, `reach` away or nearer.
struct PalmTouch {
  std::size_t object = 0;
  RigidTouch touch;
};
std::vector<PalmTouch> palmTouches(const HandSurroundings& around,
                                   const modeling::HandConfiguration& hand, double reach);

}  // namespace srps::control
