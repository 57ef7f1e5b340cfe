// evaluateGrasp as a planner calls it: whatever the grasp, the automatic method must agree with
// the one-call reference and never throw.
#include "grasping/evaluation/grasp_evaluator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace srps::grasping {
namespace {

// Random grasps of every kind a planner or a hand-written file can produce, degenerate ones
// included.
Grasp randomGraspOfKind(std::mt19937& rng, int kind) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), mu(0.0, 1.2);
  std::normal_distribution<double> g;
  auto unit = [&]() { return Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized(); };
  Grasp grasp;
  const int contacts = kind == 0 ? 1 + static_cast<int>(rng() % 5) : 3;
  for (int i = 0; i < contacts; ++i) {
    const Eigen::Vector3d p = unit();
    grasp.contacts.push_back({p, kind == 1 ? unit() : Eigen::Vector3d(-p), mu(rng)});
  }
  switch (kind) {
    case 2:
      grasp.contacts[1] = grasp.contacts[0];
      break;  // coincident
    case 3:
      grasp.contacts[2].normal = Eigen::Vector3d::Zero();
      break;  // zero normal
    case 4:
      for (auto& c : grasp.contacts) c.mu = 0.0;
      break;  // frictionless
    case 5:
      grasp.contacts[0].position.x() = std::numeric_limits<double>::quiet_NaN();
      break;
    case 6:
      for (auto& c : grasp.contacts) c.position.z() = 0.0, c.normal.z() = 0.0, c.normal.normalize();
      break;  // coplanar
    case 7:
      grasp.contacts.resize(1);
      break;  // one contact
    default:
      break;
  }
  grasp.centre_of_mass = 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  return grasp;
}

void expectSame(const GraspQuality& fast, const GraspQuality& reference, const std::string& what) {
  EXPECT_EQ(fast.force_closure, reference.force_closure) << what;
  EXPECT_NEAR(fast.epsilon, reference.epsilon, std::max(1e-12, 1e-9 * reference.epsilon)) << what;
  EXPECT_EQ(fast.degenerate.empty(), reference.degenerate.empty())
      << what << ": " << fast.degenerate << " / " << reference.degenerate;
}

TEST(GraspEvaluator, AutomaticEqualsOneCallOnTenThousandGraspsOfEveryKind) {
  std::mt19937 rng(2026);
  int force_closure = 0;
  for (int i = 0; i < 10000; ++i) {
    Grasp grasp = randomGraspOfKind(rng, i % 8);
    // The one-call reference costs 0.1 ms at m = 4, 1.2 ms at m = 8 and, for L∞ ((m+1)^k sums),
    // 5 ms at m = 3: a mix that keeps the battery to seconds.
    const bool linf = i % 20 == 0;
    const EvaluationOptions options{linf ? 3 : (i % 10 == 1 ? 8 : 4),
                                    linf ? WrenchSpaceKind::linf : WrenchSpaceKind::l1, false};
    if (linf && grasp.contacts.size() > 3) grasp.contacts.resize(3);  // 4^5 sums would cost 0.3 s
    const GraspQuality fast = evaluateGrasp(grasp, options);
    const GraspQuality reference = evaluateGrasp(grasp, options, EpsilonMethod::one_call);
    expectSame(fast, reference, "grasp " + std::to_string(i) + " kind " + std::to_string(i % 8));
    force_closure += reference.force_closure;
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(force_closure, 500);  // the battery is not all degenerate
}

TEST(GraspEvaluator, HullMeasuresComeWithTheSameEpsilon) {
  std::mt19937 rng(7);
  for (int i = 0; i < 50; ++i) {
    const Grasp grasp = randomGraspOfKind(rng, 0);
    const GraspQuality full = evaluateGrasp(grasp, {8, WrenchSpaceKind::l1, true});
    const GraspQuality quick = evaluateGrasp(grasp, {8, WrenchSpaceKind::l1, false});
    expectSame(quick, full, "grasp " + std::to_string(i));
    if (full.degenerate.empty()) {
      EXPECT_GT(full.facets, 0u);
    }
  }
}

TEST(GraspEvaluator, EpsilonGrowsWithFriction) {
  double last = 0.0;
  for (const double mu : {0.1, 0.2, 0.4, 0.8, 1.6}) {
    Grasp grasp;
    for (int i = 0; i < 3; ++i) {
      const double a = 2.0 * std::numbers::pi * i / 3.0;
      const Eigen::Vector3d p(std::cos(a), std::sin(a), 0.0);
      grasp.contacts.push_back({p, -p, mu});
    }
    const GraspQuality q = evaluateGrasp(grasp, {});
    EXPECT_GT(q.epsilon, last) << "mu " << mu;
    last = q.epsilon;
  }
}

}  // namespace
}  // namespace srps::grasping

namespace srps::grasping {
namespace {

// Two contacts on each face of the cube [−0.5, 0.5]³, off the face's centre so that each pair
// resists a turn about a different axis (+x face about z, −x about y, +y about x, −y about z,
// +z about y, −z about x), each pushing along the inward normal: every force and every torque
// of both signs is resisted without friction.
Grasp cubeHeldByTwelve(double mu) {
  Grasp grasp;
  const auto add = [&](Eigen::Vector3d p, Eigen::Vector3d inward) {
    grasp.contacts.push_back({p, inward, mu});
  };
  for (const double s : {-0.25, 0.25}) {
    add({0.5, s, 0.0}, -Eigen::Vector3d::UnitX());
    add({-0.5, 0.0, s}, Eigen::Vector3d::UnitX());
    add({0.0, 0.5, s}, -Eigen::Vector3d::UnitY());
    add({s, -0.5, 0.0}, Eigen::Vector3d::UnitY());
    add({s, 0.0, 0.5}, -Eigen::Vector3d::UnitZ());
    add({0.0, s, -0.5}, Eigen::Vector3d::UnitZ());
  }
  return grasp;
}

// The least of max_i u·w_i over `samples` random unit directions u: no less than ε for a hull
// holding the origin (its support function is at least ε in every direction), and ≤ 0 in some
// direction when it does not.
double leastSupport(const Grasp& grasp, int samples) {
  double reach = 0.0;
  for (const Contact& c : grasp.contacts)
    reach = std::max(reach, (c.position - grasp.centre_of_mass).norm());
  std::vector<Eigen::Matrix<double, 6, 1>> wrenches;
  for (const Contact& c : grasp.contacts) {
    Eigen::Matrix<double, 6, 1> w;
    w << c.normal, (c.position - grasp.centre_of_mass).cross(c.normal) / reach;
    wrenches.push_back(w);
  }
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  double least = std::numeric_limits<double>::infinity();
  for (int k = 0; k < samples; ++k) {
    Eigen::Matrix<double, 6, 1> u;
    for (int i = 0; i < 6; ++i) u[i] = g(rng);
    u.normalize();
    double support = -std::numeric_limits<double>::infinity();
    for (const auto& w : wrenches) support = std::max(support, u.dot(w));
    least = std::min(least, support);
  }
  return least;
}

TEST(FormClosure, TwelveFrictionlessContactsHoldACube) {
  const GraspQuality form = evaluateFormClosure(cubeHeldByTwelve(0.5));  // μ is ignored
  ASSERT_TRUE(form.force_closure);
  EXPECT_GT(form.epsilon, 0.01);
  EXPECT_LE(form.epsilon, leastSupport(cubeHeldByTwelve(0.0), 20000) + 1e-12);
  // The frictional evaluation tends to it as μ → 0 (eight nearly equal wrenches per contact).
  EvaluationOptions options;
  options.hull_measures = false;
  const GraspQuality nearly = evaluateGrasp(cubeHeldByTwelve(1e-9), options);
  EXPECT_NEAR(nearly.epsilon, form.epsilon, 1e-7);
}

TEST(FormClosure, WithoutTheTopAndBottomContactsNothingResistsALift) {
  Grasp grasp = cubeHeldByTwelve(0.5);
  std::erase_if(grasp.contacts, [](const Contact& c) { return std::abs(c.normal.z()) > 0.5; });
  ASSERT_EQ(grasp.contacts.size(), 8u);
  EXPECT_FALSE(evaluateFormClosure(grasp).force_closure);
  EXPECT_EQ(evaluateFormClosure(grasp).epsilon, 0.0);
}

TEST(FormClosure, SixContactsAreNeverEnoughButHoldWithFriction) {
  Grasp grasp;
  for (int axis = 0; axis < 3; ++axis)
    for (const double side : {-0.5, 0.5}) {
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      p[axis] = side;
      grasp.contacts.push_back({p, -p.normalized(), 0.5});
    }
  EXPECT_TRUE(evaluateGrasp(grasp, {}).force_closure);
  EXPECT_FALSE(evaluateFormClosure(grasp).force_closure);
}

}  // namespace
}  // namespace srps::grasping
