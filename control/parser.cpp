#include "control/parser.hpp"

#include "control/detail/lexer.hpp"

#include <algorithm>
#include <cstddef>
#include <optional>
#include <utility>

namespace srps::control {
namespace {

constexpr std::string_view kCommands[] = {"LOAD",  "FRAME", "UNFRAME", "GO",   "GOS",  "GRASP",
                                          "PINCH", "SNAP",  "GRIP",    "OPEN", "GOIN", "GRASPIN"};

constexpr std::string_view kJointsText = "6 joint angles in deg";
constexpr std::string_view kPoseText = "6 numbers (x y z in mm, roll pitch yaw in deg)";
constexpr std::string_view kHandText = "12 hand joint angles in deg";

// Thrown inside one line and caught at the line loop, which resumes at the next line: the
// error recovery the language's one-command-per-line shape makes simple and exact.
struct LineError {
  Diagnostic diagnostic;
};

class Parser {
 public:
  explicit Parser(std::vector<Token> tokens) : tokens_(std::move(tokens)) {}

  void run(ParseResult& result) {
    while (peek().kind != TokenKind::EndOfInput) {
      try {
        if (std::optional<Statement> statement = line())
          result.program.statements.push_back(std::move(*statement));
      } catch (const LineError& error) {
        result.diagnostics.push_back(error.diagnostic);
        skipLine();
      }
    }
  }

 private:
  const Token& peek() const { return tokens_[pos_]; }
  const Token& next() {
    const Token& t = tokens_[pos_];
    if (t.kind != TokenKind::EndOfInput) ++pos_;
    return t;
  }
  bool atEndOfLine() const {
    return peek().kind == TokenKind::EndOfLine || peek().kind == TokenKind::EndOfInput;
  }
  void skipLine() {
    while (!atEndOfLine()) ++pos_;
    next();
  }

  [[noreturn]] static void fail(const Token& at, std::string message) {
    // An invalid token is reported for what it is, whatever was expected there.
    if (at.kind == TokenKind::Invalid) message = at.message;
    throw LineError{{Severity::Error, at.location, std::move(message)}};
  }

  std::optional<Statement> line() {
    const Token& first = peek();
    if (first.kind == TokenKind::EndOfLine) {
      next();
      return std::nullopt;
    }
    if (first.kind != TokenKind::Word)
      fail(first, "expected a command, got " + describeToken(first));
    const std::string keyword = toUpper(first.text);
    const SourceLocation location = first.location;
    next();
    Statement statement = command(keyword, first, location);
    expectEndOfLine(keyword);
    return statement;
  }

  Statement command(const std::string& keyword, const Token& first,
                    const SourceLocation& location) {
    if (keyword == "LOAD") return load(location);
    if (keyword == "FRAME") return frame(location);
    if (keyword == "UNFRAME") return unframe(location);
    if (keyword == "GO") return GoCommand{location, target("GO")};
    if (keyword == "GOS") return GosCommand{location, target("GOS")};
    if (keyword == "GRASP") return grasp(location);
    if (keyword == "PINCH") {
      PinchCommand c{location, std::nullopt};
      if (peek().kind == TokenKind::Number) {
        const Token& t = next();
        c.width = Arg<Length>{Length::fromEdge(t.number), t.location.column};
      }
      return c;
    }
    if (keyword == "SNAP") return SnapCommand{location};
    if (keyword == "GRIP") {
      GripCommand c{location, std::nullopt};
      if (peek().kind == TokenKind::Number) {
        const Token& t = next();
        c.force = Arg<double>{t.number, t.location.column};
      }
      return c;
    }
    if (keyword == "OPEN") return OpenCommand{location};
    if (keyword == "GOIN") return goin(location);
    if (keyword == "GRASPIN") return graspin(location);
    std::string message = "unknown command '" + first.text + "'";
    if (const auto hint = closestCommand(first.text)) message += " (did you mean " + *hint + "?)";
    fail(first, message);
  }

  static std::optional<std::string> closestCommand(std::string_view word) {
    std::optional<std::string> best;
    int best_distance = 3;  // beyond two edits a guess is noise
    for (std::string_view command : kCommands) {
      const int d = editDistance(word, command);
      if (d < best_distance && d < static_cast<int>(command.size())) {
        best_distance = d;
        best = std::string(command);
      }
    }
    return best;
  }

  void expectEndOfLine(const std::string& keyword) {
    if (atEndOfLine()) {
      next();
      return;
    }
    fail(peek(), "unexpected " + describeToken(peek()) + " after the " + keyword + " command");
  }

  // `who` expects `what`: "LOAD expects a position name, got end of line".
  Arg<std::string> name(const std::string& who, const std::string& what) {
    const Token& t = peek();
    if (t.kind != TokenKind::Word) fail(t, who + " expects " + what + ", got " + describeToken(t));
    if (isReservedWord(t.text)) fail(t, "'" + t.text + "' is a keyword and cannot be " + what);
    if (!isValidName(t.text))
      fail(t, "'" + t.text +
                  "' is not a valid name (letters, digits and '_', not starting with a "
                  "digit)");
    next();
    return {t.text, t.location.column};
  }

  // Exactly `count` numbers, the values as written with their columns.
  std::vector<Arg<double>> numbers(std::size_t count, const std::string& who,
                                   std::string_view what) {
    std::vector<Arg<double>> values;
    while (values.size() < count) {
      const Token& t = peek();
      if (t.kind != TokenKind::Number) {
        // "got end of line", "got 'x'", "got 5", "got 5 before 'FORCE'".
        std::string got = describeToken(t);
        if (!values.empty())
          got = std::to_string(values.size()) + (atEndOfLine() ? "" : " before " + got);
        fail(t, who + " expects " + std::string(what) + ", got " + got);
      }
      values.push_back({t.number, t.location.column});
      next();
    }
    if (peek().kind == TokenKind::Number) {
      const Token& extra = peek();
      std::size_t total = values.size();
      for (std::size_t i = pos_; tokens_[i].kind == TokenKind::Number; ++i) ++total;
      fail(extra, who + " expects " + std::string(what) + ", got " + std::to_string(total));
    }
    return values;
  }

  JointPosition joints(const std::string& who) {
    JointPosition p;
    const auto values = numbers(kArmJoints, who, kJointsText);
    for (std::size_t i = 0; i < values.size(); ++i)
      p.q[i] = {Angle::fromEdge(values[i].value), values[i].column};
    return p;
  }

  CartesianPose pose(const std::string& who) {
    CartesianPose p;
    const auto values = numbers(6, who, kPoseText);
    for (std::size_t i = 0; i < 3; ++i) {
      p.position[i] = {Length::fromEdge(values[i].value), values[i].column};
      p.rpy[i] = {Angle::fromEdge(values[i + 3].value), values[i + 3].column};
    }
    return p;
  }

  HandPosture hand(const std::string& who) {
    HandPosture p;
    const auto values = numbers(kHandJoints, who, kHandText);
    for (std::size_t i = 0; i < values.size(); ++i)
      p.q[i] = {Angle::fromEdge(values[i].value), values[i].column};
    return p;
  }

  Arg<double> number(const std::string& who, std::string_view what) {
    const Token& t = peek();
    if (t.kind != TokenKind::Number)
      fail(t, who + " expects " + std::string(what) + ", got " + describeToken(t));
    next();
    return {t.number, t.location.column};
  }

  // A GO/GOS/GOIN/VIA target: a position name, J q1..q6 or P x y z roll pitch yaw.
  Target target(const std::string& who) {
    const Token& t = peek();
    const int column = t.location.column;
    if (isKeyword(t, "J")) {
      next();
      return {joints("J"), column};
    }
    if (isKeyword(t, "P")) {
      next();
      return {pose("P"), column};
    }
    if (isKeyword(t, "HELD")) {
      next();
      return {HeldObjectPose{pose("HELD")}, column};
    }
    if (isKeyword(t, "H")) fail(t, who + " expects an arm position, not a hand posture (H)");
    if (t.kind == TokenKind::Word && !isReservedWord(t.text))
      return {name(who, "a position name").value, column};
    std::string message = who + " expects a target, got " + describeToken(t);
    if (t.kind == TokenKind::Number) message += " (joint angles start with J, poses with P)";
    fail(t, message);
  }

  LoadCommand load(const SourceLocation& location) {
    LoadCommand c;
    c.location = location;
    c.name = name("LOAD", "a position name");
    const Token& equals = peek();
    if (equals.kind != TokenKind::Equals)
      fail(equals, "LOAD " + c.name.value + " expects '=', got " + describeToken(equals));
    next();
    const Token& kind = peek();
    c.value.column = kind.location.column;
    if (isKeyword(kind, "J")) {
      next();
      c.value.value = joints("J");
    } else if (isKeyword(kind, "P")) {
      next();
      c.value.value = pose("P");
    } else if (isKeyword(kind, "H")) {
      next();
      c.value.value = hand("H");
    } else {
      std::string message =
          "LOAD expects J (joint angles), P (pose) or H (hand posture) after '=', "
          "got " +
          describeToken(kind);
      fail(kind, message);
    }
    return c;
  }

  FrameCommand frame(const SourceLocation& location) {
    FrameCommand c;
    c.location = location;
    c.name = name("FRAME", "a frame name");
    if (atEndOfLine()) {
      c.definition = ReuseFrame{};
      return c;
    }
    const Token& equals = peek();
    if (equals.kind != TokenKind::Equals)
      fail(equals,
           "FRAME " + c.name.value + " expects '=' or end of line, got " + describeToken(equals));
    next();
    const Token& t = peek();
    if (isKeyword(t, "OBJECT")) {
      next();
      c.definition = ObjectFrame{name("OBJECT", "an object name")};
    } else if (isKeyword(t, "P")) {
      next();  // FRAME f = P x y z r p y, the same as without the P
      c.definition = pose("P");
    } else if (t.kind == TokenKind::Number) {
      c.definition = pose("FRAME");
    } else {
      fail(t,
           "FRAME expects OBJECT name or x y z roll pitch yaw after '=', got " + describeToken(t));
    }
    return c;
  }

  UnframeCommand unframe(const SourceLocation& location) {
    UnframeCommand c;
    c.location = location;
    if (peek().kind == TokenKind::Word) c.name = name("UNFRAME", "a frame name");
    return c;
  }

  GraspCommand grasp(const SourceLocation& location) {
    GraspCommand c;
    c.location = location;
    const Token& p = peek();
    c.posture.column = p.location.column;
    if (isKeyword(p, "H")) {
      next();
      c.posture.value = hand("H");
    } else if (p.kind == TokenKind::Word && !isReservedWord(p.text)) {
      c.posture.value = name("GRASP", "a posture name").value;
    } else {
      fail(p, "GRASP expects a hand posture (a name or H a1 .. a12), got " + describeToken(p));
    }
    bool touch_seen = false;
    while (!atEndOfLine()) {
      const Token& option = peek();
      if (isKeyword(option, "FORCE")) {
        if (!c.force.empty()) fail(option, "GRASP: FORCE given twice");
        next();
        c.force.push_back(number("FORCE", "a force in N"));
        while (peek().kind == TokenKind::Number) c.force.push_back(number("FORCE", "a force in N"));
        if (c.force.size() != 1 && c.force.size() != static_cast<std::size_t>(kFingers))
          fail(peek(), "FORCE expects one force in N, or one per finger (" +
                           std::to_string(kFingers) + "), got " + std::to_string(c.force.size()));
      } else if (isKeyword(option, "TOUCH")) {
        if (touch_seen) fail(option, "GRASP: TOUCH given twice");
        touch_seen = true;
        next();
        while (peek().kind == TokenKind::Word && !isKeyword(peek(), "FORCE") &&
               !isKeyword(peek(), "TOUCH")) {
          c.touch.push_back({peek().text, peek().location.column});
          next();
        }
        if (c.touch.empty() || peek().kind == TokenKind::Number ||
            peek().kind == TokenKind::Equals || peek().kind == TokenKind::Invalid)
          fail(peek(),
               "TOUCH expects hand segments (F1.1 .. F3.3, PALM), got " + describeToken(peek()));
      } else {
        fail(option, "GRASP expects FORCE or TOUCH, got " + describeToken(option));
      }
    }
    return c;
  }

  GoinCommand goin(const SourceLocation& location) {
    GoinCommand c;
    c.location = location;
    c.target = target("GOIN");
    if (atEndOfLine()) return c;
    const Token& via = peek();
    if (!isKeyword(via, "VIA"))
      fail(via, "GOIN expects VIA or end of line after the target, got " + describeToken(via));
    next();
    do {
      c.via.push_back(target("VIA"));
    } while (!atEndOfLine());
    return c;
  }

  GraspinCommand graspin(const SourceLocation& location) {
    GraspinCommand c;
    c.location = location;
    c.object = name("GRASPIN", "an object name");
    while (!atEndOfLine()) {
      const Token& option = peek();
      if (isKeyword(option, "MU")) {
        if (c.mu) fail(option, "GRASPIN: MU given twice");
        next();
        c.mu = number("MU", "a friction coefficient");
      } else if (isKeyword(option, "FORCE")) {
        if (c.force) fail(option, "GRASPIN: FORCE given twice");
        next();
        c.force = number("FORCE", "a force in N");
      } else {
        fail(option, "GRASPIN expects MU or FORCE, got " + describeToken(option));
      }
    }
    return c;
  }

  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
};

}  // namespace

const std::vector<std::string_view>& reservedWords() {
  static const std::vector<std::string_view> words = [] {
    std::vector<std::string_view> w(std::begin(kCommands), std::end(kCommands));
    for (std::string_view extra : {"J", "P", "H", "HELD", "OBJECT", "FORCE", "TOUCH", "VIA", "MU"})
      w.push_back(extra);
    return w;
  }();
  return words;
}

bool isReservedWord(std::string_view word) {
  const auto& words = reservedWords();
  return std::any_of(words.begin(), words.end(),
                     [&](std::string_view w) { return equalsIgnoreCase(w, word); });
}

bool isValidName(std::string_view name) {
  if (name.empty() || isReservedWord(name)) return false;
  auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!letter(name[0])) return false;
  return std::all_of(name.begin(), name.end(),
                     [&](char c) { return letter(c) || (c >= '0' && c <= '9'); });
}

ParseResult parseProgram(std::string_view text, std::string file_name) {
  ParseResult result;
  std::vector<Token> tokens = tokenize(text, file_name);
  result.program.file = std::move(file_name);
  Parser(std::move(tokens)).run(result);
  return result;
}

}  // namespace srps::control
