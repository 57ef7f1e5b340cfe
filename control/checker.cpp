#include "control/checker.hpp"

#include "control/detail/lexer.hpp"
#include "control/detail/printer.hpp"

#include <cstdio>
#include <exception>
#include <map>
#include <set>
#include <utility>

namespace srps::control {
namespace {

// Joint values this close (rad) outside a limit are rounding, not a request to pass it: a
// chain loaded from YAML converts its limits in its own way.
constexpr double kLimitTolerance = 1e-12;

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

std::string degrees(double radians) {
  // 10 significant digits: the limits were converted from whole degrees and read back as such.
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", radians / Degrees::kSiPerEdge);
  return buffer;
}

std::string millimetres(const Eigen::Vector3d& metres) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.1f, %.1f, %.1f) mm", metres.x() * 1e3, metres.y() * 1e3,
                metres.z() * 1e3);
  return buffer;
}

std::string quoted(const std::string& name) { return "'" + name + "'"; }

// A name with what it holds, from the LOAD that defined it.
struct Position {
  const LoadCommand* load = nullptr;
  bool isHand() const { return std::holds_alternative<HandPosture>(load->value.value); }
};

struct FrameDefinition {
  int line = 0;
  std::optional<Eigen::Isometry3d> world_T_frame;  // nullopt: follows an object not resolved
};

struct StackEntry {
  std::string name;
  SourceLocation location;  // of its FRAME
  std::optional<Eigen::Isometry3d> world_T_frame;
};

// Where a move ends, as far as the checker can tell.
struct Goal {
  std::optional<modeling::PumaJoints> joints;
  std::optional<Eigen::Isometry3d> world_T_tool;
};

class Checker {
 public:
  Checker(const Program& program, const CheckContext& context)
      : program_(program), context_(context), current_(context.start) {
    for (const auto& posture : context.postures) hand_postures_.insert(toLower(posture));
    // Where every name is first defined, so that an early use can say "before its LOAD".
    for (const Statement& s : program.statements) {
      if (const auto* load = std::get_if<LoadCommand>(&s))
        first_load_.emplace(toLower(load->name.value), load->location.line);
      if (const auto* frame = std::get_if<FrameCommand>(&s))
        if (!std::holds_alternative<ReuseFrame>(frame->definition))
          first_frame_.emplace(toLower(frame->name.value), frame->location.line);
    }
  }

  std::vector<Diagnostic> run() {
    for (const Statement& statement : program_.statements) {
      location_ = &locationOf(statement);
      std::visit(*this, statement);
    }
    for (const StackEntry& entry : stack_)
      add(Severity::Warning, entry.location,
          "frame " + quoted(entry.name) + " is still on the frame stack at the end of the program");
    return std::move(diagnostics_);
  }

  void operator()(const LoadCommand& c) {
    if (const auto* joints = std::get_if<JointPosition>(&c.value.value)) checkLimits(*joints);
    if (const auto* posture = std::get_if<HandPosture>(&c.value.value)) checkHandLimits(*posture);
    const std::string key = toLower(c.name.value);
    if (const auto it = positions_.find(key); it != positions_.end())
      add(Severity::Warning, c.name.column,
          "position " + quoted(c.name.value) + " is LOADed again (first at line " +
              std::to_string(it->second.load->location.line) + "); the new value replaces it");
    else if (std::holds_alternative<HandPosture>(c.value.value) && hand_postures_.count(key))
      add(Severity::Warning, c.name.column,
          "LOAD " + quoted(c.name.value) + " hides the hand posture of the same name");
    positions_[key] = Position{&c};
  }

  void operator()(const FrameCommand& c) {
    const std::string key = toLower(c.name.value);
    std::optional<Eigen::Isometry3d> world_T_frame;
    std::visit(
        Overloaded{
            [&](const ReuseFrame&) {
              const auto it = frames_.find(key);
              if (it == frames_.end()) {
                unknownName(c.name, "frame", first_frame_, "FRAME definition", frameNames());
                return;
              }
              world_T_frame = it->second.world_T_frame;
            },
            [&](const CartesianPose& pose) {
              if (const auto top = topFrame()) world_T_frame = *top * pose.transform();
            },
            [&](const ObjectFrame& object) {
              if (!context_.objects) {
                add(Severity::Note, object.object.column,
                    "frame " + quoted(c.name.value) + " follows object " +
                        quoted(object.object.value) +
                        ", which cannot be resolved without a scene: Cartesian targets in this "
                        "frame are not checked for reachability");
                return;
              }
              if (const SceneObject* found = findObject(object.object))
                world_T_frame = found->world_T_object;
            }},
        c.definition);
    if (!std::holds_alternative<ReuseFrame>(c.definition)) {
      if (const auto it = frames_.find(key); it != frames_.end())
        add(Severity::Warning, c.name.column,
            "frame " + quoted(c.name.value) + " is defined again (first at line " +
                std::to_string(it->second.line) + "); the new definition replaces it");
      frames_[key] = FrameDefinition{c.location.line, world_T_frame};
    }
    // Pushed even when it could not be resolved, so that its UNFRAME does not underflow.
    stack_.push_back({c.name.value, c.location, world_T_frame});
  }

  void operator()(const UnframeCommand& c) {
    if (stack_.empty()) {
      add(Severity::Error, location_->column,
          "UNFRAME with an empty frame stack (frame stack underflow)");
      return;
    }
    if (c.name && !equalsIgnoreCase(c.name->value, stack_.back().name))
      add(Severity::Error, c.name->column,
          "UNFRAME " + quoted(c.name->value) + ", but the frame on top of the stack is " +
              quoted(stack_.back().name) + " (FRAME at line " +
              std::to_string(stack_.back().location.line) + ")");
    stack_.pop_back();
  }

  void operator()(const GoCommand& c) { current_ = reach(c.target, "GO").joints; }

  void operator()(const GosCommand& c) {
    const std::optional<modeling::PumaJoints> start = current_;
    const Goal goal = reach(c.target, "GOS");
    if (start && goal.world_T_tool && goal.joints)
      checkStraightLine(*start, *goal.world_T_tool, c.target);
    current_ = goal.joints;
  }

  void operator()(const GoinCommand& c) {
    // The path passes each VIA in order, so each is solved near the one before.
    for (const Target& via : c.via) current_ = reach(via, "VIA").joints;
    current_ = reach(c.target, "GOIN").joints;
  }

  void operator()(const GraspCommand& c) {
    if (const auto* posture = std::get_if<HandPosture>(&c.posture.value)) checkHandLimits(*posture);
    if (const auto* name = std::get_if<std::string>(&c.posture.value)) {
      const std::string key = toLower(*name);
      if (const auto it = positions_.find(key); it != positions_.end()) {
        if (!it->second.isHand())
          add(Severity::Error, c.posture.column,
              quoted(*name) + " is an arm position (LOAD at line " +
                  std::to_string(it->second.load->location.line) + "); GRASP needs a hand posture");
      } else if (!hand_postures_.count(key)) {
        std::vector<std::string> known(context_.postures.begin(), context_.postures.end());
        for (const auto& [k, p] : positions_)
          if (p.isHand()) known.push_back(p.load->name.value);
        unknownName({*name, c.posture.column}, "hand posture", first_load_, "LOAD", known);
      }
    }
    for (const auto& f : c.force) checkPositive(f, "GRASP force", "N");
    std::set<std::pair<int, int>> seen;
    for (const auto& segment : c.touch) {
      const std::optional<HandSegment> s = parseHandSegment(segment.value);
      if (!s) {
        add(Severity::Error, segment.column,
            "TOUCH names " + quoted(segment.value) +
                ", which is not a segment of the hand (F1.1 .. F3.3: finger, then phalanx 1 "
                "proximal to 3 distal; or PALM)");
        continue;
      }
      if (!seen.insert({s->finger, s->phalanx}).second)
        add(Severity::Warning, segment.column, "TOUCH lists " + quoted(segment.value) + " twice");
    }
  }

  void operator()(const PinchCommand& c) {
    if (c.width && !(c.width->value.si() > 0.0))
      add(Severity::Error, c.width->column,
          "PINCH width must be positive, got " + formatNumber(c.width->value.edge()) + " mm");
  }

  void operator()(const SnapCommand&) {}

  void operator()(const GripCommand& c) {
    if (c.force) checkPositive(*c.force, "GRIP force", "N");
  }

  void operator()(const OpenCommand&) {}

  void operator()(const GraspinCommand& c) {
    if (!context_.objects)
      add(Severity::Note, c.object.column,
          "object " + quoted(c.object.value) + " is not checked: no scene was given");
    else
      findObject(c.object);
    if (c.mu) {
      if (c.mu->value < 0.0)
        add(Severity::Error, c.mu->column,
            "MU must not be negative, got " + formatNumber(c.mu->value));
      else if (c.mu->value == 0.0)
        add(Severity::Warning, c.mu->column,
            "MU 0 is frictionless: three fingertips cannot hold an object by force closure "
            "without friction");
    }
    if (c.force) checkPositive(*c.force, "GRASPIN force", "N");
    current_.reset();  // the grasp planner chooses the approach, and so where the arm ends
  }

 private:
  void add(Severity severity, const SourceLocation& location, std::string message) {
    diagnostics_.push_back({severity, location, std::move(message)});
  }
  void add(Severity severity, int column, std::string message) {
    add(severity, {location_->file, location_->line, column}, std::move(message));
  }

  void checkPositive(const Arg<double>& value, const std::string& what, const char* unit) {
    if (!(value.value > 0.0))
      add(Severity::Error, value.column,
          what + " must be positive, got " + formatNumber(value.value) + " " + unit);
  }

  void checkLimits(const JointPosition& joints) {
    const modeling::DhChain& chain = context_.robot.chain();
    for (std::size_t i = 0; i < joints.q.size() && i < chain.dof(); ++i) {
      const Arg<Angle>& q = joints.q[i];
      const modeling::DhJoint& joint = chain.joint(i);
      const std::string which = "joint " + std::to_string(i + 1) + " (" + joint.name + ") is " +
                                formatNumber(q.value.edge()) + " deg, ";
      if (q.value.si() < joint.q_min - kLimitTolerance)
        add(Severity::Error, q.column,
            which + "below its lower limit " + degrees(joint.q_min) + " deg");
      else if (q.value.si() > joint.q_max + kLimitTolerance)
        add(Severity::Error, q.column,
            which + "above its upper limit " + degrees(joint.q_max) + " deg");
    }
  }

  void checkHandLimits(const HandPosture& posture) {
    if (!context_.hand) return;
    const char* joint_names[4] = {"abduction", "flexion 1", "flexion 2", "flexion 3"};
    for (std::size_t i = 0; i < posture.q.size(); ++i) {
      const std::size_t finger = i / 4, k = i % 4;
      if (finger >= context_.hand->fingerCount()) break;
      const modeling::FingerDescription& f = context_.hand->finger(finger);
      const Arg<Angle>& q = posture.q[i];
      const std::string which = "hand joint " + std::to_string(i + 1) + " (" + f.name + " " +
                                joint_names[k] + ") is " + formatNumber(q.value.edge()) + " deg, ";
      if (q.value.si() < f.q_min[k] - kLimitTolerance)
        add(Severity::Error, q.column,
            which + "below its lower limit " + degrees(f.q_min[k]) + " deg");
      else if (q.value.si() > f.q_max[k] + kLimitTolerance)
        add(Severity::Error, q.column,
            which + "above its upper limit " + degrees(f.q_max[k]) + " deg");
    }
  }

  // "unknown position 'x'", or "position 'x' is used before its LOAD at line 9", with a hint.
  void unknownName(const Arg<std::string>& name, const std::string& kind,
                   const std::map<std::string, int>& first_definitions,
                   const std::string& definition, const std::vector<std::string>& known) {
    const auto later = first_definitions.find(toLower(name.value));
    if (later != first_definitions.end() && later->second >= location_->line) {
      add(Severity::Error, name.column,
          kind + " " + quoted(name.value) + " is used before its " + definition + " at line " +
              std::to_string(later->second));
      return;
    }
    std::string message = "unknown " + kind + " " + quoted(name.value);
    std::string best;
    int best_distance = 3;
    for (const auto& candidate : known) {
      const int d = editDistance(name.value, candidate);
      if (d < best_distance) {
        best_distance = d;
        best = candidate;
      }
    }
    if (!best.empty()) message += " (did you mean " + quoted(best) + "?)";
    add(Severity::Error, name.column, message);
  }

  std::vector<std::string> frameNames() const {
    std::vector<std::string> names;
    for (const auto& [key, definition] : frames_) names.push_back(key);
    return names;
  }

  const SceneObject* findObject(const Arg<std::string>& name) {
    std::vector<std::string> known;
    for (const SceneObject& object : *context_.objects) {
      if (equalsIgnoreCase(object.name, name.value)) return &object;
      known.push_back(object.name);
    }
    unknownName(name, "object", {}, "", known);
    return nullptr;
  }

  // The current frame in the world: identity for an empty stack, nullopt when unresolved.
  std::optional<Eigen::Isometry3d> topFrame() const {
    if (stack_.empty()) return Eigen::Isometry3d::Identity();
    return stack_.back().world_T_frame;
  }

  std::string frameClause() const {
    return stack_.empty() ? std::string() : " in frame " + quoted(stack_.back().name);
  }

  // The end of a move to `target`, with every error about it reported.
  Goal reach(const Target& target, const std::string& who) {
    Goal goal;
    std::string described = who + " target";
    const CartesianPose* pose = nullptr;
    if (const auto* name = std::get_if<std::string>(&target.value)) {
      const auto it = positions_.find(toLower(*name));
      if (it == positions_.end()) {
        std::vector<std::string> known;
        for (const auto& [key, p] : positions_)
          if (!p.isHand()) known.push_back(p.load->name.value);
        unknownName({*name, target.column}, "position", first_load_, "LOAD", known);
        return goal;
      }
      const LoadCommand& load = *it->second.load;
      if (it->second.isHand()) {
        add(Severity::Error, target.column,
            quoted(*name) + " is a hand posture (LOAD at line " +
                std::to_string(load.location.line) + "); " + who + " needs an arm position");
        return goal;
      }
      described += " " + quoted(*name);
      if (const auto* joints = std::get_if<JointPosition>(&load.value.value)) {
        // Limits were checked at the LOAD; joint positions ignore the frame stack.
        return jointGoal(*joints);
      }
      pose = &std::get<CartesianPose>(load.value.value);
    } else if (const auto* joints = std::get_if<JointPosition>(&target.value)) {
      const std::size_t before = diagnostics_.size();
      checkLimits(*joints);
      if (diagnostics_.size() != before) return goal;
      return jointGoal(*joints);
    } else if (std::holds_alternative<HeldObjectPose>(target.value)) {
      add(Severity::Note, target.column,
          who +
              " target HELD is not checked for reachability: where the hand holds the object is "
              "known when the "
              "program runs");
      return goal;
    } else {
      pose = &std::get<CartesianPose>(target.value);
    }

    const std::optional<Eigen::Isometry3d> world_T_frame = topFrame();
    if (!world_T_frame) return goal;  // follows an unresolved object; noted at its FRAME
    const Eigen::Isometry3d world_T_tool = *world_T_frame * pose->transform();
    const auto solved = solve(world_T_tool, current_.value_or(modeling::PumaJoints::Zero()));
    if (!solved.first) {
      add(Severity::Error, target.column,
          described + frameClause() + " is unreachable: tool at " +
              millimetres(world_T_tool.translation()) + " in the world (IK: " + solved.second +
              ")");
      return goal;
    }
    goal.joints = solved.first;
    goal.world_T_tool = world_T_tool;
    return goal;
  }

  Goal jointGoal(const JointPosition& joints) {
    Goal goal;
    goal.joints = joints.radians();
    try {
      goal.world_T_tool = context_.robot.chain().world_T_tool(*goal.joints);
    } catch (const std::exception&) {
      goal.world_T_tool.reset();  // not finite: nothing more can be said about it
    }
    return goal;
  }

  // The within-limits IK solution nearest `reference`, or why there is none.
  std::pair<std::optional<modeling::PumaJoints>, std::string> solve(
      const Eigen::Isometry3d& world_T_tool, const modeling::PumaJoints& reference) const {
    try {
      const modeling::Puma560& robot = context_.robot;
      const Eigen::Isometry3d base_T_flange = robot.flangePoseFor(world_T_tool);
      const modeling::NearestIkResult nearest = robot.nearestSolution(base_T_flange, reference);
      if (nearest.solution) return {nearest.solution->q, ""};
      std::string why(modeling::describe(nearest.status));
      if (nearest.status != modeling::IkStatus::OutsideJointLimits) {
        const modeling::IkResult all = robot.inverseKinematics(base_T_flange);
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, ", %.1f mm outside the workspace",
                      all.workspace_violation * 1e3);
        why += buffer;
      }
      return {std::nullopt, why};
    } catch (const std::exception& e) {
      // A pose so far out that it is not finite any more.
      return {std::nullopt, e.what()};
    }
  }

  // A straight line of the tool from where the arm is to the goal: every sample must be
  // reachable within the joint limits, each solved near the previous one as the motion would.
  void checkStraightLine(const modeling::PumaJoints& start, const Eigen::Isometry3d& world_T_end,
                         const Target& target) {
    Eigen::Isometry3d world_T_start;
    try {
      world_T_start = context_.robot.chain().world_T_tool(start);
    } catch (const std::exception&) {
      return;
    }
    const Eigen::Quaterniond q_start(world_T_start.linear()), q_end(world_T_end.linear());
    modeling::PumaJoints reference = start;
    const int samples = std::max(context_.straight_line_samples, 0);
    for (int i = 1; i <= samples; ++i) {
      const double s = static_cast<double>(i) / (samples + 1);
      Eigen::Isometry3d world_T_tool = Eigen::Isometry3d::Identity();
      world_T_tool.translation() =
          (1.0 - s) * world_T_start.translation() + s * world_T_end.translation();
      world_T_tool.linear() = q_start.slerp(s, q_end).normalized().toRotationMatrix();
      const auto solved = solve(world_T_tool, reference);
      if (!solved.first) {
        char percent[16];
        std::snprintf(percent, sizeof percent, "%.0f%%", 100.0 * s);
        add(Severity::Error, target.column,
            "GOS path leaves the reachable workspace " + std::string(percent) +
                " of the way to its target, at " + millimetres(world_T_tool.translation()) +
                " in the world (IK: " + solved.second + ")");
        return;
      }
      reference = *solved.first;
    }
  }

  const Program& program_;
  const CheckContext& context_;
  const SourceLocation* location_ = nullptr;
  std::vector<Diagnostic> diagnostics_;

  std::set<std::string> hand_postures_;        // lower case
  std::map<std::string, int> first_load_;      // lower-case name → line
  std::map<std::string, int> first_frame_;     // lower-case name → line
  std::map<std::string, Position> positions_;  // lower-case name → its latest LOAD
  std::map<std::string, FrameDefinition> frames_;
  std::vector<StackEntry> stack_;
  std::optional<modeling::PumaJoints> current_;  // where the arm is, when known
};

}  // namespace

std::vector<std::string> defaultHandPostures() { return {"tripod", "wrap", "sphere", "hook"}; }

std::vector<Diagnostic> checkProgram(const Program& program, const CheckContext& context) {
  return Checker(program, context).run();
}

}  // namespace srps::control
