#include "control/simulator.hpp"

#include "control/detail/finger_closing.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/world/robot_collision.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

namespace srps::control {
namespace {

// The fingers' phalanges and fingertips (and, with `palm`, the palm) as robot bodies at a posture.
std::vector<modeling::RobotBody> handParts(const modeling::HandModel& hand,
                                           const Eigen::Isometry3d& world_T_palm,
                                           const modeling::HandConfiguration& posture, bool palm) {
  const modeling::HandBodies bodies = hand.bodies(world_T_palm, posture);
  std::vector<modeling::RobotBody> parts;
  for (const auto& p : bodies.phalanges)
    parts.push_back({p.segment, p.capsule, modeling::RobotModel::kHandLink});
  for (const auto& t : bodies.fingertips)
    parts.push_back({t.segment, t.sphere, modeling::RobotModel::kHandLink});
  if (palm) parts.push_back({"PALM", bodies.palm, modeling::RobotModel::kHandLink});
  return parts;
}

constexpr double kDeg = 180.0 / 3.14159265358979323846;

std::string fixed(double value, int digits = 2) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

std::string millimetres(const Eigen::Vector3d& p) {
  return "(" + fixed(p.x() * 1e3, 1) + ", " + fixed(p.y() * 1e3, 1) + ", " + fixed(p.z() * 1e3, 1) +
         ") mm";
}

std::string describe(const modeling::ArmConfiguration& c) {
  return std::string(c.shoulder == modeling::ShoulderConfig::Left ? "left" : "right") + "/" +
         (c.elbow == modeling::ElbowConfig::Up ? "up" : "down") + "/" +
         (c.wrist == modeling::WristConfig::NoFlip ? "no flip" : "flip");
}

}  // namespace

Simulator::Simulator(const modeling::Scene& scene, modeling::RobotModel robot,
                     SimulationOptions options)
    : scene_(scene), robot_(std::move(robot)), options_(std::move(options)) {
  bodies_ = modeling::addToCollisionWorld(scene_, world_);
  const Eigen::Vector3d up = scene_.support ? scene_.support->up : Eigen::Vector3d::UnitZ();
  const double height = scene_.support ? scene_.support->height : 0.0;
  checker_ = std::make_unique<modeling::RobotCollisionChecker>(robot_, world_, bodies_.support, up,
                                                               height);
  for (const modeling::SceneObject& object : scene_.objects) {
    surfaces_.push_back(std::make_unique<modeling::ContactSurface>(object.mesh));
    object_poses_.push_back(object.world_T_object);
  }
  q_ = options_.start;
  hand_ = robot_.hand().openConfiguration();
  recorded_q_ = q_;
  recorded_hand_ = hand_;
}

Simulator::~Simulator() = default;

void Simulator::setCommand(std::string name, int line) {
  command_ = std::move(name);
  line_ = line;
}

std::string Simulator::describeArm() const {
  std::string text = "J";
  for (int i = 0; i < 6; ++i) text += " " + fixed(q_[i] * kDeg);
  return text + " (deg)";
}

std::string Simulator::describeHand() const {
  std::string text = "H";
  for (const auto& finger : hand_.fingers)
    for (int k = 0; k < 4; ++k) text += " " + fixed(finger[k] * kDeg);
  return text + " (deg)";
}

std::string Simulator::segmentName(int finger, int phalanx) const {
  return control::segmentName(robot_.hand(), finger, phalanx);
}

modeling::CollisionQuery Simulator::armQuery() const {
  modeling::CollisionQuery query;
  if (released_) query.hand_may_touch.push_back(bodies_.objects[*released_]);
  if (held_) {
    query.held = bodies_.objects[*held_];
    query.world_T_held = object_poses_[*held_];
    query.held_mesh = &scene_.objects[*held_].mesh;
  }
  return query;
}

std::optional<modeling::CollisionPair> Simulator::collisionAt(
    const modeling::PumaJoints& q, const modeling::HandConfiguration& hand) {
  modeling::CollisionQuery query = armQuery();
  if (held_) query.world_T_held = robot_.world_T_palm(q) * palm_T_held_;
  return checker_->check(q, hand, query);
}

std::string Simulator::collisionMessage(const modeling::CollisionPair& pair) const {
  std::string message = "collision between " + pair.first + " and " + pair.second;
  if (!held_ && !contacts_.empty())
    message += " (the hand touches '" + scene_.objects[contacts_.front().object].name +
               "' but does not hold it)";
  return message;
}

MotionResult Simulator::stopped(MotionStatus status, std::string message,
                                std::optional<modeling::CollisionPair> bodies) const {
  return {status, std::move(message), std::move(bodies), q_};
}

MotionResult Simulator::collidedAt(const modeling::PumaJoints& q,
                                   const modeling::CollisionPair& pair) {
  record(true);
  modeling::PumaJoints shown = q_;
  q_ = q;
  const std::string at = describeArm();
  q_ = shown;
  return stopped(MotionStatus::collision, collisionMessage(pair) + " at " + at, pair);
}

MotionResult Simulator::checkStart() {
  record(true);
  if (auto pair = collisionAt(q_, hand_))
    return stopped(MotionStatus::collision,
                   collisionMessage(*pair) + " at " + describeArm() + " (the start)", *pair);
  return stopped(MotionStatus::completed, "");
}

void Simulator::record(bool always) {
  const double moved = std::max(robot_.displacementBound(recorded_q_, q_),
                                robot_.fingerDisplacementBound(recorded_hand_, hand_));
  if (!always && moved < options_.trace_spacing) return;
  TraceStep step;
  step.time = time_;
  step.arm = q_;
  for (const auto& finger : hand_.fingers)
    for (int k = 0; k < 4; ++k) step.hand.push_back(finger[k]);
  step.contacts = contacts();
  step.held = held_.has_value();
  if (held_) step.held_object = scene_.objects[*held_].name;
  step.command = command_;
  step.line = line_;
  step.objects = object_poses_;
  trace_.push_back(std::move(step));
  recorded_q_ = q_;
  recorded_hand_ = hand_;
}

std::vector<TraceContact> Simulator::contacts() const {
  std::vector<TraceContact> out;
  for (const ActiveContact& c : contacts_) {
    const Eigen::Isometry3d& world_T_object = object_poses_[c.object];
    TraceContact t;
    t.segment = segmentName(c.finger, c.phalanx);
    t.fingertip = c.fingertip;
    t.object = scene_.objects[c.object].name;
    t.point = world_T_object * c.contact.surface_point;
    t.normal = world_T_object.linear() * c.contact.normal;
    t.depth = c.contact.depth;
    t.force = world_T_object.linear() * c.force;
    out.push_back(std::move(t));
  }
  return out;
}

HoldingResult Simulator::holding() const { return holding_; }

void Simulator::updateHolding() {
  holding_ = HoldingResult{};
  held_.reset();
  if (contacts_.empty()) {
    holding_.reason = "nothing touches an object";
    return;
  }
  const std::size_t object = contacts_.front().object;
  for (const ActiveContact& c : contacts_)
    if (c.object != object) {
      holding_.reason = "the hand touches more than one object";
      return;
    }
  const modeling::SceneObject& model = scene_.objects[object];
  const Eigen::Isometry3d& world_T_object = object_poses_[object];
  std::vector<HoldingContact> forces;
  for (const ActiveContact& c : contacts_) {
    HoldingContact contact{world_T_object * c.contact.surface_point,
                           world_T_object.linear() * c.force, model.mu};
    if (!c.fingertip) {
      contact.rigid = true;
      contact.normal = -(world_T_object.linear() * c.contact.normal);  // it pushes into the object
      contact.max_normal_force = c.max_force;
    }
    forces.push_back(contact);
  }
  holding_ =
      checkHolding(forces, world_T_object * model.centre_of_gravity, model.mass, options_.gravity);
  if (holding_.holds) {
    held_ = object;
    palm_T_held_ = world_T_palm().inverse() * world_T_object;
  }
}

MotionResult Simulator::moveJoints(const modeling::PumaJoints& target) {
  const modeling::PumaJoints start = q_;
  last_motion_.assign(1, start);
  const double bound = robot_.displacementBound(start, target);
  const int steps = std::max(1, static_cast<int>(std::ceil(bound / options_.max_step)));
  const double duration = (target - start).cwiseAbs().maxCoeff() / options_.joint_speed;
  for (int k = 1; k <= steps; ++k) {
    const modeling::PumaJoints q = start + (target - start) * (static_cast<double>(k) / steps);
    if (auto pair = collisionAt(q, hand_)) return collidedAt(q, *pair);
    q_ = q;
    last_motion_.push_back(q);
    time_ += duration / steps;
    if (held_) {
      object_poses_[*held_] = world_T_palm() * palm_T_held_;
      world_.setPose(bodies_.objects[*held_], object_poses_[*held_]);
    }
    releaseSettled();
    record(k == steps);
  }
  return stopped(MotionStatus::completed, "");
}

MotionResult Simulator::moveStraight(const Eigen::Isometry3d& world_T_goal) {
  const Eigen::Isometry3d world_T_start = world_T_palm();
  const Eigen::Quaterniond r_start(world_T_start.linear()), r_goal(world_T_goal.linear());
  const double distance = (world_T_goal.translation() - world_T_start.translation()).norm();
  const double angle = r_start.angularDistance(r_goal);
  const double duration =
      std::max(distance / options_.cartesian_speed, angle / options_.angular_speed);
  const auto poseAt = [&](double s) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = (1.0 - s) * world_T_start.translation() + s * world_T_goal.translation();
    pose.linear() = r_start.slerp(s, r_goal).normalized().toRotationMatrix();
    return pose;
  };
  const modeling::Puma560& arm = robot_.arm();
  last_motion_.assign(1, q_);
  // The branch (shoulder, elbow, wrist) the line starts on; at a singular start the labels of the
  // merged branches are not told apart, so the first regular step sets it.
  std::optional<modeling::ArmConfiguration> branch;
  {
    const auto first = arm.nearestSolution(arm.flangePoseFor(world_T_start), q_);
    if (first.solution && !first.solution->singularity.any())
      branch = first.solution->configuration;
  }
  double s = 0.0;
  double ds = std::min(1.0, options_.max_step / std::max(distance + 0.5 * angle, 1e-9));
  while (s < 1.0) {
    const double next = std::min(1.0, s + ds);
    const Eigen::Isometry3d pose = poseAt(next);
    const modeling::NearestIkResult ik = arm.nearestSolution(arm.flangePoseFor(pose), q_);
    if (!ik.solution) {
      record(true);
      return stopped(MotionStatus::unreachable,
                     "the straight line leaves the reachable workspace " + fixed(100.0 * next, 0) +
                         "% of the way, palm at " + millimetres(pose.translation()) +
                         " (IK: " + std::string(modeling::describe(ik.status)) + ")");
    }
    const modeling::PumaJoints q = ik.solution->q;
    const double moved = robot_.displacementBound(q_, q);
    if (moved > options_.max_step) {
      ds *= 0.5;
      if (ds < 1e-9) {
        record(true);
        // The joints would have to jump: near a singularity, where a joint's speed is unbounded.
        const modeling::SingularityReport sing = arm.singularities(q_);
        std::string near;
        if (sing.wrist_measure < 0.05)
          near = "near a wrist singularity, |sin q5| = " + fixed(sing.wrist_measure, 4);
        else if (sing.elbow_distance < 0.01)
          near =
              "near an elbow singularity, " + fixed(sing.elbow_distance * 1e3, 1) + " mm from it";
        else if (sing.shoulder_distance < 0.01)
          near = "near a shoulder singularity, " + fixed(sing.shoulder_distance * 1e3, 1) +
                 " mm from it";
        else
          near = "the joints would jump to another branch";
        return stopped(MotionStatus::singularity,
                       "the straight line cannot be followed continuously at palm " +
                           millimetres(pose.translation()) + " (" + near + ") at " + describeArm());
      }
      continue;
    }
    if (branch && ik.solution->configuration != *branch && !ik.solution->singularity.any()) {
      // The eight branches meet only at singularities: changing one means passing through it.
      const modeling::ArmConfiguration& to = ik.solution->configuration;
      const char* which = to.shoulder != branch->shoulder ? "shoulder"
                          : to.elbow != branch->elbow     ? "elbow"
                                                          : "wrist";
      record(true);
      return stopped(MotionStatus::singularity, std::string("the straight line passes a ") + which +
                                                    " singularity: it needs a branch switch (" +
                                                    describe(*branch) + " to " + describe(to) +
                                                    ") at palm " + millimetres(pose.translation()) +
                                                    ", " + describeArm());
    }
    // Ending on a singular pose (a J target such as "ready") is allowed; passing one is not.
    if (ik.solution->singularity.any() && next < 1.0) {
      record(true);
      const auto& sing = ik.solution->singularity;
      return stopped(MotionStatus::singularity, std::string("the straight line passes a ") +
                                                    (sing.wrist   ? "wrist"
                                                     : sing.elbow ? "elbow"
                                                                  : "shoulder") +
                                                    " singularity at palm " +
                                                    millimetres(pose.translation()) + ", " +
                                                    describeArm());
    }
    if (auto pair = collisionAt(q, hand_)) return collidedAt(q, *pair);
    if (!ik.solution->singularity.any()) branch = ik.solution->configuration;
    q_ = q;
    last_motion_.push_back(q);
    time_ += duration * (next - s);
    s = next;
    if (held_) {
      object_poses_[*held_] = world_T_palm() * palm_T_held_;
      world_.setPose(bodies_.objects[*held_], object_poses_[*held_]);
    }
    releaseSettled();
    record(s >= 1.0);
    if (moved < 0.5 * options_.max_step) ds *= 1.5;
  }
  return stopped(MotionStatus::completed, "");
}

MotionResult Simulator::grasp(const GraspRequest& request, std::vector<std::string>& warnings) {
  released_.reset();  // the hand closes again: its contacts are what it touches now
  const modeling::HandModel& hand = robot_.hand();
  const std::size_t fingers = hand.fingerCount();
  if (request.target.fingers.size() != fingers)
    return stopped(MotionStatus::invalid_request,
                   "the posture has " + std::to_string(request.target.fingers.size()) +
                       " fingers, the hand " + std::to_string(fingers));
  const HandSurroundings around{scene_,    robot_,        world_, *checker_,     bodies_.objects,
                                surfaces_, object_poses_, q_,     world_T_palm()};
  // Contacts made earlier by fingers that do not move stay; the moving fingers start afresh.
  std::vector<ActiveContact> kept;
  for (const ActiveContact& c : contacts_)
    if (c.finger >= 0 && !request.moving[static_cast<std::size_t>(c.finger)]) kept.push_back(c);
  contacts_ = kept;
  const auto probe = [&](std::size_t f, const modeling::FingerJoints& q) {
    return probeFinger(around, hand_, f, q, request.allowed);
  };

  struct FingerState {
    std::array<bool, 4> active{true, true, true, true};
    bool done = false;
    bool touched = false;
    modeling::FingerJoints step = modeling::FingerJoints::Zero();
    std::string stop;  // why it stopped
  };
  std::vector<FingerState> state(fingers);
  const modeling::HandConfiguration start = hand_;
  modeling::HandConfiguration goal = hand_;
  for (std::size_t f = 0; f < fingers; ++f)
    if (request.moving[f])
      goal.fingers[f] = request.target.fingers[f];
    else
      state[f].done = true;
  const double bound = robot_.fingerDisplacementBound(start, goal);
  const int steps = std::max(1, static_cast<int>(std::ceil(bound / options_.finger_step)));
  double largest = 0.0;
  for (std::size_t f = 0; f < fingers; ++f) {
    state[f].step = (goal.fingers[f] - start.fingers[f]) / steps;
    largest = std::max(largest, (goal.fingers[f] - start.fingers[f]).cwiseAbs().maxCoeff());
  }
  const double dt = largest / options_.finger_speed / steps;

  std::vector<std::optional<ActiveContact>> tips(fingers), phalanges(fingers);
  // Each joint advances by its step towards the goal, clamped there; a phalanx's stop costs the
  // joints beyond it nothing, so the loop runs until every finger is done (a safety bound of
  // twice the step count, which no finger needs).
  for (int k = 1; k <= 2 * steps + 2; ++k) {
    bool any = false;
    for (std::size_t f = 0; f < fingers; ++f) {
      FingerState& s = state[f];
      if (s.done) continue;
      const modeling::FingerJoints previous = hand_.fingers[f];
      modeling::FingerJoints q = previous;
      bool moved = false;
      for (int j = 0; j < 4; ++j) {
        if (!s.active[static_cast<std::size_t>(j)]) continue;
        const double remaining = goal.fingers[f][j] - previous[j];
        const double step = std::abs(s.step[j]);
        q[j] = std::abs(remaining) <= step ? goal.fingers[f][j]
                                           : previous[j] + std::copysign(step, remaining);
        moved = moved || q[j] != previous[j];
      }
      if (!moved) {
        s.done = true;
        continue;
      }
      any = true;
      FingerProbe p = probe(f, q);
      if (p.collision) {
        record(true);
        return stopped(p.disallowed ? MotionStatus::disallowed_contact : MotionStatus::collision,
                       *p.collision + " at " + describeArm() + ", " + describeHand(), p.bodies);
      }
      if (p.blocked_by) {
        // The step that overlapped is not taken; the finger rests where it is.
        s.done = true;
        s.stop = *p.blocked_by;
        continue;
      }
      if (p.phalanx_contact > 0) {
        // The phalanx stops at its first contact, and with it every joint that moves it; the
        // joints beyond go on.
        for (int j = 0; j <= p.phalanx_contact; ++j) s.active[static_cast<std::size_t>(j)] = false;
        if (p.phalanx_contact == 3) s.active[3] = false;
        s.touched = true;
        ActiveContact c;
        c.finger = static_cast<int>(f);
        c.phalanx = p.phalanx_contact;
        c.object = p.phalanx_object;
        c.max_force = request.max_force[f];
        // Where it touches: the finger stays at `previous`, the step that overlapped not taken.
        modeling::HandConfiguration stopped = hand_;
        stopped.fingers[f] = previous;
        if (const auto touch = phalanxTouch(around, stopped, f, c.phalanx, c.object)) {
          c.contact.surface_point = touch->surface.point;
          c.contact.triangle = touch->surface.triangle;
          c.contact.normal = touch->outward;
        }
        phalanges[f] = c;
        if (std::none_of(s.active.begin(), s.active.end(), [](bool a) { return a; })) {
          s.done = true;
          s.stop = "phalanx " + std::to_string(p.phalanx_contact) + " in contact";
        }
        continue;  // the step that overlapped is not taken
      }
      if (p.tip) {
        const modeling::SceneObject& model = scene_.objects[p.tip_object];
        const double static_force = model.stiffness * std::sqrt(p.tip->contact.depth);
        s.touched = true;
        if (static_force > request.max_force[f]) {
          // Bisect the step to the joint values where the force reaches the limit.
          double lo = 0.0, hi = 1.0;
          for (int it = 0; it < 40; ++it) {
            const double mid = 0.5 * (lo + hi);
            const FingerProbe m = probe(f, previous + mid * (q - previous));
            const double force = m.tip ? model.stiffness * std::sqrt(m.tip->contact.depth) : 0.0;
            (force > request.max_force[f] ? hi : lo) = mid;
          }
          const modeling::FingerJoints step_end = q;
          const std::size_t touched_object = p.tip_object;
          q = previous + lo * (step_end - previous);
          p = probe(f, q);
          if (!p.tip) {
            // The contact appeared already deeper than the limit allows: the nearest point of
            // the surface jumped (a crease, where two sheets of a carved mesh meet), so the depth
            // is not continuous along the step. The finger stops at its first touching posture
            // and presses there with the limit, as its force control would, instead of ending
            // untouched.
            const modeling::FingerJoints touching = previous + hi * (step_end - previous);
            FingerProbe first = probe(f, touching);
            if (first.tip && first.tip_object == touched_object && !first.collision &&
                !first.blocked_by && first.phalanx_contact == 0) {
              const double depth = std::pow(request.max_force[f] / model.stiffness, 2);
              first.tip->contact.depth = depth;
              first.tip->contact.penetration = -depth * first.tip->contact.normal;
              q = touching;
              p = first;
            }
          }
          s.done = true;
          s.stop = "force limit";
        }
        if (p.tip) {
          const double prior = tips[f] ? tips[f]->contact.depth : 0.0;
          ActiveContact c;
          c.finger = static_cast<int>(f);
          c.phalanx = 3;
          c.fingertip = true;
          c.object = p.tip_object;
          c.contact = p.tip->contact;
          c.force =
              contactForce(p.tip->contact.penetration, p.tip->contact.normal,
                           s.done ? 0.0 : (p.tip->contact.depth - prior) / std::max(dt, 1e-12),
                           {model.stiffness, model.damping});
          tips[f] = c;
        }
      } else {
        tips[f].reset();
      }
      hand_.fingers[f] = q;
    }
    if (!any) break;
    time_ += dt;
    contacts_ = kept;
    for (std::size_t f = 0; f < fingers; ++f) {
      if (phalanges[f]) contacts_.push_back(*phalanges[f]);
      if (tips[f]) contacts_.push_back(*tips[f]);
    }
    record(false);
  }
  // At rest the damping term vanishes: the forces are Kc·√depth along −s.
  for (ActiveContact& c : contacts_)
    if (c.fingertip) {
      const modeling::SceneObject& model = scene_.objects[c.object];
      c.force = contactForce(c.contact.penetration, c.contact.normal, 0.0,
                             {model.stiffness, model.damping});
    }
  // The palm, where the grasp lets it touch (GRIP), bears on an object it rests against: one
  // finger step away or nearer (the closing fingers stop as near).
  if (request.allowed[0])
    for (const PalmTouch& palm : palmTouches(around, hand_, options_.finger_step)) {
      ActiveContact c;
      c.finger = -1;
      c.object = palm.object;
      c.contact.surface_point = palm.touch.surface.point;
      c.contact.triangle = palm.touch.surface.triangle;
      c.contact.normal = palm.touch.outward;
      c.max_force = std::numeric_limits<double>::infinity();
      contacts_.push_back(c);
    }
  if (request.expect_contact)
    for (std::size_t f = 0; f < fingers; ++f)
      if (request.moving[f] && !state[f].touched)
        warnings.push_back("finger " + hand.finger(f).name +
                           " closed to its posture without touching anything");
  updateHolding();
  record(true);
  return stopped(MotionStatus::completed, "");
}

MotionResult Simulator::open(std::vector<std::string>& warnings) {
  const modeling::HandModel& hand = robot_.hand();
  const modeling::HandConfiguration start = hand_;
  // A segment touching an object when OPEN starts may go on touching it while it withdraws.
  std::set<std::pair<std::string, std::size_t>> touching;
  for (const ActiveContact& c : contacts_)
    touching.insert({segmentName(c.finger, c.phalanx), c.object});
  const Eigen::Isometry3d palm = world_T_palm();
  const auto stepsTo = [&](const modeling::HandConfiguration& goal) {
    const double bound = robot_.fingerDisplacementBound(start, goal);
    return std::max(1, static_cast<int>(std::ceil(bound / options_.finger_step)));
  };
  const auto postureAt = [&](const modeling::HandConfiguration& goal, int k, int steps) {
    modeling::HandConfiguration configuration = start;
    for (std::size_t f = 0; f < hand.fingerCount(); ++f)
      configuration.fingers[f] = start.fingers[f] + (goal.fingers[f] - start.fingers[f]) *
                                                        (static_cast<double>(k) / steps);
    return configuration;
  };
  // The first collision of the opening motion to `goal`, at step `at` of `steps`.
  const auto collisionOnTheWay = [&](const modeling::HandConfiguration& goal,
                                     int& at) -> std::optional<modeling::CollisionPair> {
    const int steps = stepsTo(goal);
    for (int k = 1; k <= steps; ++k) {
      for (const modeling::RobotBody& body :
           handParts(hand, palm, postureAt(goal, k, steps), false))
        for (std::size_t w = 0; w < world_.size(); ++w) {
          if (!checker_->overlaps(body, w)) continue;
          const auto object = objectOfWorldBody(bodies_.objects, w);
          if (object && touching.count({body.name, *object})) continue;
          at = k;
          return modeling::CollisionPair{body.name, world_.name(w)};
        }
    }
    return std::nullopt;
  };
  // Whether the hand at `posture` touches nothing at all.
  const auto clearAt = [&](const modeling::HandConfiguration& posture) {
    for (const modeling::RobotBody& body : handParts(hand, palm, posture, false))
      for (std::size_t w = 0; w < world_.size(); ++w)
        if (checker_->overlaps(body, w)) return false;
    return true;
  };
  // §3: OPEN straightens the fingers and takes them to the edge of the palm. This hand turns the
  // straight fingers out at the knuckle instead (HandModel::releaseConfiguration), as far as they
  // go without touching anything: fully, half way, or not at all (a finger beside the support
  // after a grasp from the side would sweep into it). A posture that leaves the fingers clear of
  // what they held is preferred, so that the arm can leave from there.
  const modeling::HandConfiguration straight = hand.openConfiguration();
  const modeling::HandConfiguration wide = hand.releaseConfiguration();
  std::vector<modeling::HandConfiguration> candidates;
  for (const double share : {1.0, 0.5, 0.0}) {
    modeling::HandConfiguration turned = straight;
    for (std::size_t f = 0; f < hand.fingerCount(); ++f)
      turned.fingers[f] = straight.fingers[f] + share * (wide.fingers[f] - straight.fingers[f]);
    candidates.push_back(turned);
  }
  std::optional<modeling::HandConfiguration> free_motion;
  std::optional<modeling::HandConfiguration> free_end;
  for (const modeling::HandConfiguration& candidate : candidates) {
    int at = 0;
    if (collisionOnTheWay(candidate, at)) continue;
    if (!free_motion) free_motion = candidate;
    if (clearAt(candidate)) {
      free_end = candidate;
      break;
    }
  }
  const modeling::HandConfiguration goal = free_end      ? *free_end
                                           : free_motion ? *free_motion
                                                         : straight;
  const int steps = stepsTo(goal);
  int collided_at = steps + 1;
  const std::optional<modeling::CollisionPair> collision = collisionOnTheWay(goal, collided_at);
  double largest = 0.0;
  for (std::size_t f = 0; f < hand.fingerCount(); ++f)
    largest = std::max(largest, (goal.fingers[f] - start.fingers[f]).cwiseAbs().maxCoeff());
  for (int k = 1; k <= steps; ++k) {
    if (k == collided_at) {
      record(true);
      return stopped(MotionStatus::collision,
                     "collision between " + collision->first + " and " + collision->second +
                         " while opening, at " + describeArm() + ", " + describeHand(),
                     *collision);
    }
    hand_ = postureAt(goal, k, steps);
    time_ += largest / options_.finger_speed / steps;
    if (k == 1) contacts_.clear();
    record(k == steps);
  }
  contacts_.clear();
  if (held_) letGo(warnings);
  // A finger that pressed on an object may still touch it once open: the arm's next motion may
  // go on touching it until the hand is clear (releaseSettled), as a hand backs out of a place.
  released_.reset();
  for (const auto& [segment, object] : touching)
    if (handTouches(object)) {
      released_ = object;
      break;
    }
  updateHolding();
  record(true);
  return stopped(MotionStatus::completed, "");
}

void Simulator::letGo(std::vector<std::string>& warnings) {
  const std::size_t object = *held_;
  held_.reset();
  holding_ = HoldingResult{};
  holding_.reason = "released";
  // Released, the object stays where it is; in the air it falls onto the support.
  const modeling::SceneObject& model = scene_.objects[object];
  if (scene_.support) {
    const Eigen::Vector3d up = scene_.support->up;
    double lowest = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& v : model.mesh.vertices)
      lowest = std::min(lowest, up.dot(object_poses_[object] * v) - scene_.support->height);
    if (lowest > modeling::RobotCollisionChecker::kRestTolerance) {
      // It falls straight down onto the first body below it (a shelf, another object), or the
      // support: found in 1 mm steps, then bisected to 0.1 mm.
      const std::size_t body = bodies_.objects[object];
      const Eigen::Isometry3d released = object_poses_[object];
      const auto landsOn = [&](double drop) -> std::optional<std::size_t> {
        Eigen::Isometry3d pose = released;
        pose.pretranslate(-drop * up);
        world_.setPose(body, pose);
        for (std::size_t w = 0; w < world_.size(); ++w)
          if (w != body && (!bodies_.support || w != *bodies_.support) &&
              world_.bodiesOverlap(body, w))
            return w;
        return std::nullopt;
      };
      double drop = lowest;
      std::string onto = scene_.support->name;
      double free = 0.0;
      for (double d = 0.0;; d = std::min(d + 0.001, lowest)) {
        if (const auto hit = landsOn(d)) {
          double lo = free, hi = d;
          while (hi - lo > 1e-4) {
            const double mid = 0.5 * (lo + hi);
            (landsOn(mid) ? hi : lo) = mid;
          }
          drop = lo;
          onto = world_.name(*hit);
          break;
        }
        free = d;
        if (d >= lowest) break;
      }
      if (drop > modeling::RobotCollisionChecker::kRestTolerance)
        warnings.push_back("'" + model.name + "' was released " + fixed(drop * 1e3, 1) +
                           " mm above '" + onto + "' and dropped onto it");
      object_poses_[object] = released;
      object_poses_[object].pretranslate(-drop * up);
      world_.setPose(body, object_poses_[object]);
    }
  } else {
    warnings.push_back("'" + model.name +
                       "' was released with no support below it; it stays where it is");
  }
  checker_->refreshBounds();
}

bool Simulator::handTouches(std::size_t object) const {
  const std::size_t body = bodies_.objects[object];
  for (const modeling::RobotBody& part : handParts(robot_.hand(), world_T_palm(), hand_, true))
    if (checker_->overlaps(part, body)) return true;
  return false;
}

void Simulator::releaseSettled() {
  if (released_ && !handTouches(*released_)) released_.reset();
}

}  // namespace srps::control

namespace srps::control {

ArmWorld Simulator::armWorld() {
  ArmWorld arm;
  arm.robot = &robot_;
  arm.world = &world_;
  arm.support = bodies_.support;
  if (scene_.support) {
    arm.support_up = scene_.support->up;
    arm.support_height = scene_.support->height;
  }
  arm.hand = hand_;
  if (released_) arm.hand_may_touch.push_back(bodies_.objects[*released_]);
  if (held_) {
    const modeling::SceneObject& object = scene_.objects[*held_];
    modeling::CarriedObject carried;
    carried.world_body = bodies_.objects[*held_];
    carried.palm_T_object = palm_T_held_;
    carried.bounds = modeling::boundingBox(object.mesh);
    arm.carried = carried;
    arm.carried_mesh = &object.mesh;
    if (object.orientation_constraint)
      arm.tilt =
          TiltLimit{(palm_T_held_.linear() * object.orientation_constraint->axis).normalized(),
                    arm.support_up, object.orientation_constraint->max_angle};
  }
  return arm;
}

Simulator::Snapshot Simulator::snapshot() const {
  return Snapshot{q_,       hand_,    time_, trace_.size(), object_poses_,  held_,     palm_T_held_,
                  holding_, command_, line_, recorded_q_,   recorded_hand_, contacts_, released_};
}

void Simulator::restore(const Snapshot& s) {
  q_ = s.q;
  hand_ = s.hand;
  time_ = s.time;
  trace_.resize(std::min(trace_.size(), s.trace_size));
  object_poses_ = s.object_poses;
  for (std::size_t i = 0; i < object_poses_.size(); ++i)
    world_.setPose(bodies_.objects[i], object_poses_[i]);
  checker_->refreshBounds();
  held_ = s.held;
  palm_T_held_ = s.palm_T_held;
  holding_ = s.holding;
  command_ = s.command;
  line_ = s.line;
  recorded_q_ = s.recorded_q;
  recorded_hand_ = s.recorded_hand;
  contacts_ = s.contacts;
  released_ = s.released;
}

}  // namespace srps::control
