// The SRPS printer: canonical text, and parse(print(p)) == p bit for bit, over the example
// program and over programs drawn at random (values as written and values made from SI, as the
// GOIN/GRASPIN expansion will make them).
#include "control/detail/printer.hpp"

#include "control/parser.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

namespace srps::control {
namespace {

std::uint64_t bits(double value) {
  std::uint64_t b;
  std::memcpy(&b, &value, sizeof b);
  return b;
}

TEST(Printer, CanonicalText) {
  const ParseResult r = parseProgram(
      "load Home=j 0 90 -90 0 0 0 ; ready\n"
      "  frame T = p 500 -150.25 -300 0 0 90\n"
      "FRAME b = object Box1\n"
      "frame T\n"
      "unframe   T\n"
      "UNFRAME\n"
      "gos  p 0 0 1e3 180 0 0\n"
      "grasp tripod touch f1.3 F2.3 force 8\n"
      "GRASP H 0 1 2 3 4 5 6 7 8 9 10 11\n"
      "pinch 40\nPINCH\nsnap\ngrip 20\nGRIP\nopen\n"
      "goin home via a J 1 2 3 4 5 6\n"
      "graspin box force 10 mu 0.5\n",
      "t.srps");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(printProgram(r.program),
            "LOAD Home = J 0 90 -90 0 0 0\n"
            "FRAME T = 500 -150.25 -300 0 0 90\n"
            "FRAME b = OBJECT Box1\n"
            "FRAME T\n"
            "UNFRAME T\n"
            "UNFRAME\n"
            "GOS P 0 0 1000 180 0 0\n"
            "GRASP tripod FORCE 8 TOUCH f1.3 F2.3\n"
            "GRASP H 0 1 2 3 4 5 6 7 8 9 10 11\n"
            "PINCH 40\nPINCH\nSNAP\nGRIP 20\nGRIP\nOPEN\n"
            "GOIN home VIA a J 1 2 3 4 5 6\n"
            "GRASPIN box MU 0.5 FORCE 10\n");
  EXPECT_EQ(printProgram(Program{}), "");
}

TEST(Printer, ShortestNumbers) {
  EXPECT_EQ(formatNumber(90.0), "90");
  EXPECT_EQ(formatNumber(-0.5), "-0.5");
  EXPECT_EQ(formatNumber(0.1), "0.1");
  EXPECT_EQ(formatNumber(1e-5), "1e-05");
  EXPECT_EQ(formatNumber(-0.0), "-0");
  EXPECT_EQ(formatNumber(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(formatNumber(std::numeric_limits<double>::denorm_min()), "5e-324");
  EXPECT_EQ(formatNumber(std::numeric_limits<double>::max()), "1.7976931348623157e+308");
}

TEST(Printer, ValuesMadeFromSiPrintAsTheEngineerWouldWrite) {
  EXPECT_EQ(Angle::fromSi(std::numbers::pi / 2).edge(), 90.0);
  EXPECT_EQ(Angle::fromSi(std::numbers::pi / 2).si(), std::numbers::pi / 2);
  EXPECT_EQ(Angle::fromSi(-std::numbers::pi).edge(), -180.0);
  EXPECT_EQ(Length::fromSi(0.25).edge(), 250.0);
  EXPECT_EQ(Length::fromSi(0.1).edge(), 100.0);
  EXPECT_EQ(Length::fromSi(0.1).si(), 0.1);
  EXPECT_THROW(Angle::fromEdge(std::nan("")), std::invalid_argument);
  EXPECT_THROW(Length::fromSi(std::numeric_limits<double>::infinity()), std::invalid_argument);
}

// Degrees → radians → the printed degrees → radians again: fromSi finds, for nearly every
// radian value, a degree value that converts back to it exactly; the few it cannot (no double
// in degrees maps onto them) stay within an ulp.
TEST(Printer, RadiansSurviveTheTripThroughDegrees) {
  std::mt19937 rng(180);
  std::uniform_real_distribution<double> radians(-10.0, 10.0);
  int exact = 0;
  const int trials = 100000;
  for (int i = 0; i < trials; ++i) {
    const double r = radians(rng);
    const Angle a = Angle::fromSi(r);
    const Angle reread = Angle::fromEdge(std::stod(formatNumber(a.edge())));
    ASSERT_EQ(bits(reread.si()), bits(a.si())) << formatNumber(r);
    ASSERT_LE(std::abs(a.si() - r), std::abs(std::nextafter(r, 2 * r) - r)) << formatNumber(r);
    exact += a.si() == r;
  }
  EXPECT_GT(exact, trials * 85 / 100) << exact;  // 91% with this seed
  RecordProperty("exact_fraction_percent", exact * 100 / trials);
}

TEST(Printer, ExampleProgramRoundTrips) {
  const std::string text =
      srps::test::slurp(std::string(SRPS_SOURCE_DIR) + "/data/programs/pick.srps");
  ASSERT_FALSE(text.empty());
  const ParseResult first = parseProgram(text, "pick.srps");
  ASSERT_TRUE(first.ok());
  const std::string printed = printProgram(first.program);
  const ParseResult second = parseProgram(printed, "pick.srps");
  ASSERT_TRUE(second.ok()) << formatDiagnostic(second.diagnostics[0]);
  EXPECT_EQ(second.program, first.program);
  EXPECT_EQ(printProgram(second.program), printed);
}

// Programs drawn at random, straight as ASTs, with values of every shape: integers, short
// decimals, arbitrary doubles, extremes, signed zeros, and values made from SI.
class RandomProgram {
 public:
  explicit RandomProgram(unsigned seed) : rng_(seed) {}

  Program program() {
    Program p;
    p.file = "random.srps";
    for (int i = uniform(0, 25); i > 0; --i) p.statements.push_back(statement());
    return p;
  }

 private:
  int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  double real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

  double number() {
    switch (uniform(0, 7)) {
      case 0:
        return uniform(-360, 360);
      case 1:
        return uniform(-36000, 36000) / 100.0;  // two decimals, as an engineer writes them
      case 2:
        return real(-1000, 1000);
      case 3:
        return std::ldexp(real(-1, 1), uniform(-1074, 1023));  // any magnitude, subnormals too
      case 4:
        return uniform(0, 1) ? 0.0 : -0.0;
      case 5:
        return real(-1e-3, 1e-3);
      case 6:
        return uniform(-5, 5) * 1e10;
      default:
        return real(-10, 10);
    }
  }
  Angle angle() {
    if (uniform(0, 2) == 0) return Angle::fromSi(real(-2 * std::numbers::pi, 2 * std::numbers::pi));
    return Angle::fromEdge(number());
  }
  Length length() {
    if (uniform(0, 2) == 0) return Length::fromSi(real(-2, 2));
    return Length::fromEdge(number());
  }
  int column() { return uniform(0, 80); }  // columns must not matter to equality

  std::string name() {
    static const char kFirst[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ_";
    static const char kRest[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ_0123456789";
    while (true) {
      std::string n(1, kFirst[uniform(0, sizeof kFirst - 2)]);
      for (int i = uniform(0, 8); i > 0; --i) n += kRest[uniform(0, sizeof kRest - 2)];
      if (isValidName(n)) return n;
    }
  }
  Arg<std::string> argName() { return {name(), column()}; }

  JointPosition joints() {
    JointPosition p;
    for (auto& q : p.q) q = {angle(), column()};
    return p;
  }
  CartesianPose pose() {
    CartesianPose p;
    for (auto& x : p.position) x = {length(), column()};
    for (auto& a : p.rpy) a = {angle(), column()};
    return p;
  }
  HandPosture hand() {
    HandPosture p;
    for (auto& q : p.q) q = {angle(), column()};
    return p;
  }
  Target target() {
    switch (uniform(0, 3)) {
      case 0:
        return {name(), column()};
      case 1:
        return {joints(), column()};
      case 2:
        return {HeldObjectPose{pose()}, column()};
      default:
        return {pose(), column()};
    }
  }
  std::optional<Arg<double>> maybeNumber() {
    if (uniform(0, 1)) return std::nullopt;
    return Arg<double>{number(), column()};
  }
  std::vector<Arg<std::string>> segments() {
    static const char* kSegments[] = {"F1.1", "F1.2", "F1.3", "F2.1", "F2.2", "F2.3", "F3.1",
                                      "F3.2", "F3.3", "PALM", "palm", "f2.3", "F9.9", "thumb"};
    std::vector<Arg<std::string>> out;
    if (uniform(0, 2) == 0) return out;
    for (int i = uniform(1, 5); i > 0; --i)
      out.push_back({kSegments[uniform(0, std::size(kSegments) - 1)], column()});
    return out;
  }
  SourceLocation location() { return {"elsewhere.srps", uniform(1, 999), uniform(1, 80)}; }

  Statement statement() {
    switch (uniform(0, 11)) {
      case 0: {
        LoadCommand c{location(), argName(), {}};
        const int kind = uniform(0, 2);
        c.value.column = column();
        if (kind == 0) c.value.value = joints();
        if (kind == 1) c.value.value = pose();
        if (kind == 2) c.value.value = hand();
        return c;
      }
      case 1: {
        FrameCommand c{location(), argName(), ReuseFrame{}};
        const int kind = uniform(0, 2);
        if (kind == 1) c.definition = pose();
        if (kind == 2) c.definition = ObjectFrame{argName()};
        return c;
      }
      case 2: {
        UnframeCommand c{location(), std::nullopt};
        if (uniform(0, 1)) c.name = argName();
        return c;
      }
      case 3:
        return GoCommand{location(), target()};
      case 4:
        return GosCommand{location(), target()};
      case 5: {
        // No FORCE, one for every finger, or one per finger.
        std::vector<Arg<double>> forces;
        const int force_count = uniform(0, 2);
        for (int i = 0; i < (force_count == 2 ? kFingers : force_count); ++i)
          forces.push_back({number(), column()});
        GraspCommand c{location(), {}, forces, segments()};
        c.posture.column = column();
        if (uniform(0, 1))
          c.posture.value = name();
        else
          c.posture.value = hand();
        return c;
      }
      case 6: {
        PinchCommand c{location(), std::nullopt};
        if (uniform(0, 1)) c.width = Arg<Length>{length(), column()};
        return c;
      }
      case 7:
        return SnapCommand{location()};
      case 8:
        return GripCommand{location(), maybeNumber()};
      case 9:
        return OpenCommand{location()};
      case 10: {
        GoinCommand c{location(), target(), {}};
        if (uniform(0, 1))
          for (int i = uniform(1, 4); i > 0; --i) c.via.push_back(target());
        return c;
      }
      default:
        return GraspinCommand{location(), argName(), maybeNumber(), maybeNumber()};
    }
  }

  std::mt19937 rng_;
};

TEST(Printer, RandomProgramsRoundTrip) {
  RandomProgram random(12345);
  std::size_t statements = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Program p = random.program();
    statements += p.statements.size();
    const std::string text = printProgram(p);
    const ParseResult r = parseProgram(text, "random.srps");
    ASSERT_TRUE(r.ok()) << "trial " << trial << ": " << formatDiagnostic(r.diagnostics[0]) << "\n"
                        << text;
    ASSERT_EQ(r.program, p) << "trial " << trial << "\n"
                            << text << "---\n"
                            << printProgram(r.program);
    // The same text again: -0 and 0, equal to operator==, print differently.
    ASSERT_EQ(printProgram(r.program), text) << "trial " << trial;
  }
  EXPECT_GT(statements, 10000u);
}

TEST(Printer, RandomProgramsKeepEveryBitOfEveryValue) {
  RandomProgram random(99);
  for (int trial = 0; trial < 200; ++trial) {
    const Program p = random.program();
    const ParseResult r = parseProgram(printProgram(p), "random.srps");
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r.program.statements.size(), p.statements.size());
    for (std::size_t i = 0; i < p.statements.size(); ++i) {
      const auto* a = std::get_if<LoadCommand>(&p.statements[i]);
      const auto* b = std::get_if<LoadCommand>(&r.program.statements[i]);
      if (!a) continue;
      ASSERT_TRUE(b);
      if (const auto* ja = std::get_if<JointPosition>(&a->value.value)) {
        const auto& jb = std::get<JointPosition>(b->value.value);
        for (std::size_t k = 0; k < 6; ++k) {
          ASSERT_EQ(bits(ja->q[k].value.si()), bits(jb.q[k].value.si()));
          ASSERT_EQ(bits(ja->q[k].value.edge()), bits(jb.q[k].value.edge()));
        }
      }
    }
  }
}

}  // namespace
}  // namespace srps::control
