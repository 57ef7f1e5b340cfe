// The SRPS checker: frame stack, names, joint limits against the PUMA 560 table, forces and
// segments, and reachability judged against forward kinematics (an IK answer the checker gives
// is tested on poses made by FK from joint values inside the limits, and on poses beyond the
// arm's reach by construction).
#include "control/checker.hpp"

#include "control/detail/printer.hpp"
#include "control/parser.hpp"
#include "modeling/robots/hand_description.hpp"
#include "tests/support/degrees.hpp"
#include "tests/support/test_data.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace srps::control {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

using srps::test::kDeg;

std::vector<Diagnostic> check(const std::string& text, const CheckContext& context = {}) {
  const ParseResult r = parseProgram(text, "c.srps");
  EXPECT_TRUE(r.ok()) << text << "\n"
                      << (r.diagnostics.empty() ? "" : formatDiagnostic(r.diagnostics[0]));
  return checkProgram(r.program, context);
}

std::vector<std::string> formatted(const std::vector<Diagnostic>& diagnostics) {
  std::vector<std::string> out;
  for (const auto& d : diagnostics) out.push_back(formatDiagnostic(d));
  return out;
}

std::vector<std::string> errors(const std::string& text, const CheckContext& context = {}) {
  std::vector<Diagnostic> all = check(text, context);
  std::vector<Diagnostic> only;
  for (const auto& d : all)
    if (d.severity == Severity::Error) only.push_back(d);
  return formatted(only);
}

// "P x y z roll pitch yaw" for a world pose, in the language's units, R = Rz Ry Rx.
std::string poseText(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d r = pose.linear();
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2)), yaw = std::atan2(r(1, 0), r(0, 0));
  const Eigen::Vector3d t = pose.translation() * 1000.0;
  std::string out = "P";
  for (double v : {t.x(), t.y(), t.z(), roll / kDeg, pitch / kDeg, yaw / kDeg})
    out += " " + formatNumber(v);
  return out;
}

TEST(Checker, ExampleProgramIsClean) {
  const std::string text =
      srps::test::slurp(std::string(SRPS_SOURCE_DIR) + "/data/programs/pick.srps");
  ASSERT_FALSE(text.empty());
  EXPECT_THAT(formatted(check(text)), IsEmpty());
}

TEST(Checker, FrameStackUnderflowNamesTheUnframeLine) {
  EXPECT_THAT(errors("FRAME a = 0 0 0 0 0 0\n"
                     "UNFRAME\n"
                     "  UNFRAME ; one too many\n"),
              ElementsAre("c.srps:3:3: error: UNFRAME with an empty frame stack (frame stack "
                          "underflow)"));
  EXPECT_THAT(errors("UNFRAME"),
              ElementsAre("c.srps:1:1: error: UNFRAME with an empty frame stack (frame stack "
                          "underflow)"));
}

TEST(Checker, UnframeByNameMustPopThatFrame) {
  EXPECT_THAT(errors("FRAME table = 0 0 0 0 0 0\nFRAME box = 0 0 0 0 0 0\nUNFRAME table\n"
                     "UNFRAME TABLE\n"),
              ElementsAre("c.srps:3:9: error: UNFRAME 'table', but the frame on top of the stack "
                          "is 'box' (FRAME at line 2)"));
}

TEST(Checker, FramesLeftOnTheStackAreWarnings) {
  const auto d = check("FRAME a = 0 0 0 0 0 0\n FRAME b = 0 0 0 0 0 0\nUNFRAME\n");
  EXPECT_THAT(formatted(d), ElementsAre("c.srps:1:1: warning: frame 'a' is still on the frame "
                                        "stack at the end of the program"));
}

TEST(Checker, UnknownNames) {
  EXPECT_THAT(errors("LOAD home = J 0 90 -90 0 0 0\nGO hme\nGOS nowhere\n"),
              ElementsAre("c.srps:2:4: error: unknown position 'hme' (did you mean 'home'?)",
                          "c.srps:3:5: error: unknown position 'nowhere'"));
  EXPECT_THAT(errors("FRAME table\n"), ElementsAre("c.srps:1:7: error: unknown frame 'table'"));
  EXPECT_THAT(errors("GRASP claw\nGRASP wrapp\n"),
              ElementsAre("c.srps:1:7: error: unknown hand posture 'claw'",
                          "c.srps:2:7: error: unknown hand posture 'wrapp' (did you mean "
                          "'wrap'?)"));
  EXPECT_THAT(errors("GOIN a VIA b\n"), ElementsAre("c.srps:1:12: error: unknown position 'b'",
                                                    "c.srps:1:6: error: unknown position 'a'"));
}

TEST(Checker, NamesIgnoreCase) {
  EXPECT_THAT(formatted(check("LOAD Home = J 0 90 -90 0 0 0\nGO HOME\nGRASP WRAP\n"
                              "FRAME T = 0 0 0 0 0 0\nUNFRAME t\nFRAME t\nUNFRAME\n")),
              IsEmpty());
}

TEST(Checker, UseBeforeLoad) {
  EXPECT_THAT(errors("GO home\nLOAD home = J 0 90 -90 0 0 0\n"),
              ElementsAre("c.srps:1:4: error: position 'home' is used before its LOAD at line 2"));
  EXPECT_THAT(errors("FRAME t\nUNFRAME\nFRAME t = 0 0 0 0 0 0\nUNFRAME\n"),
              ElementsAre("c.srps:1:7: error: frame 't' is used before its FRAME definition at "
                          "line 3"));
  EXPECT_THAT(errors("GRASP cup\nLOAD cup = H 0 0 0 0 0 0 0 0 0 0 0 0\n"),
              ElementsAre("c.srps:1:7: error: hand posture 'cup' is used before its LOAD at "
                          "line 2"));
}

TEST(Checker, PositionsAndPosturesAreNotInterchangeable) {
  EXPECT_THAT(errors("LOAD cup = H 0 0 0 0 0 0 0 0 0 0 0 0\nGO cup\nLOAD home = J 0 90 -90 0 0 0\n"
                     "GRASP home\nGRASP cup\n"),
              ElementsAre("c.srps:2:4: error: 'cup' is a hand posture (LOAD at line 1); GO needs "
                          "an arm position",
                          "c.srps:4:7: error: 'home' is an arm position (LOAD at line 3); GRASP "
                          "needs a hand posture"));
}

TEST(Checker, DuplicateLoadIsAWarning) {
  const auto d =
      check("LOAD a = J 0 90 -90 0 0 0\nLOAD b = J 0 90 -90 0 0 0\nLOAD A = J 0 0 0 0 0 0\n");
  EXPECT_THAT(formatted(d), ElementsAre("c.srps:3:6: warning: position 'A' is LOADed again "
                                        "(first at line 1); the new value replaces it"));
  EXPECT_FALSE(hasErrors(d));
}

TEST(Checker, JointLimitViolationsNameTheJointAndTheLimit) {
  EXPECT_THAT(errors("LOAD a = J 0 -50 0 0 0 0\n"),
              ElementsAre("c.srps:1:14: error: joint 2 (shoulder) is -50 deg, below its lower "
                          "limit -45 deg"));
  EXPECT_THAT(errors("GO J 170 0 50 0 0 0\n"),
              ElementsAre("c.srps:1:6: error: joint 1 (waist) is 170 deg, above its upper limit "
                          "160 deg",
                          "c.srps:1:12: error: joint 3 (elbow) is 50 deg, above its upper limit "
                          "45 deg"));
  // Every joint, just inside and just outside each limit of Corke's table.
  const modeling::DhChain chain = modeling::puma560Chain();
  for (std::size_t i = 0; i < 6; ++i) {
    for (const bool upper : {false, true}) {
      const double limit = (upper ? chain.joint(i).q_max : chain.joint(i).q_min) / kDeg;
      for (const double step : {0.0, 1e-3}) {
        std::string line = "GO J";
        for (std::size_t k = 0; k < 6; ++k)
          line += " " + formatNumber(k == i ? limit + (upper ? step : -step) : 0.0);
        const auto found = errors(line);
        if (step == 0.0) {
          EXPECT_THAT(found, IsEmpty()) << line;
        } else {
          ASSERT_EQ(found.size(), 1u) << line;
          EXPECT_THAT(found[0], HasSubstr("joint " + std::to_string(i + 1) + " (" +
                                          chain.joint(i).name + ")"));
          EXPECT_THAT(found[0], HasSubstr((upper ? "above its upper limit "
                                                 : "below its lower "
                                                   "limit ") +
                                          formatNumber(std::round(limit)) + " deg"));
        }
      }
    }
  }
}

TEST(Checker, HandPosturesWithinTheHandsLimits) {
  CheckContext context;
  context.hand = modeling::loadHandModel(std::string(SRPS_SOURCE_DIR) + "/data/robots/hand.yaml");
  // Abduction ±32.7°, flexion −17.2°…97.4°.
  EXPECT_THAT(errors("LOAD grip1 = H 0 20 20 20  0 20 20 20  0 20 20 20\n", context), IsEmpty());
  EXPECT_THAT(errors("LOAD grip1 = H 40 20 20 20  0 20 20 20  0 20 20 100\n", context),
              ElementsAre("c.srps:1:16: error: hand joint 1 (F1 abduction) is 40 deg, above its "
                          "upper limit 32.7 deg",
                          "c.srps:1:49: error: hand joint 12 (F3 flexion 3) is 100 deg, above its "
                          "upper limit 97.4 deg"));
  EXPECT_THAT(errors("GRASP H 0 -20 0 0  0 0 0 0  0 0 0 0\n", context),
              ElementsAre("c.srps:1:11: error: hand joint 2 (F1 flexion 1) is -20 deg, below its "
                          "lower limit -17.2 deg"));
  // Without a hand the values are not judged.
  EXPECT_THAT(errors("LOAD grip1 = H 40 20 20 20  0 20 20 20  0 20 20 100\n"), IsEmpty());
}

TEST(Checker, ForcesWidthsAndFriction) {
  EXPECT_THAT(errors("GRASP wrap FORCE 0\nGRASP wrap FORCE -2.5\nGRIP 0\nPINCH -3\nPINCH 0\n"
                     "GRASPIN box MU -0.1 FORCE -1\nGRASP wrap FORCE 0.01\nGRIP 1\nPINCH 1\n"),
              ElementsAre("c.srps:1:18: error: GRASP force must be positive, got 0 N",
                          "c.srps:2:18: error: GRASP force must be positive, got -2.5 N",
                          "c.srps:3:6: error: GRIP force must be positive, got 0 N",
                          "c.srps:4:7: error: PINCH width must be positive, got -3 mm",
                          "c.srps:5:7: error: PINCH width must be positive, got 0 mm",
                          "c.srps:6:16: error: MU must not be negative, got -0.1",
                          "c.srps:6:27: error: GRASPIN force must be positive, got -1 N"));
  const auto frictionless = check("GRASPIN box MU 0\n");
  ASSERT_EQ(frictionless.size(), 2u);  // the no-scene note and the warning
  EXPECT_EQ(frictionless[1].severity, Severity::Warning);
  EXPECT_THAT(frictionless[1].message, HasSubstr("frictionless"));
}

TEST(Checker, TouchSegmentsMustExist) {
  EXPECT_THAT(formatted(check("GRASP tripod TOUCH F1.1 F1.2 F1.3 F2.1 F2.2 F2.3 F3.1 F3.2 F3.3 "
                              "PALM\nGRASP tripod TOUCH f1.3 palm\n")),
              IsEmpty());
  EXPECT_THAT(errors("GRASP tripod TOUCH F4.1 F1.4 F0.2 thumb F1.3\n"),
              ElementsAre(HasSubstr("c.srps:1:20: error: TOUCH names 'F4.1', which is not a "
                                    "segment of the hand"),
                          HasSubstr("c.srps:1:25: error: TOUCH names 'F1.4'"),
                          HasSubstr("c.srps:1:30: error: TOUCH names 'F0.2'"),
                          HasSubstr("c.srps:1:35: error: TOUCH names 'thumb'")));
  EXPECT_THAT(formatted(check("GRASP tripod TOUCH F1.3 f1.3\n")),
              ElementsAre("c.srps:1:25: warning: TOUCH lists 'f1.3' twice"));
  EXPECT_EQ(parseHandSegment("f2.3"), (HandSegment{2, 3}));
  EXPECT_EQ(parseHandSegment("Palm"), (HandSegment{0, 0}));
  EXPECT_FALSE(parseHandSegment("F1.0"));
  EXPECT_FALSE(parseHandSegment("F1.33"));
}

TEST(Checker, UnreachableGos) {
  EXPECT_THAT(errors("GOS P 2000 0 0 0 0 0\n"),
              ElementsAre(AllOf(HasSubstr("c.srps:1:5: error: GOS target is unreachable: tool at "
                                          "(2000.0, 0.0, 0.0) mm in the world"),
                                HasSubstr("IK: wrist centre out of reach"))));
  EXPECT_THAT(errors("LOAD lift = P 0 0 1200 0 0 0\nGOS lift\n"),
              ElementsAre(HasSubstr("c.srps:2:5: error: GOS target 'lift' is unreachable")));
  // Inside the shoulder offset: the wrist centre on the joint-1 axis.
  EXPECT_THAT(errors("GOS P 0 0 500 0 0 0\n"),
              ElementsAre(HasSubstr("closer to the joint-1 axis than the shoulder offset")));
  // GO needs the same IK for a Cartesian target.
  EXPECT_THAT(errors("GO P 2000 0 0 0 0 0\n"), ElementsAre(HasSubstr("GO target is unreachable")));
}

TEST(Checker, ReachabilityAppliesTheFrameStack) {
  const std::string reachable = "GOS P 500 -150 -200 180 0 0\n";
  EXPECT_THAT(errors(reachable), IsEmpty());
  // The same pose relative to a frame 1.5 m away is out of reach...
  EXPECT_THAT(errors("FRAME far = 1500 0 0 0 0 0\n" + reachable + "UNFRAME\n" + reachable),
              ElementsAre(HasSubstr("c.srps:2:5: error: GOS target in frame 'far' is "
                                    "unreachable: tool at (2000.0, -150.0, -200.0) mm")));
  // ... and frames compose: two half steps back bring it into reach again.
  EXPECT_THAT(errors("FRAME far = 1500 0 0 0 0 0\nFRAME back = -750 0 0 0 0 0\nFRAME back2 = "
                     "-750 0 0 0 0 0\n" +
                     reachable + "UNFRAME\nUNFRAME\nUNFRAME\n"),
              IsEmpty());
  // Rotation too: a frame turned a half turn about z puts x = 500 at x = -500.
  EXPECT_THAT(errors("FRAME turned = 0 0 0 0 0 180\nGOS P 500 0 -200 180 0 0\nUNFRAME\n"),
              IsEmpty());
  EXPECT_THAT(errors("FRAME up = 0 0 900 0 0 0\nGOS P 500 0 0 180 0 0\nUNFRAME\n"),
              ElementsAre(HasSubstr("in frame 'up' is unreachable: tool at (500.0, 0.0, 900.0)")));
  // A reused frame is the frame as it was defined.
  EXPECT_THAT(errors("FRAME far = 1500 0 0 0 0 0\nUNFRAME\nFRAME far\n" + reachable + "UNFRAME\n"),
              ElementsAre(HasSubstr("c.srps:4:5: error: GOS target in frame 'far'")));
}

TEST(Checker, EveryForwardKinematicsPoseIsReachable) {
  // Poses made by FK from joint values inside the limits must be judged reachable.
  const modeling::DhChain chain = modeling::puma560Chain();
  std::mt19937 rng(560);
  std::string program;
  for (int n = 0; n < 400; ++n) {
    modeling::PumaJoints q;
    for (int i = 0; i < 6; ++i) {
      const auto& joint = chain.joint(static_cast<std::size_t>(i));
      // Keep a hair inside: the printed pose is rounded to the shortest decimal.
      q[i] = std::uniform_real_distribution<double>(joint.q_min + 1e-6, joint.q_max - 1e-6)(rng);
    }
    program += "GO " + poseText(chain.world_T_tool(q)) + "\n";
  }
  EXPECT_THAT(errors(program), IsEmpty());
}

TEST(Checker, EveryPoseBeyondTheReachIsUnreachable) {
  // |p|² = ρ² + z², and the wrist centre (here the flange: d6 = 0) lies r = √(|p|² − d3²) from
  // the joint-2 axis; beyond a2 + √(a3² + d4²) the arm cannot stretch to it.
  const double a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318;
  const double reach = std::hypot(a2 + std::hypot(a3, d4), d3);
  std::mt19937 rng(561);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> extra(0.005, 2.0), angle(-180, 180);
  for (int n = 0; n < 200; ++n) {
    Eigen::Vector3d direction(gauss(rng), gauss(rng), gauss(rng));
    direction.normalize();
    const Eigen::Vector3d p = direction * (reach + extra(rng)) * 1000.0;
    const std::string line = "GOS P " + formatNumber(p.x()) + " " + formatNumber(p.y()) + " " +
                             formatNumber(p.z()) + " " + formatNumber(angle(rng)) + " 0 " +
                             formatNumber(angle(rng));
    EXPECT_THAT(errors(line), ElementsAre(HasSubstr("wrist centre out of reach"))) << line;
  }
}

TEST(Checker, StraightLineThroughTheBaseAxisIsUnreachable) {
  // Both ends are reachable, the line between them passes through the joint-1 axis, which the
  // wrist centre can never reach (shoulder offset d3).
  const std::string ends = "LOAD a = P 400 0 400 0 0 0\nLOAD b = P -400 0 400 0 0 0\n";
  EXPECT_THAT(errors(ends + "GO a\nGO b\nGO a\n"), IsEmpty());
  EXPECT_THAT(errors(ends + "GO a\nGOS b\n"),
              ElementsAre(AllOf(HasSubstr("c.srps:4:5: error: GOS path leaves the reachable "
                                          "workspace"),
                                HasSubstr("closer to the joint-1 axis than the shoulder offset"))));
  // Without a known start only the end is checked.
  EXPECT_THAT(errors(ends + "GOS b\n"), IsEmpty());
  // A start given by the context counts.
  CheckContext context;
  const modeling::Puma560 robot;
  Eigen::Isometry3d world_T_a = Eigen::Isometry3d::Identity();
  world_T_a.translation() = Eigen::Vector3d(0.4, 0.0, 0.4);
  const auto start =
      robot.nearestSolution(robot.flangePoseFor(world_T_a), modeling::PumaJoints::Zero());
  ASSERT_TRUE(start.solution);
  context.start = start.solution->q;
  EXPECT_THAT(errors(ends + "GOS b\n", context), ElementsAre(HasSubstr("GOS path leaves")));
  // A short straight move is fine.
  EXPECT_THAT(errors(ends + "GO a\nGOS P 400 0 300 0 0 0\nGOS a\n"), IsEmpty());
}

TEST(Checker, ObjectFramesWithoutASceneAreNotedNotRejected) {
  const auto d = check("FRAME box = OBJECT box1\nGOS P 5000 0 0 0 0 0\nUNFRAME\nGRASPIN box1\n");
  EXPECT_THAT(formatted(d),
              ElementsAre("c.srps:1:20: note: frame 'box' follows object 'box1', which cannot be "
                          "resolved without a scene: Cartesian targets in this frame are not "
                          "checked for reachability",
                          "c.srps:4:9: note: object 'box1' is not checked: no scene was given"));
  EXPECT_FALSE(hasErrors(d));
  // A frame nested in an unresolved one is unresolved too, and so is its reuse.
  EXPECT_FALSE(
      hasErrors(check("FRAME box = OBJECT b\nFRAME above = 0 0 100 0 0 0\nGOS P 9000 0 0 "
                      "0 0 0\nUNFRAME\nUNFRAME\nFRAME above\nGOS P 9000 0 0 0 0 0\n"
                      "UNFRAME\n")));
}

TEST(Checker, ObjectFramesWithASceneAreResolved) {
  CheckContext context;
  SceneObject box{"Box1", Eigen::Isometry3d::Identity()};
  box.world_T_object.translation() = Eigen::Vector3d(0.5, -0.15, -0.3);
  context.objects = std::vector<SceneObject>{box};
  EXPECT_THAT(formatted(check("FRAME b = OBJECT box1\nGOS P 0 0 100 180 0 0\nUNFRAME\n"
                              "GRASPIN BOX1 MU 0.5\n",
                              context)),
              IsEmpty());
  EXPECT_THAT(errors("FRAME b = OBJECT box1\nGOS P 0 0 1500 180 0 0\nUNFRAME\n", context),
              ElementsAre(HasSubstr("GOS target in frame 'b' is unreachable: tool at (500.0, "
                                    "-150.0, 1200.0) mm")));
  EXPECT_THAT(errors("FRAME b = OBJECT box2\nUNFRAME\nGRASPIN cup\n", context),
              ElementsAre("c.srps:1:18: error: unknown object 'box2' (did you mean 'Box1'?)",
                          "c.srps:3:9: error: unknown object 'cup'"));
}

TEST(Checker, LoadedPosturesAndHandPosturesOfTheContext) {
  CheckContext context;
  context.postures = {"claw"};
  EXPECT_THAT(errors("GRASP claw\nGRASP wrap\n", context),
              ElementsAre("c.srps:2:7: error: unknown hand posture 'wrap'"));
  const auto hidden = check("LOAD wrap = H 0 0 0 0 0 0 0 0 0 0 0 0\nGRASP wrap\n");
  EXPECT_THAT(formatted(hidden),
              ElementsAre("c.srps:1:6: warning: LOAD 'wrap' hides the hand posture of the same "
                          "name"));
}

// Random programs, valid and not, through parser and checker: no throw, every diagnostic on a
// line of the program.
TEST(Checker, RandomProgramsNeverThrow) {
  const std::vector<std::string> lines = {"LOAD a = J 0 90 -90 0 0 0",
                                          "LOAD b = P 500 -150 -200 180 0 0",
                                          "LOAD c = P 1e300 -1e300 1e300 1e300 0 -1e300",
                                          "LOAD hp = H 0 1 2 3 4 5 6 7 8 9 10 11",
                                          "LOAD a = J 1e308 -1e308 0 0 0 0",
                                          "FRAME f = 1e308 1e308 0 0 0 0",
                                          "FRAME g = OBJECT box",
                                          "FRAME f",
                                          "FRAME g",
                                          "UNFRAME",
                                          "UNFRAME f",
                                          "GO a",
                                          "GO b",
                                          "GOS b",
                                          "GOS c",
                                          "GO hp",
                                          "GOS P 0 0 0 0 0 0",
                                          "GOS J 0 90 -90 0 0 0",
                                          "GOS J 400 400 400 400 400 400",
                                          "GRASP hp FORCE -1 TOUCH F1.3 F1.3 F7.7",
                                          "GRASP wrap",
                                          "GRASP a",
                                          "PINCH -1",
                                          "SNAP",
                                          "GRIP 0",
                                          "OPEN",
                                          "GOIN b VIA a c hp",
                                          "GRASPIN box MU 0",
                                          "GOS P 1e-320 0 5e-324 0 0 0"};
  std::mt19937 rng(31);
  std::uniform_int_distribution<std::size_t> pick(0, lines.size() - 1);
  std::uniform_int_distribution<int> count(0, 30);
  CheckContext with_scene;
  with_scene.objects = std::vector<SceneObject>{{"box", Eigen::Isometry3d::Identity()}};
  for (int trial = 0; trial < 300; ++trial) {
    std::string text;
    const int n = count(rng);
    for (int i = 0; i < n; ++i) text += lines[pick(rng)] + "\n";
    const ParseResult r = parseProgram(text, "r.srps");
    ASSERT_TRUE(r.ok()) << text;
    const CheckContext* const contexts[] = {&with_scene, nullptr};
    for (const CheckContext* context : contexts) {
      std::vector<Diagnostic> d;
      ASSERT_NO_THROW(d = context ? checkProgram(r.program, *context) : checkProgram(r.program))
          << text;
      for (const auto& diagnostic : d) {
        ASSERT_GE(diagnostic.location.line, 1);
        ASSERT_LE(diagnostic.location.line, n);
      }
    }
  }
}

TEST(Checker, TruncatedExampleProgramsNeverThrow) {
  const std::string text =
      srps::test::slurp(std::string(SRPS_SOURCE_DIR) + "/data/programs/pick.srps");
  ASSERT_FALSE(text.empty());
  for (std::size_t cut = 0; cut <= text.size(); cut += 7) {
    const ParseResult r = parseProgram(text.substr(0, cut), "cut.srps");
    ASSERT_NO_THROW(checkProgram(r.program)) << cut;
  }
}

}  // namespace
}  // namespace srps::control
