#pragma once

#include "control/contact_force.hpp"
#include "control/holding.hpp"
#include "control/motion_result.hpp"
#include "control/path_planner.hpp"

#include "modeling/geometry/fingertip_contact.hpp"
#include "modeling/robots/robot_model.hpp"
#include "modeling/world/collision_world.hpp"
#include "modeling/world/robot_collision.hpp"
#include "modeling/world/scene.hpp"

#include <Eigen/Geometry>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace srps::control {

struct SimulationOptions {
  // The largest displacement of any robot point between two collision checks of an arm motion
  // (m), bounded conservatively from the joint steps (RobotModel::displacementBound): a body
  // cannot pass through an obstacle between two checks unless both together are thinner than
  // this.
  double max_step = 0.002;
  // The same for finger motion (m): the resolution at which a phalanx finds its first contact.
  double finger_step = 0.0005;
  double joint_speed = 1.0;      // rad/s of the fastest joint in GO
  double cartesian_speed = 0.1;  // m/s of the palm in GOS
  double angular_speed = 1.0;    // rad/s of the palm's turn in GOS
  double finger_speed = 1.0;     // rad/s of the fastest finger joint
  double default_force = 10.0;   // N: the largest contact force when GRASP gives no FORCE
  double trace_spacing = 0.01;   // m of robot motion between recorded trace steps
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  // Where the arm is when the program starts: Corke's "ready", straight up, hand open.
  modeling::PumaJoints start =
      (modeling::PumaJoints() << 0.0, 1.5707963267948966, -1.5707963267948966, 0.0, 0.0, 0.0)
          .finished();
};

// A contact of the hand with an object, in the world, with its force on the object (eq. 2;
// phalanx contacts stop the phalanx and carry no force).
struct TraceContact {
  std::string segment;  // F1.3 ...
  bool fingertip = false;
  std::string object;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // s of eq. (1), outward
  double depth = 0.0;                                // m
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N
};

struct TraceStep {
  double time = 0.0;  // s since the program started
  modeling::PumaJoints arm = modeling::PumaJoints::Zero();
  std::vector<double> hand;  // 12 values, finger by finger, rad
  std::vector<TraceContact> contacts;
  bool held = false;
  std::string held_object;
  std::string command;
  int line = 0;
  std::vector<Eigen::Isometry3d> objects;  // world_T_object of every scene object, in scene order
};

// Which hand segments a GRASP lets touch: index 0 the palm, 1 + 3·finger + (phalanx − 1).
using SegmentMask = std::array<bool, 10>;

struct GraspRequest {
  modeling::HandConfiguration target;
  std::array<double, 3> max_force{10.0, 10.0, 10.0};  // N, per finger
  SegmentMask allowed{};                              // fingertips may always touch the object
  std::array<bool, 3> moving{true, true, true};
  // Whether every moving finger is meant to end on the object (a grasp, not a preshape):
  // fingers that close to their posture touching nothing are then reported.
  bool expect_contact = true;
};

// The world the SRPS commands act on: the arm and hand of RobotModel in a Scene, moved with
// collision checks, the fingers closing onto objects with the contact forces of eq. (2), and
// objects carried while they are held. Each motion returns a MotionResult: completed, or why
// it stopped (the message without the source position, the bodies, where the arm is); after a
// stop the robot stays at the last collision-free configuration. Deterministic: the same calls
// give the same trace.
class Simulator {
 public:
  Simulator(const modeling::Scene& scene, modeling::RobotModel robot,
            SimulationOptions options = {});
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  const modeling::Scene& scene() const { return scene_; }
  const modeling::RobotModel& robot() const { return robot_; }
  const SimulationOptions& options() const { return options_; }
  const modeling::PumaJoints& arm() const { return q_; }
  const modeling::HandConfiguration& hand() const { return hand_; }
  double time() const { return time_; }

  // Current pose of scene object `index` (it moves while held).
  const Eigen::Isometry3d& objectPose(std::size_t index) const { return object_poses_[index]; }
  std::optional<std::size_t> heldObject() const { return held_; }
  // The object OPEN let go of while a finger still touches it: the arm's motions may touch it
  // with the hand until the hand is first clear of it.
  std::optional<std::size_t> releasedObject() const { return released_; }
  // Where the held object sits in the hand (palm_T_object, frozen when the grasp closed).
  const Eigen::Isometry3d& palmTHeld() const { return palm_T_held_; }
  // Holding (§3) at the current contacts, for the object they touch.
  HoldingResult holding() const;
  std::vector<TraceContact> contacts() const;
  const std::vector<TraceStep>& trace() const { return trace_; }

  // Labels the trace steps that follow.
  void setCommand(std::string name, int line);
  // The starting configuration must be free of collisions.
  MotionResult checkStart();

  // GO: joint interpolation.
  MotionResult moveJoints(const modeling::PumaJoints& target);
  // GOS: the palm along a straight line (position linear, orientation by slerp), each IK step
  // nearest the previous configuration.
  MotionResult moveStraight(const Eigen::Isometry3d& world_T_palm);
  // The configurations the last moveJoints or moveStraight passed through, from its start to
  // where it stopped: the motion a planner proves free, segment by segment.
  const std::vector<modeling::PumaJoints>& lastMotion() const { return last_motion_; }
  // GRASP and its simplified forms; warnings (fingers that touched nothing) are appended.
  MotionResult grasp(const GraspRequest& request, std::vector<std::string>& warnings);
  // OPEN: every finger back to the open configuration, releasing what the hand held.
  MotionResult open(std::vector<std::string>& warnings);

  // The world the arm moves in as it is now, for the planners: the scene's bodies with the objects
  // where they are, the hand's posture, the held object with its orientation constraint. It
  // refers to this simulator, which must outlive it.
  ArmWorld armWorld();

  // A contact the hand makes with an object, in the object's frame.
  struct ActiveContact {
    int finger = 0;  // −1: the palm
    int phalanx = 0;
    bool fingertip = false;
    std::size_t object = 0;  // scene object index
    // Object frame. A fingertip's is eq. (1)'s; a phalanx's or the palm's (rigid, touching) has
    // the surface point nearest the part, `normal` pointing from it to the part, depth 0.
    modeling::FingertipContact contact;
    Eigen::Vector3d force =
        Eigen::Vector3d::Zero();  // object frame; a rigid contact's is not simulated
    double max_force =
        0.0;  // what a rigid contact can push with (the finger's limit; +∞ for the palm)
  };

  // Everything a motion changes, so that a planner can try moves and take them back.
  struct Snapshot {
    modeling::PumaJoints q;
    modeling::HandConfiguration hand;
    double time = 0.0;
    std::size_t trace_size = 0;
    std::vector<Eigen::Isometry3d> object_poses;
    std::optional<std::size_t> held;
    Eigen::Isometry3d palm_T_held = Eigen::Isometry3d::Identity();
    HoldingResult holding;
    std::string command;
    int line = 0;
    modeling::PumaJoints recorded_q;
    modeling::HandConfiguration recorded_hand;
    std::vector<ActiveContact> contacts;
    std::optional<std::size_t> released;
  };
  Snapshot snapshot() const;
  void restore(const Snapshot& snapshot);

  // "J 0.00 90.00 ... (deg)" (and "H ..." with the hand's joints).
  std::string describeArm() const;
  std::string describeHand() const;

 private:
  modeling::CollisionQuery armQuery() const;
  std::optional<modeling::CollisionPair> collisionAt(const modeling::PumaJoints& q,
                                                     const modeling::HandConfiguration& hand);
  std::string collisionMessage(const modeling::CollisionPair& pair) const;
  // The result of a motion that ends here, the arm at q_.
  MotionResult stopped(MotionStatus status, std::string message,
                       std::optional<modeling::CollisionPair> bodies = std::nullopt) const;
  // A motion stopped by `pair` colliding at q, before the arm moved there.
  MotionResult collidedAt(const modeling::PumaJoints& q, const modeling::CollisionPair& pair);
  void record(bool always);
  void updateHolding();
  Eigen::Isometry3d world_T_palm() const { return robot_.world_T_palm(q_); }
  std::string segmentName(int finger, int phalanx) const;

  modeling::Scene scene_;
  modeling::RobotModel robot_;
  SimulationOptions options_;
  modeling::CollisionWorld world_;
  modeling::SceneBodies bodies_;
  std::unique_ptr<modeling::RobotCollisionChecker> checker_;
  std::vector<std::unique_ptr<modeling::ContactSurface>> surfaces_;
  std::vector<Eigen::Isometry3d> object_poses_;

  modeling::PumaJoints q_;
  modeling::HandConfiguration hand_;
  double time_ = 0.0;
  std::vector<ActiveContact> contacts_;
  std::optional<std::size_t> held_;
  std::optional<std::size_t> released_;
  bool handTouches(std::size_t object) const;
  // OPEN lets go of the held object: it stays where it is, or falls onto what is below it.
  void letGo(std::vector<std::string>& warnings);
  void releaseSettled();
  Eigen::Isometry3d palm_T_held_ = Eigen::Isometry3d::Identity();
  HoldingResult holding_;

  std::vector<modeling::PumaJoints> last_motion_;
  std::vector<TraceStep> trace_;
  std::string command_;
  int line_ = 0;
  modeling::PumaJoints recorded_q_;
  modeling::HandConfiguration recorded_hand_;
};

}  // namespace srps::control
