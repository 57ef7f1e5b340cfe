#pragma once

// The SRPS program model (paper §3, grammar in docs/srps-language.md): where text came from,
// what is wrong with it, the quantities it holds and one struct per command.

#include "modeling/geometry/roll_pitch_yaw.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace srps::control {

// Lines and columns count from 1; a column counts bytes, so a tab is one column.
struct SourceLocation {
  std::string file;
  int line = 1;
  int column = 1;
  bool operator==(const SourceLocation&) const = default;
};

enum class Severity { Error, Warning, Note };

// "error", "warning", "note".
inline std::string_view severityName(Severity severity) {
  switch (severity) {
    case Severity::Error:
      return "error";
    case Severity::Warning:
      return "warning";
    case Severity::Note:
      return "note";
  }
  return "error";
}

struct Diagnostic {
  Severity severity = Severity::Error;
  SourceLocation location;
  std::string message;
  bool operator==(const Diagnostic&) const = default;
};

// "pick.srps:12:5: error: GOS expects a target, got end of line", the form compilers use, so
// that editors jump to the place.
inline std::string formatDiagnostic(const Diagnostic& d) {
  return d.location.file + ":" + std::to_string(d.location.line) + ":" +
         std::to_string(d.location.column) + ": " + std::string(severityName(d.severity)) + ": " +
         d.message;
}

inline bool hasErrors(const std::vector<Diagnostic>& diagnostics) {
  for (const auto& d : diagnostics)
    if (d.severity == Severity::Error) return true;
  return false;
}

// Units: the SRPS text writes angles in degrees and lengths in millimetres; everything inside
// srps is SI. A Quantity keeps both the value as written (`edge`) and its SI conversion (`si`),
// converted once when it is made. Keeping the written value is what makes printing exact: the
// printer writes `edge` in its shortest round-trip form, the parser reads back the same double
// and converts it the same way, so parse(print(p)) == p bit for bit. Converting radians back to
// degrees for printing would not be: fl(fl(r / k) · k) differs from r for many r.
struct Degrees {
  static constexpr double kSiPerEdge = std::numbers::pi / 180.0;  // the project's degree
  static constexpr std::string_view kName = "deg";
  static double toSi(double degrees) { return degrees * kSiPerEdge; }
  static double toEdge(double radians) { return radians / kSiPerEdge; }
};

struct Millimetres {
  static constexpr std::string_view kName = "mm";
  // Division rather than multiplication by 0.001 (not a double): 250 mm becomes the double
  // nearest to 0.25 m, not one an ulp away.
  static double toSi(double millimetres) { return millimetres / 1000.0; }
  static double toEdge(double metres) { return metres * 1000.0; }
};

template <class Unit>
class Quantity {
 public:
  Quantity() = default;

  // Throws std::invalid_argument for a non-finite value: SRPS text cannot hold one.
  static Quantity fromEdge(double edge) {
    if (!std::isfinite(edge))
      throw std::invalid_argument("SRPS quantity: non-finite value in " + std::string(Unit::kName));
    Quantity q;
    q.edge_ = edge;
    q.si_ = Unit::toSi(edge);
    return q;
  }

  // For programs built by code (the GOIN/GRASPIN expansion): the written value is chosen among
  // the doubles next to si / k so that converting it gives `si` exactly when any does, the
  // shortest decimal among those; otherwise si() is the nearest value the text can express
  // (at most an ulp or two away).
  static Quantity fromSi(double si) {
    const double guess = Unit::toEdge(si);
    if (!std::isfinite(si) || !std::isfinite(guess))
      throw std::invalid_argument("SRPS quantity: SI value not expressible in " +
                                  std::string(Unit::kName));
    double best = guess;
    int best_length = 1000;
    double below = guess, above = guess;
    for (int step = 0; step <= 4; ++step) {
      for (double candidate : {below, above}) {
        if (!std::isfinite(candidate) || Unit::toSi(candidate) != si) continue;
        char buffer[32];
        const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, candidate);
        const int length = error == std::errc() ? static_cast<int>(end - buffer) : 999;
        if (length < best_length) {
          best = candidate;
          best_length = length;
        }
      }
      below = std::nextafter(below, -std::numeric_limits<double>::infinity());
      above = std::nextafter(above, std::numeric_limits<double>::infinity());
    }
    return fromEdge(best);
  }

  double edge() const { return edge_; }  // degrees or millimetres, as written
  double si() const { return si_; }      // radians or metres

  bool operator==(const Quantity&) const = default;

 private:
  double edge_ = 0.0;
  double si_ = 0.0;
};

using Angle = Quantity<Degrees>;
using Length = Quantity<Millimetres>;

// A piece of a statement and the column where it starts. Statements never span lines, so the
// line and file are the statement's. Equality ignores the column: two programs that say the
// same thing are equal wherever it was written, which is what parse(print(p)) == p means.
template <class T>
struct Arg {
  T value{};
  int column = 0;
  bool operator==(const Arg& other) const { return value == other.value; }
};

inline constexpr int kArmJoints = 6;
inline constexpr int kFingers = 3;
inline constexpr int kPhalanges = 3;        // per finger: 1 proximal, 2 middle, 3 distal
inline constexpr int kJointsPerFinger = 4;  // abduction, then one flexion per phalanx
inline constexpr int kHandJoints = kFingers * kJointsPerFinger;

// `J q1 .. q6`: arm joint values (DH joint variables, the controller's q), degrees.
struct JointPosition {
  std::array<Arg<Angle>, kArmJoints> q{};
  bool operator==(const JointPosition&) const = default;

  Eigen::Matrix<double, 6, 1> radians() const {
    Eigen::Matrix<double, 6, 1> out;
    for (int i = 0; i < kArmJoints; ++i) out[i] = q[static_cast<std::size_t>(i)].value.si();
    return out;
  }
  static JointPosition fromRadians(const Eigen::Matrix<double, 6, 1>& radians) {
    JointPosition p;
    for (int i = 0; i < kArmJoints; ++i)
      p.q[static_cast<std::size_t>(i)].value = Angle::fromSi(radians[i]);
    return p;
  }
};

// `P x y z roll pitch yaw`: a tool pose in the frame that is current where it is used, x y z in
// mm, R = Rz(yaw) Ry(pitch) Rx(roll) in degrees (the convention of `srps robot ik`).
struct CartesianPose {
  std::array<Arg<Length>, 3> position{};
  std::array<Arg<Angle>, 3> rpy{};  // roll, pitch, yaw
  bool operator==(const CartesianPose&) const = default;

  // frame_T_tool (or parent_T_frame for a FRAME line).
  Eigen::Isometry3d transform() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() =
        Eigen::Vector3d(position[0].value.si(), position[1].value.si(), position[2].value.si());
    t.linear() = modeling::rotationFromRpy(rpy[0].value.si(), rpy[1].value.si(), rpy[2].value.si());
    return t;
  }
};

// `H a1 .. a12`: hand joint values, degrees, finger by finger (F1, F2, F3), each as abduction
// then the flexions of phalanges 1, 2 and 3.
struct HandPosture {
  std::array<Arg<Angle>, kHandJoints> q{};
  bool operator==(const HandPosture&) const = default;
};

// Where a GO, GOS or GOIN goes: a LOADed position by name, or one written in place. The column
// is that of the name or of the J / P keyword.
// `HELD x y z roll pitch yaw`: where the object the hand holds should be, in the current frame;
// the palm goes wherever that puts it, the object staying where it sits in the hand. A program
// places an object without knowing which grasp the planner chose.
struct HeldObjectPose {
  CartesianPose pose;
  bool operator==(const HeldObjectPose&) const = default;
};

using TargetValue = std::variant<std::string, JointPosition, CartesianPose, HeldObjectPose>;
using Target = Arg<TargetValue>;

// What GRASP shapes the hand into: a named posture (the hand's or a LOADed H) or one in place.
using PostureValue = std::variant<std::string, HandPosture>;

// A hand segment that may touch the object: a phalanx Fi.j or the palm.
struct HandSegment {
  int finger = 0;   // 1..3, 0 for the palm
  int phalanx = 0;  // 1..3 (1 proximal, 3 distal), 0 for the palm
  bool operator==(const HandSegment&) const = default;
};

// "F1.3" (any case) or "PALM"; nullopt for anything that is not a segment of the hand.
inline std::optional<HandSegment> parseHandSegment(std::string_view text) {
  auto upper = [](char c) { return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c; };
  if (text.size() == 4 && upper(text[0]) == 'P' && upper(text[1]) == 'A' && upper(text[2]) == 'L' &&
      upper(text[3]) == 'M')
    return HandSegment{0, 0};
  if (text.size() != 4 || upper(text[0]) != 'F' || text[2] != '.') return std::nullopt;
  const int finger = text[1] - '0', phalanx = text[3] - '0';
  if (finger < 1 || finger > kFingers || phalanx < 1 || phalanx > kPhalanges) return std::nullopt;
  return HandSegment{finger, phalanx};
}

// ---- commands: one struct each; `location` is that of the command keyword ----

// LOAD name = J ... | P ... | H ...
struct LoadCommand {
  SourceLocation location;
  Arg<std::string> name;
  Arg<std::variant<JointPosition, CartesianPose, HandPosture>> value;  // column of J / P / H
  bool operator==(const LoadCommand& o) const { return name == o.name && value == o.value; }
};

// `FRAME name` with no definition pushes a frame defined earlier, as it was defined.
struct ReuseFrame {
  bool operator==(const ReuseFrame&) const = default;
};
// `FRAME name = OBJECT object`: the object's own frame, taken from the scene (absolute).
struct ObjectFrame {
  Arg<std::string> object;
  bool operator==(const ObjectFrame&) const = default;
};
// FRAME name [= OBJECT object | x y z roll pitch yaw]; numbers are relative to the current frame.
struct FrameCommand {
  SourceLocation location;
  Arg<std::string> name;
  std::variant<ReuseFrame, CartesianPose, ObjectFrame> definition;
  bool operator==(const FrameCommand& o) const {
    return name == o.name && definition == o.definition;
  }
};

// UNFRAME [name]; with a name, the frame popped must be that one.
struct UnframeCommand {
  SourceLocation location;
  std::optional<Arg<std::string>> name;
  bool operator==(const UnframeCommand& o) const { return name == o.name; }
};

// GO target: joint interpolation.
struct GoCommand {
  SourceLocation location;
  Target target;
  bool operator==(const GoCommand& o) const { return target == o.target; }
};

// GOS target: straight line of the tool in Cartesian space.
struct GosCommand {
  SourceLocation location;
  Target target;
  bool operator==(const GosCommand& o) const { return target == o.target; }
};

// GRASP posture [FORCE f | FORCE f1 f2 f3] [TOUCH segment ...]; no FORCE: the hand's default;
// no TOUCH: every segment may touch.
struct GraspCommand {
  SourceLocation location;
  Arg<PostureValue> posture;
  // N, the largest contact force allowed: one value for every finger, or one per finger (F1, F2,
  // F3, the paper's "maximum contact forces"); empty without FORCE.
  std::vector<Arg<double>> force;
  std::vector<Arg<std::string>> touch;  // as written; the checker judges them
  bool operator==(const GraspCommand& o) const {
    return posture == o.posture && force == o.force && touch == o.touch;
  }
};

// PINCH [width]: F1 against F3, fingertips only, preshaped to `width` before closing.
struct PinchCommand {
  SourceLocation location;
  std::optional<Arg<Length>> width;
  bool operator==(const PinchCommand& o) const { return width == o.width; }
};

// SNAP: the three fingertips close onto a point on the palm axis.
struct SnapCommand {
  SourceLocation location;
  bool operator==(const SnapCommand&) const { return true; }
};

// GRIP [force]: power grasp, every phalanx and the palm may touch.
struct GripCommand {
  SourceLocation location;
  std::optional<Arg<double>> force;  // N
  bool operator==(const GripCommand& o) const { return force == o.force; }
};

// OPEN: fingers straight and back to the palm edge.
struct OpenCommand {
  SourceLocation location;
  bool operator==(const OpenCommand&) const { return true; }
};

// GOIN target [VIA target ...]: a collision-free path planned through the VIA targets in order.
struct GoinCommand {
  SourceLocation location;
  Target target;
  std::vector<Target> via;
  bool operator==(const GoinCommand& o) const { return target == o.target && via == o.via; }
};

// GRASPIN object [MU mu] [FORCE f]: the grasp planner approaches and grasps a scene object.
struct GraspinCommand {
  SourceLocation location;
  Arg<std::string> object;
  std::optional<Arg<double>> mu;     // friction coefficient, overrides the object model's
  std::optional<Arg<double>> force;  // N, the largest contact force allowed
  bool operator==(const GraspinCommand& o) const {
    return object == o.object && mu == o.mu && force == o.force;
  }
};

using Statement =
    std::variant<LoadCommand, FrameCommand, UnframeCommand, GoCommand, GosCommand, GraspCommand,
                 PinchCommand, SnapCommand, GripCommand, OpenCommand, GoinCommand, GraspinCommand>;

// Equality is about what the program says: the file name and source positions do not count.
struct Program {
  std::string file;
  std::vector<Statement> statements;
  bool operator==(const Program& o) const { return statements == o.statements; }
};

inline const SourceLocation& locationOf(const Statement& statement) {
  return std::visit([](const auto& command) -> const SourceLocation& { return command.location; },
                    statement);
}

// The keyword that starts the statement, upper case: "LOAD", "GOS", ...
inline std::string_view commandName(const Statement& statement) {
  static constexpr std::string_view kNames[] = {"LOAD", "FRAME", "UNFRAME", "GO",
                                                "GOS",  "GRASP", "PINCH",   "SNAP",
                                                "GRIP", "OPEN",  "GOIN",    "GRASPIN"};
  static_assert(std::size(kNames) == std::variant_size_v<Statement>);
  return kNames[statement.index()];
}

// Low-level commands run as they are; GOIN and GRASPIN need the planners first.
inline bool isHighLevel(const Statement& statement) {
  return std::holds_alternative<GoinCommand>(statement) ||
         std::holds_alternative<GraspinCommand>(statement);
}

}  // namespace srps::control
