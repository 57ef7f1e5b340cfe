// The SRPS parser: every command to its AST with SI values, case and comments, every syntax
// error at its exact file:line:col, all errors of a program in one pass, and no input that
// makes it throw or crash.
#include "control/parser.hpp"
#include "tests/support/degrees.hpp"
#include "tests/support/test_data.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <random>
#include <set>
#include <sstream>
#include <string>

namespace srps::control {
namespace {

using srps::test::kDeg;
using ::testing::HasSubstr;

// The single statement of a one-line program, which must parse cleanly.
template <class Command>
Command only(const std::string& text) {
  const ParseResult r = parseProgram(text, "t.srps");
  EXPECT_TRUE(r.ok()) << text << "\n"
                      << (r.diagnostics.empty() ? "" : formatDiagnostic(r.diagnostics[0]));
  EXPECT_EQ(r.program.statements.size(), 1u) << text;
  if (r.program.statements.size() != 1 ||
      !std::holds_alternative<Command>(r.program.statements[0])) {
    ADD_FAILURE() << "not the expected command: " << text;
    return Command{};
  }
  return std::get<Command>(r.program.statements[0]);
}

// The one diagnostic of a one-line program, formatted.
std::string error(const std::string& text) {
  const ParseResult r = parseProgram(text, "t.srps");
  EXPECT_EQ(r.diagnostics.size(), 1u) << text;
  EXPECT_TRUE(r.program.statements.empty()) << text;
  return r.diagnostics.empty() ? "" : formatDiagnostic(r.diagnostics[0]);
}

TEST(Parser, LoadJointsInRadians) {
  const auto c = only<LoadCommand>("LOAD home = J 0 -90 90 0 0 0");
  EXPECT_EQ(c.name.value, "home");
  EXPECT_EQ(c.location, (SourceLocation{"t.srps", 1, 1}));
  EXPECT_EQ(c.name.column, 6);
  EXPECT_EQ(c.value.column, 13);
  const auto& j = std::get<JointPosition>(c.value.value);
  const double expected[6] = {0, -std::numbers::pi / 2, std::numbers::pi / 2, 0, 0, 0};
  for (int i = 0; i < 6; ++i)
    EXPECT_DOUBLE_EQ(j.q[static_cast<std::size_t>(i)].value.si(), expected[i]);
  // Converted once, the way the rest of srps converts degrees.
  EXPECT_EQ(j.q[1].value.si(), -90 * kDeg);
  EXPECT_EQ(j.q[1].value.edge(), -90.0);
  EXPECT_EQ(j.q[1].column, 17);
  EXPECT_EQ(j.radians()[2], 90 * kDeg);
}

TEST(Parser, LoadPoseInMetresAndRadians) {
  const auto c = only<LoadCommand>("LOAD above = P 500 -150 250.5 180 0 -90");
  const auto& p = std::get<CartesianPose>(c.value.value);
  EXPECT_EQ(p.position[0].value.si(), 0.5);
  EXPECT_EQ(p.position[1].value.si(), -0.15);
  EXPECT_EQ(p.position[2].value.si(), 0.2505);
  EXPECT_EQ(p.rpy[0].value.si(), std::numbers::pi);
  EXPECT_EQ(p.rpy[2].value.si(), -90 * kDeg);
  EXPECT_EQ(p.rpy[2].column, 37);
  // R = Rz(yaw) Ry(pitch) Rx(roll): the tool's z axis points down, its x axis along -y.
  const Eigen::Isometry3d t = p.transform();
  EXPECT_TRUE(t.translation().isApprox(Eigen::Vector3d(0.5, -0.15, 0.2505)));
  EXPECT_TRUE(t.linear().col(2).isApprox(Eigen::Vector3d(0, 0, -1)));
  EXPECT_TRUE(t.linear().col(0).isApprox(Eigen::Vector3d(0, -1, 0)));
}

TEST(Parser, LoadHandPosture) {
  const auto c = only<LoadCommand>("LOAD cup = H 0 10 20 30 1 11 21 31 2 12 22 32");
  const auto& h = std::get<HandPosture>(c.value.value);
  EXPECT_EQ(h.q[0].value.si(), 0.0);
  EXPECT_EQ(h.q[7].value.edge(), 31.0);
  EXPECT_EQ(h.q[11].value.si(), 32 * kDeg);
}

TEST(Parser, FrameForms) {
  const auto numeric = only<FrameCommand>("FRAME table = 500 -150 -300 0 0 90");
  EXPECT_EQ(numeric.name.value, "table");
  const auto& pose = std::get<CartesianPose>(numeric.definition);
  EXPECT_EQ(pose.position[2].value.si(), -0.3);
  EXPECT_EQ(pose.rpy[2].value.si(), 90 * kDeg);
  // An optional P says the same.
  EXPECT_EQ(only<FrameCommand>("FRAME table = P 500 -150 -300 0 0 90"), numeric);

  const auto object = only<FrameCommand>("FRAME b = OBJECT box1");
  EXPECT_EQ(std::get<ObjectFrame>(object.definition).object.value, "box1");
  EXPECT_EQ(std::get<ObjectFrame>(object.definition).object.column, 18);

  EXPECT_TRUE(std::holds_alternative<ReuseFrame>(only<FrameCommand>("FRAME table").definition));
}

TEST(Parser, Unframe) {
  EXPECT_FALSE(only<UnframeCommand>("UNFRAME").name);
  const auto named = only<UnframeCommand>("UNFRAME table");
  ASSERT_TRUE(named.name);
  EXPECT_EQ(named.name->value, "table");
  EXPECT_EQ(named.name->column, 9);
}

TEST(Parser, MoveTargets) {
  const auto named = only<GoCommand>("GO home");
  EXPECT_EQ(std::get<std::string>(named.target.value), "home");
  EXPECT_EQ(named.target.column, 4);

  const auto joints = only<GoCommand>("GO J 10 20 30 40 50 60");
  EXPECT_EQ(std::get<JointPosition>(joints.target.value).q[5].value.si(), 60 * kDeg);

  const auto straight = only<GosCommand>("GOS P 1 2 3 4 5 6");
  const auto& p = std::get<CartesianPose>(straight.target.value);
  EXPECT_EQ(p.position[0].value.si(), 0.001);
  EXPECT_EQ(p.rpy[2].value.si(), 6 * kDeg);
  EXPECT_EQ(straight.target.column, 5);
  EXPECT_EQ(std::get<std::string>(only<GosCommand>("GOS lift").target.value), "lift");
}

TEST(Parser, Grasp) {
  const auto plain = only<GraspCommand>("GRASP tripod");
  EXPECT_EQ(std::get<std::string>(plain.posture.value), "tripod");
  EXPECT_TRUE(plain.force.empty());
  EXPECT_TRUE(plain.touch.empty());

  const auto full = only<GraspCommand>("GRASP tripod FORCE 8.5 TOUCH F1.3 F2.3 F3.3");
  ASSERT_EQ(full.force.size(), 1u);
  EXPECT_EQ(full.force[0].value, 8.5);
  EXPECT_EQ(full.force[0].column, 20);
  ASSERT_EQ(full.touch.size(), 3u);
  EXPECT_EQ(full.touch[1].value, "F2.3");
  EXPECT_EQ(full.touch[2].column, 40);
  // Options in either order mean the same.
  EXPECT_EQ(only<GraspCommand>("GRASP tripod TOUCH F1.3 F2.3 F3.3 FORCE 8.5"), full);

  const auto inline_posture = only<GraspCommand>("GRASP H 0 1 2 3 4 5 6 7 8 9 10 11 FORCE 3");
  EXPECT_EQ(std::get<HandPosture>(inline_posture.posture.value).q[11].value.si(), 11 * kDeg);
  ASSERT_EQ(inline_posture.force.size(), 1u);
  EXPECT_EQ(inline_posture.force[0].value, 3.0);
  // The parser keeps segments as written; the checker judges them.
  EXPECT_EQ(only<GraspCommand>("GRASP x TOUCH F9.9 palm").touch[1].value, "palm");
}

TEST(Parser, SimpleHandCommands) {
  EXPECT_FALSE(only<PinchCommand>("PINCH").width);
  const auto pinch = only<PinchCommand>("PINCH 40");
  ASSERT_TRUE(pinch.width);
  EXPECT_EQ(pinch.width->value.si(), 0.04);
  EXPECT_EQ(pinch.width->value.edge(), 40.0);
  only<SnapCommand>("SNAP");
  EXPECT_FALSE(only<GripCommand>("GRIP").force);
  EXPECT_EQ(only<GripCommand>("GRIP 20").force->value, 20.0);
  only<OpenCommand>("OPEN");
}

TEST(Parser, HighLevelCommands) {
  const auto direct = only<GoinCommand>("GOIN place");
  EXPECT_EQ(std::get<std::string>(direct.target.value), "place");
  EXPECT_TRUE(direct.via.empty());

  const auto via = only<GoinCommand>("GOIN place VIA a J 1 2 3 4 5 6 P 1 2 3 4 5 6 b");
  ASSERT_EQ(via.via.size(), 4u);
  EXPECT_EQ(std::get<std::string>(via.via[0].value), "a");
  EXPECT_EQ(std::get<JointPosition>(via.via[1].value).q[0].value.si(), 1 * kDeg);
  EXPECT_EQ(std::get<CartesianPose>(via.via[2].value).position[2].value.si(), 0.003);
  EXPECT_EQ(std::get<std::string>(via.via[3].value), "b");
  EXPECT_EQ(via.via[3].column, 46);

  const auto graspin = only<GraspinCommand>("GRASPIN box1 MU 0.4 FORCE 10");
  EXPECT_EQ(graspin.object.value, "box1");
  EXPECT_EQ(graspin.mu->value, 0.4);
  EXPECT_EQ(graspin.force->value, 10.0);
  EXPECT_EQ(only<GraspinCommand>("GRASPIN box1 FORCE 10 MU 0.4"), graspin);
  EXPECT_FALSE(only<GraspinCommand>("GRASPIN box1").mu);
}

TEST(Parser, KeywordsIgnoreCaseNamesKeepIt) {
  EXPECT_EQ(only<LoadCommand>("load Home = j 0 90 -90 0 0 0"),
            only<LoadCommand>("LOAD Home = J 0 90 -90 0 0 0"));
  EXPECT_EQ(only<GraspCommand>("grasp Tripod force 5 touch f1.3 PALM"),
            only<GraspCommand>("GRASP Tripod FORCE 5 TOUCH f1.3 PALM"));
  EXPECT_EQ(only<FrameCommand>("Frame b = Object Box"), only<FrameCommand>("FRAME b = OBJECT Box"));
  only<GosCommand>("gOs p 1 2 3 4 5 6");
  only<GraspinCommand>("GraspIn box mu 0.3");
  // The spelling of a name is kept for printing; the checker compares names ignoring case.
  EXPECT_EQ(only<LoadCommand>("load Home = j 0 90 -90 0 0 0").name.value, "Home");
}

TEST(Parser, CommentsAndBlankLines) {
  const ParseResult r = parseProgram(
      "; header\n\n   \nLOAD a = J 0 90 -90 0 0 0 ; ready\n\t; indented comment\nGO a;no space\n",
      "t.srps");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.program.statements.size(), 2u);
  EXPECT_EQ(locationOf(r.program.statements[0]).line, 4);
  EXPECT_EQ(locationOf(r.program.statements[1]), (SourceLocation{"t.srps", 6, 1}));
  EXPECT_EQ(commandName(r.program.statements[1]), "GO");
  EXPECT_EQ(r.program.file, "t.srps");
}

TEST(Parser, IndentedStatementLocation) {
  const ParseResult r = parseProgram("\n    GOS  lift", "pick.srps");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(locationOf(r.program.statements[0]), (SourceLocation{"pick.srps", 2, 5}));
  EXPECT_EQ(std::get<GosCommand>(r.program.statements[0]).target.column, 10);
}

TEST(Parser, ErrorsAtTheirExactPlace) {
  const std::pair<const char*, const char*> cases[] = {
      {"GOS", "t.srps:1:4: error: GOS expects a target, got end of line"},
      {"    GOS ; why", "t.srps:1:9: error: GOS expects a target, got end of line"},
      {"GO 0 0 0 0 0 0",
       "t.srps:1:4: error: GO expects a target, got number 0 (joint angles start with J, poses "
       "with P)"},
      {"GO H 1 2", "t.srps:1:4: error: GO expects an arm position, not a hand posture (H)"},
      {"GO home extra", "t.srps:1:9: error: unexpected 'extra' after the GO command"},
      {"LOAD home = J 0 -90 90 0 0", "t.srps:1:27: error: J expects 6 joint angles in deg, got 5"},
      {"LOAD home = J 0 -90 90 0 0 0 7",
       "t.srps:1:30: error: J expects 6 joint angles in deg, got 7"},
      {"LOAD home = J 1 2 3 FORCE",
       "t.srps:1:21: error: J expects 6 joint angles in deg, got 3 before 'FORCE'"},
      {"LOAD home = J", "t.srps:1:14: error: J expects 6 joint angles in deg, got end of line"},
      {"LOAD = J 1 2 3 4 5 6", "t.srps:1:6: error: LOAD expects a position name, got '='"},
      {"LOAD go = J 1 2 3 4 5 6",
       "t.srps:1:6: error: 'go' is a keyword and cannot be a position name"},
      {"LOAD a.b = J 1 2 3 4 5 6",
       "t.srps:1:6: error: 'a.b' is not a valid name (letters, digits and '_', not starting with "
       "a digit)"},
      {"LOAD home J 1 2 3 4 5 6", "t.srps:1:11: error: LOAD home expects '=', got 'J'"},
      {"LOAD home = X 1",
       "t.srps:1:13: error: LOAD expects J (joint angles), P (pose) or H (hand posture) after "
       "'=', got 'X'"},
      {"MOVE home", "t.srps:1:1: error: unknown command 'MOVE'"},
      {"GRAPS tripod", "t.srps:1:1: error: unknown command 'GRAPS' (did you mean GRASP?)"},
      {"5 GO", "t.srps:1:1: error: expected a command, got number 5"},
      {"GRASP",
       "t.srps:1:6: error: GRASP expects a hand posture (a name or H a1 .. a12), got "
       "end of line"},
      {"GRASP tripod FORCE", "t.srps:1:19: error: FORCE expects a force in N, got end of line"},
      {"GRASP tripod FORCE 1 FORCE 2", "t.srps:1:22: error: GRASP: FORCE given twice"},
      {"GRASP tripod TOUCH",
       "t.srps:1:19: error: TOUCH expects hand segments (F1.1 .. F3.3, PALM), got end of line"},
      {"GRASP tripod TOUCH F1.3 5",
       "t.srps:1:25: error: TOUCH expects hand segments (F1.1 .. F3.3, PALM), got number 5"},
      {"GRASP tripod TOUCH F1.3 TOUCH F2.3", "t.srps:1:25: error: GRASP: TOUCH given twice"},
      {"GRASP tripod SOFTLY", "t.srps:1:14: error: GRASP expects FORCE or TOUCH, got 'SOFTLY'"},
      {"GRASP H 1 2 3", "t.srps:1:14: error: H expects 12 hand joint angles in deg, got 3"},
      {"GOS P 1 2 3 4 5 6 7",
       "t.srps:1:19: error: P expects 6 numbers (x y z in mm, roll pitch yaw in deg), got 7"},
      {"FRAME f = 1 2 3",
       "t.srps:1:16: error: FRAME expects 6 numbers (x y z in mm, roll pitch yaw in deg), got 3"},
      {"FRAME f = OBJECT", "t.srps:1:17: error: OBJECT expects an object name, got end of line"},
      {"FRAME f x", "t.srps:1:9: error: FRAME f expects '=' or end of line, got 'x'"},
      {"FRAME f = home",
       "t.srps:1:11: error: FRAME expects OBJECT name or x y z roll pitch yaw after '=', got "
       "'home'"},
      {"FRAME", "t.srps:1:6: error: FRAME expects a frame name, got end of line"},
      {"UNFRAME 5", "t.srps:1:9: error: unexpected number 5 after the UNFRAME command"},
      {"SNAP 3", "t.srps:1:6: error: unexpected number 3 after the SNAP command"},
      {"OPEN wide", "t.srps:1:6: error: unexpected 'wide' after the OPEN command"},
      {"PINCH 40mm",
       "t.srps:1:7: error: malformed number '40mm': units are implied (angles in deg, lengths in "
       "mm, forces in N); write the number alone"},
      {"GRIP = 3", "t.srps:1:6: error: unexpected '=' after the GRIP command"},
      {"GOIN a VIA", "t.srps:1:11: error: VIA expects a target, got end of line"},
      {"GOIN a b", "t.srps:1:8: error: GOIN expects VIA or end of line after the target, got 'b'"},
      {"GRASPIN", "t.srps:1:8: error: GRASPIN expects an object name, got end of line"},
      {"GRASPIN box MU 0.1 MU 0.2", "t.srps:1:20: error: GRASPIN: MU given twice"},
      {"GRASPIN box MU", "t.srps:1:15: error: MU expects a friction coefficient, got end of line"},
      {"GO ho@me", "t.srps:1:6: error: unexpected character '@'"},
      {"GO h", "t.srps:1:4: error: GO expects an arm position, not a hand posture (H)"},
      {"GO J 1 2 3 1e999 5 6", "t.srps:1:12: error: number '1e999' is out of range"},
  };
  for (const auto& [text, expected] : cases) EXPECT_EQ(error(text), expected) << text;
}

TEST(Parser, AllErrorsInOnePassEachLineOnce) {
  const std::string text =
      "LOAD a = J 0 90 -90 0 0 0\n"  // 1 fine
      "GOS\n"                        // 2 error
      "GO a\n"                       // 3 fine
      "LOAD b = J 1 2 3 ; short\n"   // 4 error
      "GRASP x FORCE FORCE @\n"      // 5 error (one per line, the first)
      "\n"
      "OPEN\n"          // 7 fine
      "BOGUS 1 2 3\n";  // 8 error
  const ParseResult r = parseProgram(text, "pick.srps");
  ASSERT_EQ(r.diagnostics.size(), 4u);
  EXPECT_EQ(formatDiagnostic(r.diagnostics[0]),
            "pick.srps:2:4: error: GOS expects a target, got end of line");
  EXPECT_EQ(formatDiagnostic(r.diagnostics[1]),
            "pick.srps:4:18: error: J expects 6 joint angles in deg, got 3");
  EXPECT_EQ(formatDiagnostic(r.diagnostics[2]),
            "pick.srps:5:15: error: FORCE expects a force in N, got 'FORCE'");
  EXPECT_EQ(formatDiagnostic(r.diagnostics[3]), "pick.srps:8:1: error: unknown command 'BOGUS'");
  ASSERT_EQ(r.program.statements.size(), 3u);
  EXPECT_EQ(locationOf(r.program.statements[2]).line, 7);
  EXPECT_FALSE(r.ok());
}

TEST(Parser, ReservedWords) {
  for (const char* word :
       {"LOAD", "gos", "J", "p", "H", "Object", "FORCE", "TOUCH", "VIA", "MU", "GRASPIN"})
    EXPECT_TRUE(isReservedWord(word)) << word;
  EXPECT_FALSE(isReservedWord("home"));
  EXPECT_TRUE(isValidName("_a1"));
  EXPECT_FALSE(isValidName("1a"));
  EXPECT_FALSE(isValidName("F1.3"));
  EXPECT_FALSE(isValidName("via"));
  EXPECT_FALSE(isValidName(""));
}

TEST(Parser, ExampleProgramParses) {
  const std::string path = std::string(SRPS_SOURCE_DIR) + "/data/programs/pick.srps";
  const std::string text = srps::test::slurp(path);
  ASSERT_FALSE(text.empty()) << path;
  const ParseResult r = parseProgram(text, "pick.srps");
  EXPECT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : formatDiagnostic(r.diagnostics[0]));
  // Every low-level command is in it.
  std::set<std::string_view> seen;
  for (const Statement& s : r.program.statements) seen.insert(commandName(s));
  for (const char* command :
       {"LOAD", "FRAME", "UNFRAME", "GO", "GOS", "GRASP", "PINCH", "SNAP", "GRIP", "OPEN"})
    EXPECT_TRUE(seen.count(command)) << command;
}

// A diagnostic points inside the text: a line that exists and a column at most one past its end.
void expectLocationsInside(const std::string& text, const ParseResult& r) {
  std::vector<std::size_t> lengths{0};
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n' || text[i] == '\r') {
      if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      lengths.push_back(0);
    } else {
      ++lengths.back();
    }
  }
  for (const Diagnostic& d : r.diagnostics) {
    ASSERT_GE(d.location.line, 1);
    ASSERT_LE(static_cast<std::size_t>(d.location.line), lengths.size());
    ASSERT_GE(d.location.column, 1);
    ASSERT_LE(static_cast<std::size_t>(d.location.column),
              lengths[static_cast<std::size_t>(d.location.line - 1)] + 1);
    ASSERT_FALSE(d.message.empty());
  }
}

TEST(Parser, RandomBytesNeverCrash) {
  std::mt19937 rng(20240601);
  std::uniform_int_distribution<int> byte(0, 255), length(0, 300);
  for (int trial = 0; trial < 2000; ++trial) {
    std::string text(static_cast<std::size_t>(length(rng)), '\0');
    for (char& c : text) c = static_cast<char>(byte(rng));
    ParseResult r;
    ASSERT_NO_THROW(r = parseProgram(text, "fuzz.srps"));
    expectLocationsInside(text, r);
  }
}

TEST(Parser, RandomTokenSoupNeverCrashes) {
  // Pieces of real SRPS in random order reach much deeper into the parser than random bytes.
  const std::vector<std::string> pieces = {
      "LOAD", "FRAME",   "UNFRAME", "GO",   "GOS", "GRASP",  "PINCH", "SNAP",  "GRIP",  "OPEN",
      "GOIN", "GRASPIN", "J",       "P",    "H",   "OBJECT", "FORCE", "TOUCH", "VIA",   "MU",
      "=",    "home",    "F1.3",    "PALM", "0",   "-90",    "1e3",   ".5",    "1e999", "40mm",
      ";",    "\n",      "\r\n",    " ",    "\t",  "@",      "."};
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, pieces.size() - 1);
  std::uniform_int_distribution<int> count(0, 60);
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text;
    for (int i = count(rng); i > 0; --i) text += pieces[pick(rng)] + (i % 3 ? " " : "");
    ParseResult r;
    ASSERT_NO_THROW(r = parseProgram(text, "soup.srps")) << text;
    expectLocationsInside(text, r);
  }
}

TEST(Parser, TruncatedProgramsNeverCrash) {
  const std::string text =
      srps::test::slurp(std::string(SRPS_SOURCE_DIR) + "/data/programs/pick.srps");
  ASSERT_FALSE(text.empty());
  for (std::size_t cut = 0; cut <= text.size(); ++cut) {
    const std::string prefix = text.substr(0, cut);
    ParseResult r;
    ASSERT_NO_THROW(r = parseProgram(prefix, "cut.srps")) << cut;
    expectLocationsInside(prefix, r);
  }
}

}  // namespace
}  // namespace srps::control
