// The YAML robot description: the shipped PUMA 560 file against the built-in chain, the
// base/tool conventions, and one named error per way a file can be wrong.
#include "modeling/robots/robot_description.hpp"
#include "modeling/robots/puma560.hpp"
#include "tests/support/test_data.hpp"
#include "tests/support/thrown_message.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>

namespace srps::modeling {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
fs::path shippedPuma() { return fs::path(SRPS_SOURCE_DIR) / "data/robots/puma560.yaml"; }

TEST(RobotDescription, ShippedPumaFileIsTheBuiltInChain) {
  const DhChain loaded = loadDhChain(shippedPuma());
  const DhChain built_in = puma560Chain();
  ASSERT_EQ(loaded.dof(), built_in.dof());
  for (std::size_t i = 0; i < loaded.dof(); ++i) {
    const DhJoint& a = loaded.joint(i);
    const DhJoint& b = built_in.joint(i);
    SCOPED_TRACE("joint " + std::to_string(i + 1));
    EXPECT_EQ(a.name, b.name);
    EXPECT_NEAR(a.a, b.a, 1e-15);
    EXPECT_NEAR(a.alpha, b.alpha, 1e-15);
    EXPECT_NEAR(a.d, b.d, 1e-15);
    EXPECT_NEAR(a.theta_offset, b.theta_offset, 1e-15);
    EXPECT_NEAR(a.q_min, b.q_min, 1e-15);
    EXPECT_NEAR(a.q_max, b.q_max, 1e-15);
  }
  EXPECT_TRUE(loaded.world_T_base().isApprox(built_in.world_T_base(), 1e-15));
  EXPECT_TRUE(loaded.flange_T_tool().isApprox(built_in.flange_T_tool(), 1e-15));

  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  for (int trial = 0; trial < 100; ++trial) {
    PumaJoints q;
    for (int i = 0; i < 6; ++i) q[i] = angle(rng);
    EXPECT_LT(
        (loaded.world_T_tool(q).matrix() - built_in.world_T_tool(q).matrix()).cwiseAbs().maxCoeff(),
        1e-14);
  }
  // And the analytic solver accepts it.
  EXPECT_NO_THROW(Puma560{loaded});
  // Toolbox qz pose from the file: (a2 + a3, −d3, d4).
  const Eigen::Vector3d flange = loaded.base_T_flange(PumaJoints::Zero()).translation();
  EXPECT_LT((flange - Eigen::Vector3d(0.4521, -0.15005, 0.4318)).norm(), 1e-15);
}

class RobotDescriptionFiles : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::scratchDir("robot-description"); }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& text, const std::string& name = "puma560.yaml") {
    const fs::path file = dir_ / name;
    std::ofstream(file) << text;
    return file;
  }

  // The error loading `text` produces, or "" when it loads.
  std::string errorOf(const std::string& text) {
    return srps::test::thrownMessage<RobotDescriptionError>([&] { loadDhChain(write(text)); });
  }

  fs::path dir_;
};

constexpr const char* kJoint = "{a: 0.1, alpha: 0, d: 0, limits: [-90, 90]}";

std::string withJoints(const std::string& third) {
  return std::string("convention: standard_dh\njoints:\n  - ") + kJoint + "\n  - " + kJoint +
         "\n  - " + third + "\n";
}

TEST_F(RobotDescriptionFiles, MinimalFileDefaultsBaseToolAndOffset) {
  const DhChain chain = loadDhChain(write(withJoints(kJoint)));
  EXPECT_EQ(chain.dof(), 3u);
  EXPECT_TRUE(chain.world_T_base().isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_EQ(chain.joint(2).theta_offset, 0.0);
  EXPECT_NEAR(chain.joint(2).q_max, std::numbers::pi / 2, 1e-15);
}

TEST_F(RobotDescriptionFiles, BasePoseUsesFixedAxisRollPitchYawInDegrees) {
  const DhChain chain = loadDhChain(
      write("convention: standard_dh\n"
            "base: {translation: [0.5, -0.25, 1.0], rpy: [30, -20, 75]}\n"
            "tool: {translation: [0, 0, 0.1], rpy: [0, 90, 0]}\n"
            "joints:\n  - {a: 0.1, alpha: 45, d: 0.2, offset: 10, limits: [-90, 90]}\n"));
  // Independent reference: the explicit elementary matrices, yaw about z last.
  auto rx = [](double t) {
    Eigen::Matrix3d m;
    m << 1, 0, 0, 0, std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t);
    return m;
  };
  auto ry = [](double t) {
    Eigen::Matrix3d m;
    m << std::cos(t), 0, std::sin(t), 0, 1, 0, -std::sin(t), 0, std::cos(t);
    return m;
  };
  auto rz = [](double t) {
    Eigen::Matrix3d m;
    m << std::cos(t), -std::sin(t), 0, std::sin(t), std::cos(t), 0, 0, 0, 1;
    return m;
  };
  const double deg = std::numbers::pi / 180;
  const Eigen::Matrix3d expected = rz(75 * deg) * ry(-20 * deg) * rx(30 * deg);
  EXPECT_LT((chain.world_T_base().linear() - expected).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_TRUE(chain.world_T_base().translation() == Eigen::Vector3d(0.5, -0.25, 1.0));
  EXPECT_LT((chain.flange_T_tool().linear() - ry(std::numbers::pi / 2)).cwiseAbs().maxCoeff(),
            1e-15);
  EXPECT_NEAR(chain.joint(0).alpha, std::numbers::pi / 4, 1e-15);
  EXPECT_NEAR(chain.joint(0).theta_offset, 10 * deg, 1e-15);
}

TEST_F(RobotDescriptionFiles, ErrorsNameTheFileAndTheField) {
  const std::string file = (dir_ / "puma560.yaml").string();
  struct Case {
    std::string text, expected;
  };
  const Case cases[] = {
      {withJoints("{a: abc, alpha: 0, d: 0, limits: [-90, 90]}"),
       "puma560.yaml: joints[2].a: expected a number, got 'abc' (line 5"},
      {withJoints("{a: 0.1, alpha: [1], d: 0, limits: [-90, 90]}"),
       "joints[2].alpha: expected a number, got a sequence"},
      {withJoints("{a: 0.1, alpha: 0, limits: [-90, 90]}"), "joints[2].d: missing"},
      {withJoints("{a: 0.1, alpha: 0, d: 0, limits: [-90]}"),
       "joints[2].limits: expected a sequence of 2 numbers, got 1 entries"},
      {withJoints("{a: 0.1, alpha: 0, d: 0, limits: [90, -90]}"),
       "joints[2].limits: minimum 90 deg exceeds maximum -90 deg"},
      {withJoints("{a: 0.1, alpha: 0, d: .nan, limits: [-90, 90]}"),
       "joints[2].d: expected a finite number, got '.nan'"},
      {withJoints("{a: 0.1, alpa: 0, d: 0, limits: [-90, 90]}"),
       "joints[2].alpa: unknown field (expected one of: name, type, a, alpha, d, offset, limits)"},
      {withJoints("{type: prismatic, a: 0.1, alpha: 0, d: 0, limits: [-90, 90]}"),
       "joints[2].type: expected 'revolute', got 'prismatic'"},
      {withJoints("{a: 0.1, alpha: 0, d: 0, limits: [-90, 90], offset: }"),
       "joints[2].offset: expected a number, got nothing"},
      {"joints: []\n", "convention: missing"},
      {"convention: modified_dh\njoints: []\n", "convention: expected 'standard_dh'"},
      {"convention: standard_dh\njoints: []\n", "joints: expected a non-empty sequence"},
      {"convention: standard_dh\n", "joints: missing"},
      {"convention: standard_dh\nbase: {translation: [0, 0], rpy: [0, 0, 0]}\njoints: [" +
           std::string(kJoint) + "]\n",
       "base.translation: expected a sequence of 3 numbers, got 2 entries"},
      {"convention: standard_dh\ntool: {rpy: [0, 0, x]}\njoints: [" + std::string(kJoint) + "]\n",
       "tool.translation: missing"},
      {"convention: standard_dh\nbase: {translation: [0, 0, 0], rpy: [0, 0, x]}\njoints: [" +
           std::string(kJoint) + "]\n",
       "base.rpy[2]: expected a number, got 'x'"},
      {"convention: standard_dh\npedestal: 0.6\njoints: [" + std::string(kJoint) + "]\n",
       "pedestal: unknown field"},
      {"- just\n- a list\n", "expected a mapping, got a sequence"},
      {"", "expected a mapping, got nothing"},
      {"convention: standard_dh\njoints: [ {a: 0.1\n", "invalid YAML"},
  };
  for (const Case& c : cases) {
    const std::string message = errorOf(c.text);
    EXPECT_THAT(message, HasSubstr(c.expected)) << "input:\n" << c.text;
    EXPECT_EQ(message.rfind(file + ": ", 0), 0u) << message;
  }
}

TEST_F(RobotDescriptionFiles, UnreadableFilesAreErrorsToo) {
  EXPECT_THAT(
      srps::test::thrownMessage<RobotDescriptionError>([&] { loadDhChain(dir_ / "absent.yaml"); }),
      HasSubstr("absent.yaml: cannot open"));
  EXPECT_THROW(loadDhChain(dir_), RobotDescriptionError);
}

}  // namespace
}  // namespace srps::modeling
