#include "control/interpreter.hpp"

#include "control/detail/lexer.hpp"

#include <cmath>
#include <cstdio>
#include <map>

namespace srps::control {
namespace {

constexpr double kRad = 3.14159265358979323846 / 180.0;

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

struct Posture {
  double abduction, f1, f2, f3;  // deg
};

// Every finger alike; the flexion targets are where a finger goes when nothing stops it.
const std::map<std::string, Posture>& postureTable() {
  static const std::map<std::string, Posture> table{
      {"tripod", {0.0, 40.0, 30.0, 30.0}},  // fingertips towards the palm axis
      {"wrap", {0.0, 90.0, 90.0, 90.0}},    // every phalanx curled: a cylindrical power grasp
      {"sphere", {0.0, 60.0, 45.0, 30.0}},  // a spherical power grasp
      {"hook", {0.0, 0.0, 90.0, 90.0}},     // proximal phalanges straight, the rest curled
  };
  return table;
}

modeling::HandConfiguration uniform(const modeling::HandModel& hand, const Posture& p) {
  modeling::HandConfiguration c;
  for (std::size_t f = 0; f < hand.fingerCount(); ++f)
    c.fingers.push_back(
        modeling::FingerJoints(p.abduction * kRad, p.f1 * kRad, p.f2 * kRad, p.f3 * kRad));
  return c;
}

std::string fixed(double value, int digits = 1) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

// Index of a segment in a SegmentMask: 0 the palm, 1 + 3·(finger − 1) + (phalanx − 1).
std::size_t maskIndex(const HandSegment& s) {
  return s.finger == 0 ? 0 : static_cast<std::size_t>(1 + 3 * (s.finger - 1) + (s.phalanx - 1));
}

class Interpreter {
 public:
  Interpreter(const Program& program, Simulator& simulator, HighLevelExpander* expander)
      : program_(program), sim_(simulator), expander_(expander) {}

  RunResult run() {
    sim_.setCommand("START", 0);
    if (const MotionResult start = sim_.checkStart(); !start.ok()) {
      RunMessage message;
      message.location.file = program_.file;
      message.command = "START";
      message.message = start.message;
      result_.error = std::move(message);
      return result_;
    }
    for (std::size_t index = 0; index < program_.statements.size(); ++index) {
      const Statement& statement = program_.statements[index];
      location_ = locationOf(statement);
      command_ = std::string(commandName(statement));
      sim_.setCommand(command_, location_.line);
      index_ = index;
      error_column_ = 0;
      std::optional<std::string> error = std::visit(*this, statement);
      if (error) {
        if (error_column_ > 0) location_.column = error_column_;
        RunMessage message;
        message.location = location_;
        message.command = command_;
        message.message = *error;
        result_.error = std::move(message);
        return result_;
      }
      ++result_.statements_run;
    }
    return result_;
  }

  std::optional<std::string> operator()(const LoadCommand& c) {
    positions_[toLower(c.name.value)] = &c;
    return std::nullopt;
  }

  std::optional<std::string> operator()(const FrameCommand& c) {
    const std::string key = toLower(c.name.value);
    Eigen::Isometry3d world_T_frame = Eigen::Isometry3d::Identity();
    if (std::holds_alternative<ReuseFrame>(c.definition)) {
      const auto it = frames_.find(key);
      if (it == frames_.end()) return "unknown frame '" + c.name.value + "'";
      world_T_frame = it->second;
    } else if (const auto* pose = std::get_if<CartesianPose>(&c.definition)) {
      world_T_frame = top() * pose->transform();
      frames_[key] = world_T_frame;
    } else {
      const auto& object = std::get<ObjectFrame>(c.definition);
      const modeling::Scene& scene = sim_.scene();
      std::optional<std::size_t> index;
      for (std::size_t i = 0; i < scene.objects.size(); ++i)
        if (equalsIgnoreCase(scene.objects[i].name, object.object.value)) index = i;
      if (!index) return "the scene has no object '" + object.object.value + "'";
      world_T_frame = sim_.objectPose(*index);  // where the object is now
      frames_[key] = world_T_frame;
    }
    stack_.push_back({c.name.value, world_T_frame});
    return std::nullopt;
  }

  std::optional<std::string> operator()(const UnframeCommand& c) {
    if (stack_.empty())
      return std::string("UNFRAME with an empty frame stack (frame stack underflow)");
    if (c.name && !equalsIgnoreCase(c.name->value, stack_.back().first))
      return "UNFRAME '" + c.name->value + "', but the frame on top of the stack is '" +
             stack_.back().first + "'";
    stack_.pop_back();
    return std::nullopt;
  }

  std::optional<std::string> operator()(const GoCommand& c) {
    modeling::PumaJoints q;
    if (auto error = jointsFor(c.target, q)) return error;
    return failure(sim_.moveJoints(q));
  }

  std::optional<std::string> operator()(const GosCommand& c) {
    Eigen::Isometry3d world_T_palm;
    if (auto error = poseFor(c.target, world_T_palm)) return error;
    return failure(sim_.moveStraight(world_T_palm));
  }

  std::optional<std::string> operator()(const GraspCommand& c) {
    modeling::HandConfiguration target;
    if (auto error = postureFor(c.posture.value, target)) return error;
    return grasp(graspRequestFor(c, target, sim_.options().default_force));
  }

  std::optional<std::string> operator()(const PinchCommand& c) {
    const modeling::HandModel& hand = sim_.robot().hand();
    if (hand.fingerCount() != 3) return std::string("PINCH needs a three-fingered hand");
    GraspRequest request;
    request.moving = {true, false, true};
    request.allowed.fill(false);
    request.allowed[maskIndex({1, 3})] = request.allowed[maskIndex({3, 3})] = true;
    request.max_force.fill(sim_.options().default_force);
    if (c.width) {
      // Preshape: F1 and F3 flexed at the first joint until their fingertips are `width` apart.
      GraspRequest preshape = request;
      preshape.expect_contact = false;
      preshape.target = sim_.hand();
      const double wanted = c.width->value.si() + 2.0 * hand.tipRadius();
      const auto gap = [&](double q1) {
        const modeling::FingerJoints q(0.0, q1, 0.0, 0.0);
        return (hand.tipCentre(0, q) - hand.tipCentre(2, q)).norm();
      };
      const double lo_limit = std::max(hand.finger(0).q_min[1], hand.finger(2).q_min[1]);
      const double hi_limit = std::min(hand.finger(0).q_max[1], hand.finger(2).q_max[1]);
      // The gap shrinks as the fingers flex until the tips pass the palm axis: search up to the
      // narrowest gap.
      double lo = lo_limit, hi = lo_limit;
      for (int i = 1; i <= 400; ++i) {
        const double q1 = lo_limit + (hi_limit - lo_limit) * i / 400.0;
        if (gap(q1) < gap(hi)) hi = q1;
      }
      if (wanted > gap(lo) || wanted < gap(hi))
        return "PINCH width " + fixed(c.width->value.edge()) +
               " mm is outside what the hand can preshape (" +
               fixed((gap(hi) - 2.0 * hand.tipRadius()) * 1e3) + " to " +
               fixed((gap(lo) - 2.0 * hand.tipRadius()) * 1e3) + " mm)";
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (gap(mid) > wanted ? lo : hi) = mid;
      }
      preshape.target.fingers[0] = preshape.target.fingers[2] =
          modeling::FingerJoints(0.0, lo, 0.0, 0.0);
      if (auto error = grasp(preshape)) return error;
    }
    request.target = sim_.hand();
    const modeling::HandConfiguration close = uniform(hand, postureTable().at("tripod"));
    request.target.fingers[0] = close.fingers[0];
    request.target.fingers[2] = close.fingers[2];
    return grasp(request);
  }

  std::optional<std::string> operator()(const SnapCommand&) {
    GraspRequest request;
    request.target = uniform(sim_.robot().hand(), postureTable().at("tripod"));
    request.allowed.fill(false);
    for (int f = 1; f <= 3; ++f) request.allowed[maskIndex({f, 3})] = true;
    request.max_force.fill(sim_.options().default_force);
    return grasp(request);
  }

  std::optional<std::string> operator()(const GripCommand& c) {
    GraspRequest request;
    request.target = uniform(sim_.robot().hand(), postureTable().at("wrap"));
    request.allowed.fill(true);
    request.max_force.fill(c.force ? c.force->value : sim_.options().default_force);
    return grasp(request);
  }

  std::optional<std::string> operator()(const OpenCommand&) {
    std::vector<std::string> warnings;
    const MotionResult opened = sim_.open(warnings);
    warn(warnings);
    return failure(opened);
  }

  std::optional<std::string> operator()(const GoinCommand& c) {
    if (!expander_) return highLevel();
    std::vector<ResolvedTarget> legs;
    for (const Target* target : goinTargets(c)) {
      ResolvedTarget leg;
      leg.column = target->column;
      if (auto error = resolve(*target, leg.joints, leg.world_T_palm, leg.described)) {
        error_column_ = target->column;
        return error;
      }
      if (target != &c.target) leg.described = "VIA " + leg.described;
      leg.described += frameClause();
      legs.push_back(std::move(leg));
    }
    return runExpansion(expander_->goin(c, legs, sim_));
  }

  std::optional<std::string> operator()(const GraspinCommand& c) {
    if (!expander_) return highLevel();
    return runExpansion(expander_->graspin(c, sim_));
  }

 private:
  static std::vector<const Target*> goinTargets(const GoinCommand& c) {
    std::vector<const Target*> targets;
    for (const Target& via : c.via) targets.push_back(&via);
    targets.push_back(&c.target);
    return targets;
  }

  // Runs the lines that replace the current high-level statement, at its location.
  std::optional<std::string> runExpansion(Expansion expansion) {
    if (expansion.error) {
      error_column_ = expansion.column;
      return expansion.error;
    }
    const std::size_t index = index_;
    for (const Statement& line : expansion.statements) {
      if (isHighLevel(line))
        return std::string("the expansion holds a high-level line: ") +
               std::string(commandName(line));
      const std::string outer = command_;
      command_ = std::string(commandName(line));
      sim_.setCommand(command_, location_.line);
      std::optional<std::string> error = std::visit(*this, line);
      command_ = outer;
      if (error) return std::string(commandName(line)) + " (expanded): " + *error;
    }
    result_.expansions[index] = std::move(expansion.statements);
    return std::nullopt;
  }

  std::optional<std::string> highLevel() const {
    return command_ +
           " is a high-level command: the planners expand it into GO, GOS and GRASP lines before a "
           "run";
  }

  std::optional<std::string> grasp(const GraspRequest& request) {
    std::vector<std::string> warnings;
    const MotionResult grasped = sim_.grasp(request, warnings);
    warn(warnings);
    return failure(grasped);
  }

  // A statement's error is what stopped its motion.
  static std::optional<std::string> failure(const MotionResult& motion) {
    if (motion.ok()) return std::nullopt;
    return motion.message;
  }

  void warn(const std::vector<std::string>& warnings) {
    for (const std::string& w : warnings) {
      RunMessage message;
      message.location = location_;
      message.command = command_;
      message.message = w;
      result_.warnings.push_back(std::move(message));
    }
  }

  Eigen::Isometry3d top() const {
    return stack_.empty() ? Eigen::Isometry3d::Identity() : stack_.back().second;
  }

  std::string frameClause() const {
    return stack_.empty() ? "" : " in frame '" + stack_.back().first + "'";
  }

  // The target as joints or as a palm pose in the world.
  std::optional<std::string> resolve(const Target& target,
                                     std::optional<modeling::PumaJoints>& joints,
                                     std::optional<Eigen::Isometry3d>& pose,
                                     std::string& described) const {
    described = "target";
    const TargetValue* value = &target.value;
    if (const auto* name = std::get_if<std::string>(&target.value)) {
      const auto it = positions_.find(toLower(*name));
      if (it == positions_.end()) return "unknown position '" + *name + "'";
      described = "target '" + *name + "'";
      const auto& held = it->second->value.value;
      if (const auto* j = std::get_if<JointPosition>(&held))
        joints = j->radians();
      else if (const auto* p = std::get_if<CartesianPose>(&held))
        pose = top() * p->transform();
      else
        return "'" + *name + "' is a hand posture, not an arm position";
      return std::nullopt;
    }
    if (const auto* j = std::get_if<JointPosition>(value)) {
      joints = j->radians();
    } else if (const auto* held = std::get_if<HeldObjectPose>(value)) {
      if (!sim_.heldObject()) return std::string("a HELD target, but the hand holds nothing");
      described = "HELD target";
      // world_T_palm = world_T_object · object_T_palm, the object staying where it sits in the
      // hand.
      pose = top() * held->pose.transform() * sim_.palmTHeld().inverse();
    } else {
      pose = top() * std::get<CartesianPose>(*value).transform();
    }
    return std::nullopt;
  }

  std::optional<std::string> jointsFor(const Target& target, modeling::PumaJoints& q) const {
    std::optional<modeling::PumaJoints> joints;
    std::optional<Eigen::Isometry3d> pose;
    std::string described;
    if (auto error = resolve(target, joints, pose, described)) return error;
    if (joints) {
      if (!sim_.robot().arm().chain().withinLimits(*joints, 1e-12))
        return described + " is outside the joint limits";
      q = *joints;
      return std::nullopt;
    }
    const modeling::Puma560& arm = sim_.robot().arm();
    const modeling::NearestIkResult ik = arm.nearestSolution(arm.flangePoseFor(*pose), sim_.arm());
    if (!ik.solution)
      return described + frameClause() + " is unreachable: palm at " +
             millimetres(pose->translation()) +
             " in the world (IK: " + std::string(modeling::describe(ik.status)) + ")";
    q = ik.solution->q;
    return std::nullopt;
  }

  std::optional<std::string> poseFor(const Target& target, Eigen::Isometry3d& world_T_palm) const {
    std::optional<modeling::PumaJoints> joints;
    std::optional<Eigen::Isometry3d> pose;
    std::string described;
    if (auto error = resolve(target, joints, pose, described)) return error;
    world_T_palm = joints ? sim_.robot().world_T_palm(*joints) : *pose;
    return std::nullopt;
  }

  std::optional<std::string> postureFor(const PostureValue& value,
                                        modeling::HandConfiguration& out) const {
    const modeling::HandModel& hand = sim_.robot().hand();
    const HandPosture* posture = std::get_if<HandPosture>(&value);
    std::string described = "posture";
    if (const auto* name = std::get_if<std::string>(&value)) {
      described = "posture '" + *name + "'";
      const auto it = positions_.find(toLower(*name));
      if (it != positions_.end()) {
        posture = std::get_if<HandPosture>(&it->second->value.value);
        if (!posture) return "'" + *name + "' is an arm position, not a hand posture";
      } else if (const auto named = namedHandPosture(*name, hand)) {
        out = *named;
        return std::nullopt;
      } else {
        return "unknown hand posture '" + *name + "'";
      }
    }
    if (hand.fingerCount() * 4 != static_cast<std::size_t>(kHandJoints))
      return "H gives " + std::to_string(kHandJoints) + " joints; the hand has " +
             std::to_string(hand.fingerCount() * 4);
    out.fingers.clear();
    for (std::size_t f = 0; f < hand.fingerCount(); ++f) {
      modeling::FingerJoints q;
      for (int k = 0; k < 4; ++k) q[k] = posture->q[4 * f + static_cast<std::size_t>(k)].value.si();
      const modeling::FingerDescription& d = hand.finger(f);
      for (std::size_t k = 0; k < 4; ++k)
        if (q[static_cast<int>(k)] < d.q_min[k] - 1e-12 ||
            q[static_cast<int>(k)] > d.q_max[k] + 1e-12)
          return described + " puts finger " + d.name + " joint " + std::to_string(k) + " at " +
                 fixed(q[static_cast<int>(k)] / kRad) + " deg, outside its limits [" +
                 fixed(d.q_min[k] / kRad) + ", " + fixed(d.q_max[k] / kRad) + "] deg";
      out.fingers.push_back(q);
    }
    return std::nullopt;
  }

  static std::string millimetres(const Eigen::Vector3d& p) {
    return "(" + fixed(p.x() * 1e3) + ", " + fixed(p.y() * 1e3) + ", " + fixed(p.z() * 1e3) +
           ") mm";
  }

  const Program& program_;
  Simulator& sim_;
  HighLevelExpander* expander_ = nullptr;
  std::size_t index_ = 0;
  int error_column_ = 0;  // where the error of the current statement is, when not at its keyword
  RunResult result_;
  SourceLocation location_;
  std::string command_;
  std::map<std::string, const LoadCommand*> positions_;
  std::map<std::string, Eigen::Isometry3d> frames_;
  std::vector<std::pair<std::string, Eigen::Isometry3d>> stack_;
};

}  // namespace

std::optional<modeling::HandConfiguration> namedHandPosture(const std::string& name,
                                                            const modeling::HandModel& hand) {
  const auto it = postureTable().find(toLower(name));
  if (it == postureTable().end()) return std::nullopt;
  modeling::HandConfiguration c = uniform(hand, it->second);
  for (std::size_t f = 0; f < hand.fingerCount(); ++f)
    for (std::size_t k = 0; k < 4; ++k)
      c.fingers[f][static_cast<int>(k)] = std::clamp(
          c.fingers[f][static_cast<int>(k)], hand.finger(f).q_min[k], hand.finger(f).q_max[k]);
  return c;
}

GraspRequest graspRequestFor(const GraspCommand& command, const modeling::HandConfiguration& target,
                             double default_force) {
  GraspRequest request;
  request.target = target;
  for (std::size_t f = 0; f < request.max_force.size(); ++f)
    request.max_force[f] = command.force.empty()
                               ? default_force
                               : command.force[std::min(f, command.force.size() - 1)].value;
  request.allowed.fill(command.touch.empty());
  for (const auto& segment : command.touch)
    if (const auto s = parseHandSegment(segment.value)) request.allowed[maskIndex(*s)] = true;
  request.expect_contact = !command.force.empty() || !command.touch.empty();
  return request;
}

std::string formatRunError(const RunMessage& e) {
  return e.location.file + ":" + std::to_string(e.location.line) + ":" +
         std::to_string(e.location.column) + ": " + e.command + ": " + e.message;
}

std::string formatRunWarning(const RunMessage& w) {
  return w.location.file + ":" + std::to_string(w.location.line) + ":" +
         std::to_string(w.location.column) + ": warning: " + w.command + ": " + w.message;
}

RunResult runProgram(const Program& program, Simulator& simulator, HighLevelExpander* expander) {
  return Interpreter(program, simulator, expander).run();
}

}  // namespace srps::control
