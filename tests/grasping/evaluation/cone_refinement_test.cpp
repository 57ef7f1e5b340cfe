#include "grasping/evaluation/cone_refinement.hpp"

#include "grasping/evaluation/detail/contact_wrenches.hpp"
#include "grasping/evaluation/detail/friction_cone.hpp"
#include "grasping/evaluation/grasp_quality.hpp"

#include "tests/grasping/reference_grasps.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace srps::grasping {
namespace {

using test::equatorGrasp;

// Contacts at random points of the unit sphere, pushing towards its centre, with μ in [0.3, 1]
// and the centre of mass somewhat off the centre.
Grasp randomGraspOf(std::mt19937& random, int contacts) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> mu(0.3, 1.0), offset(-0.2, 0.2);
  Grasp grasp;
  for (int i = 0; i < contacts; ++i) {
    const Eigen::Vector3d p =
        Eigen::Vector3d(normal(random), normal(random), normal(random)).normalized();
    grasp.contacts.push_back({p, -p, mu(random)});
  }
  grasp.centre_of_mass = Eigen::Vector3d(offset(random), offset(random), offset(random));
  return grasp;
}

// The true cones' support function, written here independently of the code under test: a unit
// force f at contact i has the wrench w = (f, λ r × f), so d·w = g·f with g = d_f + λ d_τ × r,
// and the largest g·f over the unit forces on the cone's boundary circle is
// (g·n + μ |g − (g·n) n|) / √(1 + μ²). L1 takes the largest contact, L∞ adds the positive ones.
// Every unit d gives an upper bound h(d) ≥ ε (the ball of radius ε lies in the half-space).
double trueSupport(const Grasp& grasp, const Wrench& d, WrenchSpaceKind space) {
  const double lambda = torqueScale(grasp);
  double l1 = -std::numeric_limits<double>::infinity(), linf = 0.0;
  for (const Contact& c : grasp.contacts) {
    const Eigen::Vector3d r = c.position - grasp.centre_of_mass;
    const Eigen::Vector3d g = d.head<3>() + lambda * d.tail<3>().cross(r);
    const double along = g.dot(c.normal);
    const double h = (along + c.mu * (g - along * c.normal).norm()) / std::sqrt(1.0 + c.mu * c.mu);
    l1 = std::max(l1, h);
    linf += std::max(0.0, h);
  }
  return space == WrenchSpaceKind::l1 ? l1 : linf;
}

Wrench randomDirection(std::mt19937& random) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Wrench d;
  for (int k = 0; k < 6; ++k) d[k] = normal(random);
  return d.normalized();
}

// ε of the linearised cones with m DESIGN.md primitives, by the one-call reference evaluator.
double inscribedEpsilon(const Grasp& grasp, int m, WrenchSpaceKind space) {
  return evaluateGraspOneCall(grasp, {m, space, false}).epsilon;
}

TEST(TrueConeEpsilon, LinfEquatorIsThreeFifths) {
  // By hand: λ = 1 and d = (0, 0, 1, 0, −2, 0)/√5. At the contact p = (cos a, sin a, 0),
  // d_τ × p = (0, 0, 2 cos a)/√5, so g = (0, 0, (1 + 2 cos a)/√5): 3/√5 at a = 0 and 0 at
  // a = ±120°. g is tangential (along z) at every contact, so contact 0 supports d with
  // μ|g|/√(1 + μ²) = (1/√5)(3/√5) = 3/5 at μ = 1/2 and the others with 0: L∞ adds them, ε ≤ 3/5.
  // From below, the m = 8 pyramid (it has the edges along ±z) already reaches 3/5.
  const Grasp grasp = equatorGrasp(0.5);
  Wrench d;
  d << 0.0, 0.0, 1.0, 0.0, -2.0, 0.0;
  d /= std::sqrt(5.0);
  EXPECT_NEAR(trueSupport(grasp, d, WrenchSpaceKind::linf), 0.6, 1e-15);
  EXPECT_NEAR(inscribedEpsilon(grasp, 8, WrenchSpaceKind::linf), 0.6, 1e-9);

  const ExactConeResult exact = exactConeEpsilon(grasp, WrenchSpaceKind::linf, 1e-6);
  ASSERT_EQ(exact.status, ExactConeStatus::converged) << exact.reason;
  EXPECT_TRUE(exact.force_closure);
  EXPECT_LE(exact.upper - exact.lower, 1e-6);
  EXPECT_LE(exact.lower, 0.6 + 1e-12);
  EXPECT_GE(exact.upper, 0.6 - 1e-12);
  EXPECT_NEAR(exact.epsilon, 0.6, 1e-6);
  ASSERT_EQ(exact.primitives.size(), 3u);
  for (int count : exact.primitives) EXPECT_GE(count, 3);
}

TEST(TrueConeEpsilon, L1EquatorAgreesWithAFinePyramid) {
  // The a-priori gap of an inscribed m-gon: it holds the concentric disc of radius cμ cos(π/m),
  // so in any unit direction each contact's support falls short by at most
  // cμ (1 − cos(π/m)) |g| ≤ cμ (1 − cos(π/m)) √(1 + λ²|r|²), the norm of f ↦ w(f); L1's ε inherits
  // the largest. (m = 720 would make this gap tiny, but one L1 hull then takes hours: its facet
  // count grows like m³, and m = 96 already takes seconds. m = 48 keeps the test fast.)
  const Grasp grasp = equatorGrasp(0.5);
  const int m = 48;
  const double fine = inscribedEpsilon(grasp, m, WrenchSpaceKind::l1);
  const double c_mu = 0.5 / std::sqrt(1.25);
  const double gap = c_mu * (1.0 - std::cos(std::numbers::pi / m)) * std::sqrt(2.0);

  const ExactConeResult exact = exactConeEpsilon(grasp, WrenchSpaceKind::l1, 1e-4);
  ASSERT_EQ(exact.status, ExactConeStatus::converged) << exact.reason;
  EXPECT_LE(exact.upper - exact.lower, 1e-4);
  EXPECT_GE(exact.upper, fine - 1e-12);  // the m = 48 value is a lower bound of the true ε
  EXPECT_LE(exact.lower, fine + gap + 1e-12);
  EXPECT_GT(exact.lower, fine);

  // Independent upper bounds: the support function in any direction.
  std::mt19937 random(7);
  for (int t = 0; t < 200; ++t) {
    const Wrench d = randomDirection(random);
    EXPECT_LE(exact.lower, trueSupport(grasp, d, WrenchSpaceKind::l1) + 1e-12);
  }
}

TEST(TrueConeEpsilon, TighterToleranceNarrowsTheSameInterval) {
  const Grasp grasp = equatorGrasp(0.5);
  const ExactConeResult coarse = exactConeEpsilon(grasp, WrenchSpaceKind::l1, 1e-2);
  const ExactConeResult fine = exactConeEpsilon(grasp, WrenchSpaceKind::l1, 1e-3);
  ASSERT_EQ(coarse.status, ExactConeStatus::converged) << coarse.reason;
  ASSERT_EQ(fine.status, ExactConeStatus::converged) << fine.reason;
  EXPECT_LE(coarse.upper - coarse.lower, 1e-2);
  EXPECT_LE(fine.upper - fine.lower, 1e-3);
  EXPECT_LE(fine.lower, coarse.upper + 1e-12);
  EXPECT_LE(coarse.lower, fine.upper + 1e-12);
  EXPECT_GE(fine.iterations, coarse.iterations);
}

TEST(EpsilonBracket, ContainsTheTrueConeEpsilonOnRandomGrasps) {
  std::mt19937 random(20240607);
  int closures = 0;
  for (int t = 0; t < 8; ++t) {
    const Grasp grasp = randomGraspOf(random, t % 2 == 0 ? 3 : 4);
    const ExactConeResult exact = exactConeEpsilon(grasp, WrenchSpaceKind::l1, 1e-6);
    ASSERT_TRUE(exact.status == ExactConeStatus::converged ||
                exact.status == ExactConeStatus::no_force_closure)
        << "grasp " << t << ": " << exact.reason;
    closures += exact.force_closure;
    if (exact.force_closure) {
      EXPECT_LE(exact.upper - exact.lower, 1e-6);
    }
    for (int m : {3, 4, 6, 8}) {
      const EpsilonBracket bracket = epsilonBracket(grasp, m, WrenchSpaceKind::l1);
      EXPECT_TRUE(bracket.reason.empty()) << bracket.reason;
      EXPECT_LE(bracket.lower, bracket.upper + 1e-12) << "grasp " << t << ", m = " << m;
      EXPECT_LE(bracket.lower, exact.upper + 1e-9) << "grasp " << t << ", m = " << m;
      EXPECT_LE(exact.lower, bracket.upper + 1e-9) << "grasp " << t << ", m = " << m;
      if (!bracket.upper_force_closure) {
        EXPECT_EQ(exact.epsilon, 0.0);
      }
      if (bracket.lower_force_closure) {
        EXPECT_TRUE(exact.force_closure);
      }
    }
    for (int s = 0; s < 50; ++s)
      EXPECT_LE(exact.lower,
                trueSupport(grasp, randomDirection(random), WrenchSpaceKind::l1) + 1e-12);
  }
  EXPECT_GE(closures, 3);  // the check must see force-closure grasps, not only ε = 0
}

TEST(EpsilonBracket, ContainsTheTrueConeEpsilonOnRandomGraspsLinf) {
  // L∞ hulls have (m + 1)^k points: three contacts and small m only.
  std::mt19937 random(7);
  int closures = 0, decided = 0;
  for (int t = 0; t < 6; ++t) {
    const Grasp grasp = randomGraspOf(random, 3);
    const ExactConeResult exact = exactConeEpsilon(grasp, WrenchSpaceKind::linf, 1e-2);
    ASSERT_TRUE(exact.status == ExactConeStatus::converged ||
                exact.status == ExactConeStatus::no_force_closure)
        << "grasp " << t << ": " << exact.reason;
    closures += exact.force_closure;
    for (int m : {3, 4}) {
      const EpsilonBracket bracket = epsilonBracket(grasp, m, WrenchSpaceKind::linf);
      if (m == 3 && !bracket.lower_force_closure && exact.force_closure) ++decided;
      EXPECT_LE(bracket.lower, bracket.upper + 1e-12);
      EXPECT_LE(bracket.lower, exact.upper + 1e-9) << "grasp " << t << ", m = " << m;
      EXPECT_LE(exact.lower, bracket.upper + 1e-9) << "grasp " << t << ", m = " << m;
    }
    for (int s = 0; s < 50; ++s)
      EXPECT_LE(exact.lower,
                trueSupport(grasp, randomDirection(random), WrenchSpaceKind::linf) + 1e-12);
  }
  EXPECT_GE(closures, 2);
  // Grasps whose coarse inscribed pyramid misses force closure while the upper bound has it:
  // the refinement had to decide them.
  EXPECT_GE(decided, 1);
}

TEST(EpsilonBracket, UnscaledCircumscribedGeneratorsAreLooseByTheNormalisation) {
  // The circumscribed generators as often written, n + (μ / cos(π/m)) u(θ_j), without
  // 1/√(1 + μ²), are the tight ones
  // scaled by √(1 + μ²) about the origin: a valid upper bound that never closes the gap.
  const Grasp grasp = equatorGrasp(0.5);
  const double lambda = torqueScale(grasp);
  for (int m : {8, 16}) {
    std::vector<std::vector<Wrench>> unscaled;
    for (const Contact& c : grasp.contacts) {
      std::vector<Wrench> own;
      for (const Eigen::Vector3d& f : FrictionCone(c.normal, c.mu).circumscribedForces(m))
        own.push_back(contactWrench(c.position, grasp.centre_of_mass, lambda, f));
      unscaled.push_back(own);
    }
    const double loose = evaluateWrenchesOneCall(unscaled, WrenchSpaceKind::l1, false).epsilon;
    const EpsilonBracket bracket = epsilonBracket(grasp, m, WrenchSpaceKind::l1);
    EXPECT_NEAR(loose, std::sqrt(1.25) * bracket.upper, 1e-9);
    EXPECT_GT(loose - bracket.lower, 0.1 * bracket.lower);
  }
  const EpsilonBracket m8 = epsilonBracket(grasp, 8, WrenchSpaceKind::l1);
  const EpsilonBracket m32 = epsilonBracket(grasp, 32, WrenchSpaceKind::l1);
  EXPECT_LT(m32.upper - m32.lower, 0.25 * (m8.upper - m8.lower));
}

TEST(TrueConeEpsilon, GrowsWithFriction) {
  // The linearised regression value at μ = 0.5, m = 8 (L1) lies below the true cone's.
  EXPECT_NEAR(inscribedEpsilon(equatorGrasp(0.5), 8, WrenchSpaceKind::l1), 0.246795, 5e-7);
  double previous_upper = 0.0;
  for (double mu : {0.3, 0.5, 0.8}) {
    const ExactConeResult exact = exactConeEpsilon(equatorGrasp(mu), WrenchSpaceKind::l1, 1e-3);
    ASSERT_EQ(exact.status, ExactConeStatus::converged) << "mu = " << mu << ": " << exact.reason;
    EXPECT_GT(exact.lower, previous_upper) << "mu = " << mu;
    if (mu == 0.5) {
      EXPECT_GT(exact.lower, 0.246795);
    }
    previous_upper = exact.upper;
  }
}

TEST(TrueConeEpsilon, DoublingTheInscribedPyramidApproachesItFromBelow) {
  // Only doubling nests the pyramids (the m-gon's vertices are among the 2m-gon's), so only
  // then can ε not decrease; going from m to a non-multiple may lose vertices the weakest
  // facet needed.
  const Grasp grasp = equatorGrasp(0.5);
  const ExactConeResult l1 = exactConeEpsilon(grasp, WrenchSpaceKind::l1, 1e-3);
  ASSERT_EQ(l1.status, ExactConeStatus::converged) << l1.reason;
  double previous = 0.0;
  for (int m : {4, 8, 16, 32}) {
    const double eps = inscribedEpsilon(grasp, m, WrenchSpaceKind::l1);
    EXPECT_GE(eps, previous - 1e-12) << "m = " << m;
    EXPECT_LE(eps, l1.upper + 1e-12) << "m = " << m;
    previous = eps;
  }
  EXPECT_GT(previous, l1.lower - 2e-3);  // m = 32 is close to the true cone from below

  // L∞: the true value is 3/5 (LinfEquatorIsThreeFifths), reached at m = 8.
  previous = 0.0;
  for (int m : {2, 4, 8}) {
    const double eps = inscribedEpsilon(grasp, m, WrenchSpaceKind::linf);
    EXPECT_GE(eps, previous - 1e-12) << "m = " << m;
    EXPECT_LE(eps, 0.6 + 1e-12) << "m = " << m;
    previous = eps;
  }
  EXPECT_LT(inscribedEpsilon(grasp, 4, WrenchSpaceKind::linf), 0.6 - 1e-3);
}

TEST(TrueConeEpsilon, TwoAntipodalContactsNeverForceClosure) {
  // Nothing resists a torque about the line through the two contacts, whatever the friction.
  Grasp grasp;
  grasp.contacts = {{{1, 0, 0}, {-1, 0, 0}, 0.8}, {{-1, 0, 0}, {1, 0, 0}, 0.8}};
  for (WrenchSpaceKind space : {WrenchSpaceKind::l1, WrenchSpaceKind::linf}) {
    const ExactConeResult exact = exactConeEpsilon(grasp, space);
    EXPECT_EQ(exact.status, ExactConeStatus::no_force_closure) << exact.reason;
    EXPECT_FALSE(exact.force_closure);
    EXPECT_EQ(exact.epsilon, 0.0);
    EXPECT_EQ(exact.upper, 0.0);
    EXPECT_EQ(exact.iterations, 1);
    const EpsilonBracket bracket = epsilonBracket(grasp, 8, space);
    EXPECT_FALSE(bracket.upper_force_closure);
    EXPECT_EQ(bracket.lower, 0.0);
    EXPECT_EQ(bracket.upper, 0.0);
  }
}

TEST(TrueConeEpsilon, CapsReportTheBoundsReached) {
  ConeRefinementOptions options;
  options.tolerance = 1e-9;
  options.max_iterations = 2;
  const ExactConeResult exact = exactConeEpsilon(equatorGrasp(0.5), WrenchSpaceKind::l1, options);
  EXPECT_EQ(exact.status, ExactConeStatus::not_converged);
  EXPECT_FALSE(exact.reason.empty());
  EXPECT_EQ(exact.iterations, 2);
  EXPECT_TRUE(exact.force_closure);
  EXPECT_GT(exact.lower, 0.2);
  EXPECT_LT(exact.upper, 0.3);
  EXPECT_LE(exact.lower, exact.epsilon);
  EXPECT_LE(exact.epsilon, exact.upper);
}

TEST(TrueConeEpsilon, DegenerateGraspsAreReportedNotThrown) {
  Grasp none;
  Grasp zero = equatorGrasp(0.5);
  zero.contacts[1].normal = Eigen::Vector3d::Zero();
  Grasp nan = equatorGrasp(0.5);
  nan.contacts[2].mu = std::numeric_limits<double>::quiet_NaN();
  for (const Grasp& grasp : {none, zero, nan}) {
    for (WrenchSpaceKind space : {WrenchSpaceKind::l1, WrenchSpaceKind::linf}) {
      ExactConeResult exact;
      EXPECT_NO_THROW(exact = exactConeEpsilon(grasp, space));
      EXPECT_EQ(exact.status, ExactConeStatus::degenerate);
      EXPECT_FALSE(exact.reason.empty());
      EXPECT_EQ(exact.epsilon, 0.0);
      EpsilonBracket bracket;
      EXPECT_NO_THROW(bracket = epsilonBracket(grasp, 6, space));
      EXPECT_FALSE(bracket.reason.empty());
      EXPECT_FALSE(bracket.upper_force_closure);
    }
  }
  EXPECT_NE(exactConeEpsilon(zero, WrenchSpaceKind::l1).reason.find("contact 1"),
            std::string::npos);

  // Frictionless contacts push along their normals only: every wrench lies in a 3-D subspace.
  const ExactConeResult frictionless = exactConeEpsilon(equatorGrasp(0.0), WrenchSpaceKind::l1);
  EXPECT_EQ(frictionless.status, ExactConeStatus::no_force_closure) << frictionless.reason;
  EXPECT_EQ(frictionless.epsilon, 0.0);
  EXPECT_NO_THROW(epsilonBracket(equatorGrasp(0.0), 4, WrenchSpaceKind::l1));
}

}  // namespace
}  // namespace srps::grasping
