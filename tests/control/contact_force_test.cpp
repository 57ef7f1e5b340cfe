// Eq. (2) and the holding condition against values worked out by hand.
#include "control/contact_force.hpp"
#include "control/holding.hpp"
#include "modeling/geometry/primitive_meshes.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace srps::control {
namespace {

TEST(ContactForce, EquationTwoAtRestIsStiffnessTimesRootDepthIntoTheSurface) {
  // |p| = 0.1 mm: √|p| = 0.01; Kc = 2000 → 20 N along −s.
  const Eigen::Vector3d s(0.0, 0.0, 1.0);
  const Eigen::Vector3d force =
      contactForce(Eigen::Vector3d(0.0, 0.0, -1e-4), s, 0.0, {2000.0, 50.0});
  EXPECT_NEAR(force.x(), 0.0, 1e-12);
  EXPECT_NEAR(force.y(), 0.0, 1e-12);
  EXPECT_NEAR(force.z(), -20.0, 1e-9);
}

TEST(ContactForce, DampingAddsBcTimesTheRateAndNeverPulls) {
  // |p| = 0.25 mm (√ = 0.015 81...), dp/dt = 0.02 m/s, Bc = 100: (400 + 2)·√0.00025 = 6.3561...
  const Eigen::Vector3d s = Eigen::Vector3d(1.0, 1.0, 0.0).normalized();
  const Eigen::Vector3d f = contactForce(-2.5e-4 * s, s, 0.02, {400.0, 100.0});
  EXPECT_NEAR(f.norm(), 402.0 * std::sqrt(2.5e-4), 1e-12);
  EXPECT_NEAR(f.dot(s), -402.0 * std::sqrt(2.5e-4), 1e-12);
  // Withdrawing at 5 m/s: 400 − 500 < 0, so no force at all.
  EXPECT_EQ(contactForce(-2.5e-4 * s, s, -5.0, {400.0, 100.0}).norm(), 0.0);
}

TEST(ContactForce, FingertipOnABoxFaceUsesItsPenetration) {
  const modeling::ContactSurface surface(
      modeling::makeBox(Eigen::Vector3d(-0.05, -0.05, 0.0), Eigen::Vector3d(0.05, 0.05, 0.1)));
  // A 12 mm tip whose centre is 11.9 mm above the top face: 0.1 mm deep.
  const auto touched =
      fingertipForce(surface, {Eigen::Vector3d(0.01, 0.02, 0.1119), 0.012}, {2000.0, 0.0});
  ASSERT_TRUE(touched);
  EXPECT_NEAR(touched->contact.depth, 1e-4, 1e-12);
  EXPECT_NEAR(touched->force.z(), -20.0, 1e-6);
  EXPECT_NEAR(touched->force.head<2>().norm(), 0.0, 1e-9);
  // 0.1 mm above the face: no contact.
  EXPECT_FALSE(fingertipForce(surface, {Eigen::Vector3d(0.0, 0.0, 0.1121), 0.012}, {2000.0, 0.0}));
  // With a rate from the previous depth: (2000 + 100 · (1e-4 − 0) / 0.01) · 0.01 = 20.01 N.
  const auto moving = fingertipForce(surface, {Eigen::Vector3d(0.0, 0.0, 0.1119), 0.012},
                                     {2000.0, 100.0}, 0.0, 0.01);
  ASSERT_TRUE(moving);
  EXPECT_NEAR(moving->force.z(), -(2000.0 + 1.0) * 0.01, 1e-6);
}

TEST(Holding, TwoOpposedFingersHoldWhileFrictionSuffices) {
  // 10 N squeezing along x at (±0.025, 0, 0), the centre of gravity between them, μ 0.5: each
  // contact can carry 5 N of friction. 0.5 kg weighs 4.905 N: 2.4525 N each, ratio 0.4905.
  const std::vector<HoldingContact> contacts{{{0.025, 0.0, 0.0}, {-10.0, 0.0, 0.0}, 0.5},
                                             {{-0.025, 0.0, 0.0}, {10.0, 0.0, 0.0}, 0.5}};
  const HoldingResult light = checkHolding(contacts, Eigen::Vector3d::Zero(), 0.5);
  EXPECT_TRUE(light.holds) << light.reason;
  EXPECT_NEAR(light.friction_ratio, 0.4905, 1e-9);
  // 1.2 kg needs 5.886 N per contact: outside the cones.
  const HoldingResult heavy = checkHolding(contacts, Eigen::Vector3d::Zero(), 1.2);
  EXPECT_FALSE(heavy.holds);
  EXPECT_NEAR(heavy.friction_ratio, 1.2 * 9.81 / 2.0 / 5.0, 1e-9);
}

TEST(Holding, UnbalancedPushOrATorqueTwoPointsCannotResistIsNotHolding) {
  // One finger alone pushes the object away.
  EXPECT_FALSE(
      checkHolding({{{0.025, 0.0, 0.0}, {-10.0, 0.0, 0.0}, 0.5}}, Eigen::Vector3d::Zero(), 0.1)
          .holds);
  // Two opposed fingers with the weight 30 mm off their line: the torque about the line
  // cannot come from point contacts.
  const std::vector<HoldingContact> contacts{{{0.025, 0.0, 0.0}, {-10.0, 0.0, 0.0}, 0.5},
                                             {{-0.025, 0.0, 0.0}, {10.0, 0.0, 0.0}, 0.5}};
  const HoldingResult off = checkHolding(contacts, Eigen::Vector3d(0.0, 0.03, 0.0), 0.1);
  EXPECT_FALSE(off.holds);
  EXPECT_GT(off.residual, 1e-3);
  EXPECT_FALSE(checkHolding({}, Eigen::Vector3d::Zero(), 0.1).holds);
}

}  // namespace
}  // namespace srps::control

namespace srps::control {
namespace {

// A 1 kg bar along y of radius 30 mm, its centre of gravity on its axis at the origin, μ 0.5:
// two fingertips squeeze it at (±30, 0, 0) mm with 3 N each, and two rigid phalanges touch it
// from below at 60° either side of the bottom, pushing along their normals (0.866 up).
std::vector<HoldingContact> barInAPowerGrasp(double phalanx_limit) {
  constexpr double r = 0.03;
  std::vector<HoldingContact> contacts{{{r, 0.0, 0.0}, {-3.0, 0.0, 0.0}, 0.5},
                                       {{-r, 0.0, 0.0}, {3.0, 0.0, 0.0}, 0.5}};
  for (const double angle : {-std::numbers::pi / 3.0, -2.0 * std::numbers::pi / 3.0}) {
    HoldingContact phalanx;
    phalanx.point = r * Eigen::Vector3d(std::cos(angle), 0.0, std::sin(angle));
    phalanx.normal = -phalanx.point.normalized();
    phalanx.mu = 0.5;
    phalanx.rigid = true;
    phalanx.max_normal_force = phalanx_limit;
    contacts.push_back(phalanx);
  }
  return contacts;
}

TEST(Holding, APowerGraspHoldsByItsPhalangesWhatTheFingertipsCannot) {
  std::vector<HoldingContact> tips = barInAPowerGrasp(10.0);
  tips.resize(2);
  // The fingertips' friction lifts at most μ·(3 + 3) = 3 N of the 9.81 N.
  EXPECT_FALSE(checkHolding(tips, Eigen::Vector3d::Zero(), 1.0).holds);
  // The phalanges need 9.81 / (2 · sin 60°) = 5.66 N each without friction, within 10 N.
  const HoldingResult held = checkHolding(barInAPowerGrasp(10.0), Eigen::Vector3d::Zero(), 1.0);
  EXPECT_TRUE(held.holds) << held.reason;
  EXPECT_TRUE(held.needs_rigid_contacts);
  EXPECT_LE(held.friction_ratio, 1.0 + 1e-9);  // the pyramid's edges lie on the cone
  // At 2 N each they lift at most 2 · 2 · (sin 60° + μ cos 60°) = 4.46 N, the fingertips 3 N:
  // 7.46 N < 9.81 N.
  const HoldingResult weak = checkHolding(barInAPowerGrasp(2.0), Eigen::Vector3d::Zero(), 1.0);
  EXPECT_FALSE(weak.holds);
  EXPECT_FALSE(weak.needs_rigid_contacts);
  EXPECT_THAT(weak.reason, ::testing::HasSubstr("phalanges and palm included"));
}

TEST(Holding, ThePalmUnderAnObjectCarriesItAlone) {
  // A palm face (unbounded: the arm holds it) under the centre of gravity, frictionless.
  HoldingContact palm;
  palm.point = Eigen::Vector3d(0.0, 0.0, -0.03);
  palm.normal = Eigen::Vector3d::UnitZ();
  palm.mu = 0.0;
  palm.rigid = true;
  palm.max_normal_force = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(checkHolding({palm}, Eigen::Vector3d::Zero(), 2.0).holds);
  // 10 mm to the side of the centre of gravity it cannot resist the weight's torque.
  palm.point.x() = 0.01;
  EXPECT_FALSE(checkHolding({palm}, Eigen::Vector3d::Zero(), 2.0).holds);
}

}  // namespace
}  // namespace srps::control
