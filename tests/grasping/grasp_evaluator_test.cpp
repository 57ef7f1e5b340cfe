// evaluateGrasp as a planner calls it: whatever the grasp, the automatic method must agree with
// the one-call reference and never throw.
#include "grasping/grasp_evaluator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace srps::grasping {
namespace {

// Random grasps of every kind a planner or a hand-written file can produce, degenerate ones
// included.
Grasp randomGrasp(std::mt19937& rng, int kind) {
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
    case 2: grasp.contacts[1] = grasp.contacts[0]; break;                          // coincident
    case 3: grasp.contacts[2].normal = Eigen::Vector3d::Zero(); break;              // zero normal
    case 4: for (auto& c : grasp.contacts) c.mu = 0.0; break;                       // frictionless
    case 5: grasp.contacts[0].position.x() = std::numeric_limits<double>::quiet_NaN(); break;
    case 6: for (auto& c : grasp.contacts) c.position.z() = 0.0, c.normal.z() = 0.0, c.normal.normalize(); break;  // coplanar
    case 7: grasp.contacts.resize(1); break;                                        // one contact
    default: break;
  }
  grasp.centre_of_mass = 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  return grasp;
}

void expectSame(const GraspQuality& fast, const GraspQuality& reference, const std::string& what) {
  EXPECT_EQ(fast.force_closure, reference.force_closure) << what;
  EXPECT_NEAR(fast.epsilon, reference.epsilon, std::max(1e-12, 1e-9 * reference.epsilon)) << what;
  EXPECT_EQ(fast.degenerate.empty(), reference.degenerate.empty()) << what << ": " << fast.degenerate << " / " << reference.degenerate;
}

TEST(GraspEvaluator, AutomaticEqualsOneCallOnTenThousandGraspsOfEveryKind) {
  std::mt19937 rng(2026);
  int force_closure = 0;
  for (int i = 0; i < 10000; ++i) {
    Grasp grasp = randomGrasp(rng, i % 8);
    // The one-call reference costs 0.1 ms at m = 4, 1.2 ms at m = 8 and, for L∞ ((m+1)^k sums),
    // 5 ms at m = 3: a mix that keeps the battery to seconds.
    const bool linf = i % 20 == 0;
    const EvaluationOptions options{linf ? 3 : (i % 10 == 1 ? 8 : 4), linf ? WrenchSpaceKind::linf : WrenchSpaceKind::l1,
                                    false};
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
    const Grasp grasp = randomGrasp(rng, 0);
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
