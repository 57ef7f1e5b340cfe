#include "grasping/evaluation/detail/linf_incremental.hpp"

#include "grasping/evaluation/detail/contact_wrenches.hpp"
#include "grasping/evaluation/grasp_quality.hpp"

#include "tests/grasping/reference_grasps.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace srps::grasping {
namespace {

using Primitive = std::vector<std::vector<Wrench>>;

using test::equatorGrasp;

Primitive primitiveOf(const Grasp& grasp, int m) {
  return primitiveWrenches(grasp, m, torqueScale(grasp));
}

// The grasps the comparison runs over, all from one fixed seed.
class RandomGrasps {
 public:
  explicit RandomGrasps(unsigned seed) : rng_(seed) {}

  Eigen::Vector3d unitVector() {
    Eigen::Vector3d v;
    do v = Eigen::Vector3d(normal_(rng_), normal_(rng_), normal_(rng_));
    while (v.norm() < 1e-6);
    return v.normalized();
  }
  double uniform(double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(rng_);
  }
  // μ in [0, 1.2], exactly 0 now and then (all of a contact's wrenches then coincide).
  double mu() { return uniform(0.0, 1.0) < 0.08 ? 0.0 : uniform(0.0, 1.2); }

  // Contacts on a sphere about the centre of mass with inward normals: mostly force closure.
  Grasp onSphere(int contacts) {
    Grasp grasp;
    const double radius = uniform(0.2, 2.0);
    for (int i = 0; i < contacts; ++i) {
      const Eigen::Vector3d p = unitVector();
      grasp.contacts.push_back({radius * p, -p, uniform(0.15, 1.2)});
    }
    return grasp;
  }

  // Contacts spread evenly round a great circle of a randomly turned sphere, then jittered, with
  // normals near the inward ones: the grasps a planner proposes, nearly all force closure.
  Grasp spread(int contacts) {
    Grasp grasp;
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(uniform(0, std::numbers::pi), unitVector()));
    const double radius = uniform(0.2, 2.0);
    for (int i = 0; i < contacts; ++i) {
      const double a = 2.0 * std::numbers::pi * i / contacts + uniform(-0.4, 0.4);
      const Eigen::Vector3d p =
          turn * Eigen::Vector3d(std::cos(a), std::sin(a), uniform(-0.4, 0.4)).normalized();
      const Eigen::Vector3d n = (-p + 0.3 * uniform(0, 1) * unitVector()).normalized();
      grasp.contacts.push_back({radius * p, n, uniform(0.2, 1.2)});
    }
    return grasp;
  }

  // Anywhere, pushing anywhere, with any μ; sometimes a given λ and an offset centre of mass.
  Grasp anywhere(int contacts) {
    Grasp grasp;
    for (int i = 0; i < contacts; ++i)
      grasp.contacts.push_back(
          {Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)), unitVector(), mu()});
    if (uniform(0, 1) < 0.3)
      grasp.centre_of_mass = Eigen::Vector3d(uniform(-0.3, 0.3), uniform(-0.3, 0.3), 0.0);
    if (uniform(0, 1) < 0.3) grasp.lambda = uniform(0.2, 5.0);
    return grasp;
  }

  // Two contacts at the same point, with the same or another normal: many sums coincide.
  Grasp coincident(int contacts) {
    Grasp grasp = uniform(0, 1) < 0.5 ? onSphere(contacts) : anywhere(contacts);
    grasp.contacts[1].position = grasp.contacts[0].position;
    if (uniform(0, 1) < 0.5) grasp.contacts[1].normal = grasp.contacts[0].normal;
    return grasp;
  }

  Grasp any(int contacts) {
    const double pick = uniform(0, 1);
    if (pick < 0.35) return spread(contacts);
    if (pick < 0.6) return onSphere(contacts);
    if (pick < 0.85) return anywhere(contacts);
    return coincident(contacts);
  }

 private:
  std::mt19937 rng_;
  std::normal_distribution<double> normal_;
};

struct Tally {
  int compared = 0;
  int force_closure = 0;
  int flat = 0;
};

// The reference: one Qhull call on all (m+1)^k sums.
void expectMatchesOneCall(const Primitive& primitive, const std::string& label, Tally& tally) {
  const GraspQuality reference = evaluateWrenchesOneCall(primitive, WrenchSpaceKind::linf, false);
  const std::optional<EpsilonResult> fast = linfIncrementalEpsilon(primitive);
  ++tally.compared;
  if (!reference.degenerate.empty()) {
    // Sums that do not span R⁶ are left to the one-call hull, which reports why.
    ++tally.flat;
    EXPECT_FALSE(fast.has_value()) << label << ": " << reference.degenerate;
    return;
  }
  ASSERT_TRUE(fast.has_value()) << label << ": a full-dimensional wrench space was refused";
  EXPECT_EQ(fast->force_closure, reference.force_closure) << label << " ε " << reference.epsilon;
  EXPECT_NEAR(fast->epsilon, reference.epsilon, std::max(1e-9 * reference.epsilon, 1e-12)) << label;
  EXPECT_TRUE(std::is_sorted(fast->weakest_contacts.begin(), fast->weakest_contacts.end()))
      << label;
  if (reference.force_closure) ++tally.force_closure;
  // With no force closure many facets pass through the origin and tie for weakest; which one
  // Qhull reports is round-off, so only a force-closure grasp's weakest contacts are compared.
  if (reference.force_closure) {
    EXPECT_EQ(fast->weakest_contacts, reference.weakest_contacts) << label;
  }
}

std::string describe(const char* family, int contacts, int m, int index) {
  return std::string(family) + " k=" + std::to_string(contacts) + " m=" + std::to_string(m) + " #" +
         std::to_string(index);
}

// A bound from outside the code under test: for any unit u the ball of radius ε fits under the
// supporting hyperplane along u, whose offset is Σ_i max(0, max_j u·w_ij).
double supportBound(const Primitive& primitive, const Wrench& u) {
  double h = 0.0;
  for (const auto& own : primitive) {
    double best = 0.0;
    for (const Wrench& w : own) best = std::max(best, u.dot(w));
    h += best;
  }
  return h;
}

TEST(LinfIncremental, MatchesTheOneCallHullOnTwoThousandRandomGrasps) {
  struct Batch {
    int contacts, m, count;
  };
  // Mostly three contacts at m = 3 and 4, where the one-call reference is cheap; a few m = 8
  // cases, each of which costs the reference about 100 ms.
  const Batch batches[] = {{3, 3, 1150}, {3, 4, 200}, {3, 6, 20}, {3, 8, 5},  {2, 3, 220},
                           {2, 4, 180},  {2, 6, 120}, {2, 8, 80}, {4, 3, 30}, {4, 4, 6}};
  RandomGrasps source(20240611u);
  Tally tally;
  for (const Batch& batch : batches)
    for (int i = 0; i < batch.count; ++i) {
      const Grasp grasp = source.any(batch.contacts);
      expectMatchesOneCall(primitiveOf(grasp, batch.m),
                           describe("random", batch.contacts, batch.m, i), tally);
      if (HasFatalFailure()) return;
    }
  EXPECT_GE(tally.compared, 2000);
  EXPECT_GE(tally.force_closure, 400) << "too few force-closure grasps to exercise ε";
  EXPECT_GE(tally.flat, 300) << "two contacts and μ = 0 must reach the flat case";
}

TEST(LinfIncremental, MatchesTheOneCallHullOnForceClosureSphereGrasps) {
  RandomGrasps source(77u);
  Tally tally;
  for (int i = 0; i < 100; ++i) {
    const int m = i % 3 == 0 ? 4 : 3;
    const Grasp grasp = i % 2 ? source.onSphere(3) : source.spread(3);
    expectMatchesOneCall(primitiveOf(grasp, m), describe("sphere", 3, m, i), tally);
    if (HasFatalFailure()) return;
  }
  EXPECT_GE(tally.force_closure, 50);
}

TEST(LinfIncremental, MatchesTheOneCallHullOnTheEquatorGrasp) {
  Tally tally;
  for (const int m : {3, 4, 6, 8})
    for (const double mu : {0.0, 0.3, 0.5, 1.2}) {
      if (m == 8 && (mu == 0.3 || mu == 1.2)) continue;  // the one-call hull of 729 sums is slow
      expectMatchesOneCall(primitiveOf(equatorGrasp(mu), m),
                           describe("equator", 3, m, static_cast<int>(mu * 10)), tally);
    }
  EXPECT_EQ(tally.flat, 4);  // μ = 0: every wrench in a 3-D subspace
}

TEST(LinfIncremental, MatchesTheOneCallHullOnArbitraryWrenchSets) {
  // Not from a grasp: Gaussian wrenches, uneven counts per contact, sometimes shifted off the
  // origin so that the origin ends up on the boundary.
  std::mt19937 rng(31u);
  std::normal_distribution<double> gaussian;
  Tally tally;
  for (int i = 0; i < 90; ++i) {
    const int contacts = 2 + i % 3;
    Primitive primitive(static_cast<std::size_t>(contacts));
    const Wrench shift = i % 4 == 0 ? Wrench::Constant(1.5) : Wrench::Zero();
    for (auto& own : primitive) {
      const int count =
          contacts == 4 ? 1 + static_cast<int>(rng() % 3) : 2 + static_cast<int>(rng() % 4);
      for (int j = 0; j < count; ++j) {
        Wrench w;
        for (int k = 0; k < 6; ++k) w[k] = gaussian(rng);
        own.push_back(w + shift);
      }
    }
    expectMatchesOneCall(primitive, "gaussian #" + std::to_string(i), tally);
    if (HasFatalFailure()) return;
  }
  EXPECT_GE(tally.force_closure, 8);
}

TEST(LinfIncremental, RestartsFromARicherHullWhenTheAxisSumsAreFlat) {
  // Each contact's wrenches in the positive or the negative orthant, one of them ten times the
  // others in every coordinate: the sums farthest along all of ±e_k collapse onto the origin and
  // two points, a flat start, although all sums span R⁶ (and the origin is often inside).
  std::mt19937 rng(8u);
  std::uniform_real_distribution<double> small(0.5, 1.5);
  Tally tally;
  for (int i = 0; i < 12; ++i) {
    const int contacts = i % 3 ? 3 : 4;
    Primitive primitive(static_cast<std::size_t>(contacts));
    for (int c = 0; c < contacts; ++c) {
      const double sign = c % 2 ? -1.0 : 1.0;
      auto& own = primitive[static_cast<std::size_t>(c)];
      own.push_back(sign * Wrench::Constant(10.0 + small(rng)));
      for (int j = 0; j < (contacts == 4 ? 2 : 3); ++j) {
        Wrench w;
        for (int k = 0; k < 6; ++k) w[k] = sign * small(rng);
        own.push_back(w);
      }
    }
    expectMatchesOneCall(primitive, "orthant #" + std::to_string(i), tally);
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(tally.flat, 0);
  EXPECT_GE(tally.force_closure, 4);
}

TEST(LinfIncremental, UsesFewSumsAtEightEdges) {
  LinfIncrementalStats stats;
  const auto result = linfIncrementalEpsilon(primitiveOf(equatorGrasp(0.5), 8), &stats);
  ASSERT_TRUE(result.has_value());
  EXPECT_TRUE(result->force_closure);
  EXPECT_GT(stats.sums, 13u);
  EXPECT_LT(stats.sums, 729u / 5);
  EXPECT_LE(stats.added, stats.sums);
  EXPECT_EQ(result->weakest_contacts, (std::vector<int>{0, 1, 2}));
}

TEST(LinfIncremental, LinfEpsilonIsAtLeastTheL1Epsilon) {
  // Every primitive wrench alone is one of the sums, so the L1 space of eq. (7) lies inside the
  // L∞ space of eq. (8).
  RandomGrasps source(5u);
  int force_closure = 0;
  for (int i = 0; i < 300; ++i) {
    const int contacts = i % 4 == 0 ? 4 : 3;
    const int m = std::array{3, 4, 6, 8}[static_cast<std::size_t>(i) % 4];
    const Primitive primitive =
        primitiveOf(i % 2 ? source.onSphere(contacts) : source.any(contacts), m);
    const GraspQuality l1 = evaluateWrenchesOneCall(primitive, WrenchSpaceKind::l1, false);
    const std::optional<EpsilonResult> linf = linfIncrementalEpsilon(primitive);
    if (!linf) {
      EXPECT_FALSE(l1.force_closure) << i;
      continue;
    }
    if (l1.force_closure) {
      ++force_closure;
      EXPECT_TRUE(linf->force_closure) << i;
    }
    EXPECT_GE(linf->epsilon, l1.epsilon - 1e-12) << i;
  }
  EXPECT_GE(force_closure, 30);
}

TEST(LinfIncremental, EquatorEpsilonGrowsWithFriction) {
  for (const int m : {3, 4, 6, 8}) {
    double previous = 0.0;
    for (int step = 1; step <= 12; ++step) {
      const double mu = 0.1 * step;
      const auto result = linfIncrementalEpsilon(primitiveOf(equatorGrasp(mu), m));
      ASSERT_TRUE(result.has_value()) << "m=" << m << " μ=" << mu;
      EXPECT_TRUE(result->force_closure) << "m=" << m << " μ=" << mu;
      EXPECT_GT(result->epsilon, previous) << "m=" << m << " μ=" << mu;
      previous = result->epsilon;
    }
  }
}

TEST(LinfIncremental, StaysBelowEverySupportingHyperplane) {
  RandomGrasps source(11u);
  for (int i = 0; i < 100; ++i) {
    const Primitive primitive = primitiveOf(source.onSphere(3 + i % 3), 3 + i % 6);
    const auto result = linfIncrementalEpsilon(primitive);
    ASSERT_TRUE(result.has_value()) << i;
    for (int d = 0; d < 50; ++d) {
      Wrench u;
      for (int k = 0; k < 6; ++k) u[k] = source.uniform(-1, 1);
      u.normalize();
      EXPECT_LE(result->epsilon, supportBound(primitive, u) + 1e-12) << i;
    }
  }
}

TEST(LinfIncremental, HandlesMoreContactsThanTheOneCallHullCan) {
  // Eight contacts at m = 8 make 9⁸ ≈ 43 million sums, past what the one-call hull enumerates.
  RandomGrasps source(3u);
  Grasp grasp = source.onSphere(8);
  for (Contact& c : grasp.contacts) c.mu = 0.5;
  const Primitive primitive = primitiveOf(grasp, 8);
  EXPECT_THROW(evaluateWrenchesOneCall(primitive, WrenchSpaceKind::linf, false), std::length_error);
  LinfIncrementalStats stats;
  const auto result = linfIncrementalEpsilon(primitive, &stats);
  ASSERT_TRUE(result.has_value());
  EXPECT_TRUE(result->force_closure);
  EXPECT_GE(result->epsilon,
            evaluateWrenchesOneCall(primitive, WrenchSpaceKind::l1, false).epsilon);
  for (int k = 0; k < 6; ++k)
    for (const double sign : {1.0, -1.0})
      EXPECT_LE(result->epsilon, supportBound(primitive, sign * Wrench::Unit(k)) + 1e-12);
  EXPECT_LT(stats.sums, 1000u);
}

TEST(LinfIncremental, RefusesDegenerateInputWithoutThrowing) {
  EXPECT_FALSE(linfIncrementalEpsilon({}).has_value());
  const Primitive equator = primitiveOf(equatorGrasp(0.5), 4);
  EXPECT_FALSE(linfIncrementalEpsilon({equator[0]}).has_value());  // one contact
  EXPECT_FALSE(linfIncrementalEpsilon(primitiveOf(equatorGrasp(0.0), 8)).has_value());  // flat
  EXPECT_FALSE(linfIncrementalEpsilon({{}, {}, {}}).has_value());
  Grasp antipodal;
  antipodal.contacts = {{{1, 0, 0}, {-1, 0, 0}, 0.8}, {{-1, 0, 0}, {1, 0, 0}, 0.8}};
  EXPECT_FALSE(linfIncrementalEpsilon(primitiveOf(antipodal, 8)).has_value());  // 5-D at most
  Primitive not_finite = equator;
  not_finite[1][2][4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(linfIncrementalEpsilon(not_finite).has_value());
  not_finite[1][2][4] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(linfIncrementalEpsilon(not_finite).has_value());
  // A contact with no wrenches contributes only the origin; the other three still span R⁶.
  RandomGrasps source(9u);
  Primitive with_empty = primitiveOf(source.onSphere(3), 4);
  with_empty.push_back({});
  const auto result = linfIncrementalEpsilon(with_empty);
  with_empty.pop_back();
  const auto without = linfIncrementalEpsilon(with_empty);
  ASSERT_EQ(result.has_value(), without.has_value());
  if (result) {
    EXPECT_EQ(result->force_closure, without->force_closure);
    EXPECT_NEAR(result->epsilon, without->epsilon, 1e-12);
  }
}

TEST(LinfIncremental, IsThreadSafe) {
  RandomGrasps source(13u);
  std::vector<Primitive> grasps;
  for (int i = 0; i < 24; ++i) grasps.push_back(primitiveOf(source.onSphere(3), 4 + i % 3));
  std::vector<std::optional<EpsilonResult>> serial;
  for (const Primitive& p : grasps) serial.push_back(linfIncrementalEpsilon(p));
  std::vector<std::optional<EpsilonResult>> parallel(grasps.size());
  std::vector<std::thread> workers;
  for (std::size_t t = 0; t < 4; ++t)
    workers.emplace_back([&, t] {
      for (std::size_t i = t; i < grasps.size(); i += 4)
        parallel[i] = linfIncrementalEpsilon(grasps[i]);
    });
  for (std::thread& w : workers) w.join();
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    ASSERT_EQ(parallel[i].has_value(), serial[i].has_value()) << i;
    if (!serial[i]) continue;
    EXPECT_EQ(parallel[i]->force_closure, serial[i]->force_closure) << i;
    EXPECT_EQ(parallel[i]->epsilon, serial[i]->epsilon) << i;
    EXPECT_EQ(parallel[i]->weakest_contacts, serial[i]->weakest_contacts) << i;
  }
}

}  // namespace
}  // namespace srps::grasping
