// The exact L1 ε of three contacts (grasping/l1_three_contacts.*) against the equator grasp's
// regression value (this project's own, tests/grasping/reference_grasps.hpp), the one-call Qhull
// method on a random battery, and a brute force over every 6-subset of the wrenches written here
// without any of the method's structure.
#include "grasping/evaluation/detail/l1_three_contacts.hpp"

#include "grasping/evaluation/detail/contact_wrenches.hpp"
#include "grasping/evaluation/detail/friction_cone.hpp"
#include "grasping/evaluation/grasp_quality.hpp"

#include "tests/grasping/reference_grasps.hpp"

#include <gtest/gtest.h>
#include <Eigen/SVD>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <iostream>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace srps::grasping {
namespace {

using Primitive = std::vector<std::vector<Wrench>>;

using test::equatorGrasp;

Primitive wrenchesOf(const Grasp& grasp, int m) {
  return primitiveWrenches(grasp, m, torqueScale(grasp));
}

// The test's agreement rule: 1e-9 relative, or 1e-12 absolute near zero.
bool sameEpsilon(double a, double b) {
  return std::abs(a - b) <= std::max(1e-12, 1e-9 * std::abs(b));
}

// Independent reference: every 6-subset of the points spans a candidate hyperplane (its normal the
// null vector of the 5×6 difference matrix, by SVD); those with all points on one side support
// the hull, and the smallest origin distance among them is the signed ε.
struct BruteForce {
  bool any_support = false;
  double nearest = std::numeric_limits<double>::infinity();
};

BruteForce bruteForceNearest(const std::vector<Wrench>& points) {
  double scale = 0.0;
  for (const Wrench& w : points) scale = std::max(scale, w.norm());
  const double tolerance = 1e-12 * scale;
  const int n = static_cast<int>(points.size());
  BruteForce result;
  std::array<int, 6> pick{0, 1, 2, 3, 4, 5};
  for (;;) {
    // The five differences as rows, and a zero row so that the matrix is square.
    Eigen::Matrix<double, 6, 6> differences = Eigen::Matrix<double, 6, 6>::Zero();
    for (int r = 0; r < 5; ++r)
      differences.row(r) =
          (points[static_cast<std::size_t>(pick[static_cast<std::size_t>(r) + 1])] -
           points[static_cast<std::size_t>(pick[0])])
              .transpose();
    const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(differences, Eigen::ComputeFullV);
    if (svd.singularValues()[4] > 1e-9 * svd.singularValues()[0]) {
      const Wrench normal = svd.matrixV().col(5);
      const double offset = normal.dot(points[static_cast<std::size_t>(pick[0])]);
      double low = std::numeric_limits<double>::infinity(), high = -low;
      for (const Wrench& w : points) {
        low = std::min(low, normal.dot(w) - offset);
        high = std::max(high, normal.dot(w) - offset);
      }
      if (high <= tolerance)
        result.nearest = std::min(result.nearest, offset), result.any_support = true;
      if (low >= -tolerance)
        result.nearest = std::min(result.nearest, -offset), result.any_support = true;
    }
    int i = 5;
    while (i >= 0 && pick[static_cast<std::size_t>(i)] == n - 6 + i) --i;
    if (i < 0) break;
    ++pick[static_cast<std::size_t>(i)];
    for (int j = i + 1; j < 6; ++j)
      pick[static_cast<std::size_t>(j)] = pick[static_cast<std::size_t>(j) - 1] + 1;
  }
  return result;
}

std::vector<Wrench> allPoints(const Primitive& primitive) {
  std::vector<Wrench> points;
  for (const auto& contact : primitive) points.insert(points.end(), contact.begin(), contact.end());
  return points;
}

// Random grasps of every kind the battery needs, from one fixed-seed generator.
class GraspSource {
 public:
  explicit GraspSource(unsigned seed) : rng_(seed) {}

  double uniform(double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(rng_);
  }
  unsigned pick(unsigned n) { return static_cast<unsigned>(rng_() % n); }

  Eigen::Vector3d unitVector() {
    for (;;) {
      const Eigen::Vector3d v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      if (v.norm() > 0.1 && v.norm() <= 1.0) return v.normalized();
    }
  }

  // On a unit sphere, pushing towards its centre, or tilted off it.
  Contact sphereContact(double mu, double tilt) {
    const Eigen::Vector3d p = unitVector();
    return {p, (-p + tilt * unitVector()).normalized(), mu};
  }

  // On a face of the box [−1, 1]³, pushing into it along the face normal.
  Contact boxContact(double mu) {
    const unsigned face = pick(6);
    const int axis = static_cast<int>(face % 3);
    const double sign = face < 3 ? 1.0 : -1.0;
    Eigen::Vector3d p(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    p[axis] = sign;
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n[axis] = -sign;
    return {p, n, mu};
  }

  Contact randomContact(double mu) {
    return {Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)), unitVector(), mu};
  }

  // m ≤ 8 for 98.5% of the grasps (1% m = 12, 0.5% m = 16): the one-call hull costs ~1–2 ms at
  // m = 8 and 10–15 ms at m = 16, and the battery should stay within seconds.
  int edges() {
    const unsigned r = pick(200);
    return r < 70 ? 3 : r < 134 ? 4 : r < 164 ? 5 : r < 186 ? 6 : r < 197 ? 8 : r < 199 ? 12 : 16;
  }

 private:
  std::mt19937 rng_;
};

enum class Kind {
  sphere,
  tilted,
  box,
  random,
  mixed,
  frictionless,
  tiny_mu,
  coincident,
  identical,
  coplanar,
  uneven_m
};
constexpr std::array<const char*, 11> kKindNames{
    "sphere",  "tilted",     "box",       "random",   "mixed",   "frictionless",
    "tiny mu", "coincident", "identical", "coplanar", "uneven m"};
constexpr std::size_t kGenericKinds = 5;  // sphere … mixed: general position, nullopt must be rare

struct Case {
  Kind kind;
  Primitive primitive;
  std::string description;
};

Case makeCase(GraspSource& source, int index) {
  const auto kind = static_cast<Kind>(index % static_cast<int>(kKindNames.size()));
  const double mu = source.uniform(0.0, 1.2);
  Grasp grasp;
  for (int i = 0; i < 3; ++i) {
    switch (kind) {
      case Kind::sphere:
        grasp.contacts.push_back(source.sphereContact(mu, 0.0));
        break;
      case Kind::tilted:
        grasp.contacts.push_back(source.sphereContact(mu, 0.6));
        break;
      case Kind::box:
        grasp.contacts.push_back(source.boxContact(mu));
        break;
      case Kind::mixed:
        grasp.contacts.push_back(source.sphereContact(source.uniform(0.0, 1.2), 0.4));
        break;
      case Kind::frictionless:
        grasp.contacts.push_back(source.sphereContact(0.0, 0.3));
        break;
      case Kind::tiny_mu:
        grasp.contacts.push_back(
            source.sphereContact(std::pow(10.0, source.uniform(-12, -3)), 0.0));
        break;
      default:
        grasp.contacts.push_back(source.randomContact(mu));
        break;
    }
  }
  switch (kind) {
    case Kind::mixed:
      grasp.centre_of_mass = Eigen::Vector3d(source.uniform(-0.3, 0.3), source.uniform(-0.3, 0.3),
                                             source.uniform(-0.3, 0.3));
      grasp.lambda = std::pow(10.0, source.uniform(-1, 1));
      break;
    case Kind::coincident:
      grasp.contacts[1].position = grasp.contacts[0].position;
      break;
    case Kind::identical:
      grasp.contacts[1] = grasp.contacts[0];
      break;
    case Kind::coplanar:  // positions and normals all in the plane z = 0
      for (Contact& c : grasp.contacts) {
        c.position.z() = 0.0;
        const double a = source.uniform(0.0, 2.0 * std::numbers::pi);
        c.normal = Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
      }
      break;
    default:
      break;
  }
  const int m = source.edges();
  Case c{kind, wrenchesOf(grasp, m), {}};
  std::ostringstream description;
  description << "case " << index << " (" << kKindNames[static_cast<std::size_t>(kind)]
              << ", m = " << m;
  if (kind == Kind::uneven_m) {  // each contact its own cone resolution
    const double lambda = torqueScale(grasp);
    description << " →";
    for (int i = 0; i < 3; ++i) {
      Grasp one = grasp;
      one.contacts = {grasp.contacts[static_cast<std::size_t>(i)]};
      const int mi = source.edges();
      c.primitive[static_cast<std::size_t>(i)] = primitiveWrenches(one, mi, lambda)[0];
      description << ' ' << mi;
    }
  }
  description << ")";
  c.description = description.str();
  return c;
}

TEST(L1ThreeContacts, ReproducesTheEquatorRegressionValue) {
  const Primitive primitive = wrenchesOf(equatorGrasp(0.5), 8);
  const std::optional<EpsilonResult> fast = l1ThreeContactEpsilon(primitive);
  ASSERT_TRUE(fast.has_value());
  EXPECT_TRUE(fast->force_closure);
  EXPECT_NEAR(fast->epsilon, 0.246795, 5e-7);
  EXPECT_EQ(fast->weakest_contacts, (std::vector<int>{0, 1, 2}));
  const GraspQuality reference = evaluateWrenchesOneCall(primitive, WrenchSpaceKind::l1, false);
  EXPECT_TRUE(sameEpsilon(fast->epsilon, reference.epsilon))
      << fast->epsilon << " vs " << reference.epsilon;
}

TEST(L1ThreeContacts, EquatorMatchesTheOneCallHullForEveryConeResolution) {
  for (const double mu : {0.05, 0.5, 1.0})
    for (const int m : {3, 4, 5, 6, 8, 12, 16}) {
      const Primitive primitive = wrenchesOf(equatorGrasp(mu), m);
      const std::optional<EpsilonResult> fast = l1ThreeContactEpsilon(primitive);
      const GraspQuality reference = evaluateWrenchesOneCall(primitive, WrenchSpaceKind::l1, false);
      ASSERT_TRUE(fast.has_value()) << "mu " << mu << " m " << m;
      EXPECT_EQ(fast->force_closure, reference.force_closure) << "mu " << mu << " m " << m;
      EXPECT_TRUE(sameEpsilon(fast->epsilon, reference.epsilon))
          << "mu " << mu << " m " << m << ": " << fast->epsilon << " vs " << reference.epsilon;
    }
}

TEST(L1ThreeContacts, ContactsOnOneSideAreNotForceClosure) {
  Grasp grasp;  // three fingertips within 60° of each other on the equator
  for (const double degrees : {0.0, 30.0, 60.0}) {
    const double a = degrees * std::numbers::pi / 180.0;
    const Eigen::Vector3d p(std::cos(a), std::sin(a), 0.0);
    grasp.contacts.push_back({p, -p, 0.5});
  }
  const Primitive primitive = wrenchesOf(grasp, 8);
  const std::optional<EpsilonResult> fast = l1ThreeContactEpsilon(primitive);
  ASSERT_TRUE(fast.has_value());
  EXPECT_FALSE(fast->force_closure);
  EXPECT_EQ(fast->epsilon, 0.0);
  EXPECT_FALSE(evaluateWrenchesOneCall(primitive, WrenchSpaceKind::l1, false).force_closure);
}

TEST(L1ThreeContacts, ListingOrderOfAContactDoesNotMatterWhileItStaysCyclic) {
  const Primitive primitive = wrenchesOf(equatorGrasp(0.7), 8);
  const std::optional<EpsilonResult> base = l1ThreeContactEpsilon(primitive);
  ASSERT_TRUE(base.has_value());
  Primitive turned = primitive;
  std::reverse(turned[0].begin(), turned[0].end());
  std::rotate(turned[2].begin(), turned[2].begin() + 3, turned[2].end());
  std::swap(turned[0], turned[1]);
  const std::optional<EpsilonResult> other = l1ThreeContactEpsilon(turned);
  ASSERT_TRUE(other.has_value());
  EXPECT_TRUE(sameEpsilon(other->epsilon, base->epsilon))
      << other->epsilon << " vs " << base->epsilon;
}

TEST(L1ThreeContacts, ReturnsNulloptWhenTheStructureDoesNotHold) {
  const Primitive good = wrenchesOf(equatorGrasp(0.5), 8);
  ASSERT_TRUE(l1ThreeContactEpsilon(good).has_value());

  EXPECT_FALSE(l1ThreeContactEpsilon({good[0], good[1]}).has_value()) << "two contacts";
  EXPECT_FALSE(l1ThreeContactEpsilon({good[0], good[1], good[2], good[0]}).has_value())
      << "four contacts";
  EXPECT_FALSE(l1ThreeContactEpsilon({}).has_value()) << "no contacts";

  Primitive two_wrenches = good;
  two_wrenches[1].resize(2);
  EXPECT_FALSE(l1ThreeContactEpsilon(two_wrenches).has_value()) << "a contact with two wrenches";

  Primitive not_finite = good;
  not_finite[2][3][4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(l1ThreeContactEpsilon(not_finite).has_value()) << "NaN";

  Primitive shuffled = good;  // same points, no longer in cyclic order
  std::swap(shuffled[0][1], shuffled[0][4]);
  EXPECT_FALSE(l1ThreeContactEpsilon(shuffled).has_value()) << "not cyclic";

  Primitive doubled = good;
  doubled[1][3] = doubled[1][2];
  EXPECT_FALSE(l1ThreeContactEpsilon(doubled).has_value()) << "a repeated wrench";

  Primitive bent = good;  // one wrench off its contact's plane
  bent[2][5] += 1e-6 * Wrench::Unit(5);
  EXPECT_FALSE(l1ThreeContactEpsilon(bent).has_value()) << "not planar";

  Primitive star = good;  // a pentagram: every turn the same way, but twice around
  star[0].resize(5);
  const Grasp one = equatorGrasp(0.5);
  const FrictionCone cone(one.contacts[0].normal, 0.5);
  for (int j = 0; j < 5; ++j) {
    const Eigen::Vector3d f = cone.inscribedForces(5, 0.0)[static_cast<std::size_t>((2 * j) % 5)];
    star[0][static_cast<std::size_t>(j)] =
        contactWrench(one.contacts[0].position, one.centre_of_mass, 1.0, f);
  }
  EXPECT_FALSE(l1ThreeContactEpsilon(star).has_value()) << "a star polygon";

  EXPECT_FALSE(l1ThreeContactEpsilon(wrenchesOf(equatorGrasp(0.0), 8)).has_value())
      << "no friction";
  Grasp same = equatorGrasp(0.5);
  same.contacts[1] = same.contacts[0];
  EXPECT_FALSE(l1ThreeContactEpsilon(wrenchesOf(same, 8)).has_value())
      << "two identical contacts: a flat space";
}

TEST(L1ThreeContacts, AgreesWithABruteForceOverEverySixSubset) {
  GraspSource source(20240611);
  int compared = 0, closures = 0;
  for (int index = 0; index < 160; ++index) {
    const int m = index % 2 == 0 ? 3 : 4;
    Grasp grasp;
    const double mu = source.uniform(0.2, 1.2);
    for (int i = 0; i < 3; ++i)
      grasp.contacts.push_back(index % 3 == 2 ? source.randomContact(mu)
                                              : source.sphereContact(mu, 0.3 * (index % 3)));
    const Primitive primitive = wrenchesOf(grasp, m);
    const std::optional<EpsilonResult> fast = l1ThreeContactEpsilon(primitive);
    if (!fast) continue;
    const BruteForce brute = bruteForceNearest(allPoints(primitive));
    ASSERT_TRUE(brute.any_support) << "case " << index;
    const bool brute_closure = brute.nearest > kStrictlyInside;
    EXPECT_EQ(fast->force_closure, brute_closure)
        << "case " << index << " m " << m << ": brute " << brute.nearest;
    if (brute_closure) {
      EXPECT_TRUE(sameEpsilon(fast->epsilon, brute.nearest))
          << "case " << index << " m " << m << ": " << fast->epsilon << " vs brute "
          << brute.nearest;
      ++closures;
    }
    ++compared;
  }
  EXPECT_GE(compared, 155);
  EXPECT_GE(closures, 30) << "too few force-closure grasps to test ε";
}

TEST(L1ThreeContacts, RandomBatteryMatchesTheOneCallHull) {
  constexpr int kCases = 10'000;
  GraspSource source(7);
  struct Tally {
    int cases = 0, nullopt = 0, degenerate = 0, closures = 0;
  };
  std::array<Tally, kKindNames.size()> tally{};
  int failures = 0;
  const auto fail = [&failures](const std::string& message) {
    if (++failures <= 20) ADD_FAILURE() << message;
  };
  for (int index = 0; index < kCases; ++index) {
    const Case c = makeCase(source, index);
    Tally& t = tally[static_cast<std::size_t>(c.kind)];
    ++t.cases;
    const std::optional<EpsilonResult> fast = l1ThreeContactEpsilon(c.primitive);
    const bool generic = static_cast<std::size_t>(c.kind) < kGenericKinds;
    if (!fast) ++t.nullopt;
    // The hull is only needed to compare with, and for the generic kinds to show that nullopt
    // comes with a degenerate hull: the battery's time is nearly all Qhull's.
    if (!fast && !generic) continue;
    const GraspQuality reference = evaluateWrenchesOneCall(c.primitive, WrenchSpaceKind::l1, false);
    if (!reference.degenerate.empty()) ++t.degenerate;
    if (!fast) continue;
    // A flat space is left to the hull, which names it degenerate.
    if (!reference.degenerate.empty())
      fail(c.description + ": answered although the hull is " + reference.degenerate);
    if (fast->force_closure != reference.force_closure) {
      std::ostringstream message;
      message.precision(17);
      message << c.description << ": force closure " << fast->force_closure << " (ε "
              << fast->epsilon << "), hull " << reference.force_closure << " (ε "
              << reference.epsilon << ")";
      fail(message.str());
      continue;
    }
    if (!sameEpsilon(fast->epsilon, reference.epsilon)) {
      std::ostringstream message;
      message.precision(17);
      message << c.description << ": ε " << fast->epsilon << ", hull " << reference.epsilon;
      fail(message.str());
    }
    if (reference.force_closure) {
      ++t.closures;
      if (generic && fast->weakest_contacts != reference.weakest_contacts)
        fail(c.description + ": another weakest facet");
    }
  }
  EXPECT_EQ(failures, 0);

  // hull-degenerate counts the grasps compared: every generic one, only those answered otherwise.
  int generic_cases = 0, generic_nullopt = 0, closures = 0;
  std::cout << std::left << std::setw(14) << "kind" << std::right << std::setw(7) << "cases"
            << std::setw(9) << "nullopt" << std::setw(17) << "hull-degenerate" << std::setw(15)
            << "force-closure" << '\n';
  for (std::size_t k = 0; k < tally.size(); ++k) {
    const Tally& t = tally[k];
    std::cout << std::left << std::setw(14) << kKindNames[k] << std::right << std::setw(7)
              << t.cases << std::setw(9) << t.nullopt << std::setw(17) << t.degenerate
              << std::setw(15) << t.closures << '\n';
    if (k < kGenericKinds) generic_cases += t.cases, generic_nullopt += t.nullopt;
    closures += t.closures;
  }
  EXPECT_LT(generic_nullopt * 100, generic_cases)
      << "nullopt on " << generic_nullopt << " of " << generic_cases << " generic grasps";
  EXPECT_GE(closures, 1000) << "too few force-closure grasps to test ε";
  // Without friction every wrench of a contact is the same point: never the polygon structure.
  EXPECT_EQ(tally[static_cast<std::size_t>(Kind::frictionless)].nullopt,
            tally[static_cast<std::size_t>(Kind::frictionless)].cases);
}

TEST(L1ThreeContacts, IsSafeToCallFromSeveralThreads) {
  GraspSource source(99);
  std::vector<Primitive> grasps;
  for (int index = 0; index < 200; ++index) {
    Grasp grasp;
    for (int i = 0; i < 3; ++i) grasp.contacts.push_back(source.sphereContact(0.7, 0.3));
    grasps.push_back(wrenchesOf(grasp, 3 + index % 6));
  }
  std::vector<std::optional<EpsilonResult>> alone;
  for (const Primitive& p : grasps) alone.push_back(l1ThreeContactEpsilon(p));
  std::array<std::vector<std::optional<EpsilonResult>>, 2> together;
  std::array<std::thread, 2> threads;
  for (std::size_t t = 0; t < threads.size(); ++t)
    threads[t] = std::thread([&grasps, &out = together[t]] {
      for (int round = 0; round < 3; ++round) {
        out.clear();
        for (const Primitive& p : grasps) out.push_back(l1ThreeContactEpsilon(p));
      }
    });
  for (std::thread& thread : threads) thread.join();
  for (const auto& results : together)
    for (std::size_t i = 0; i < grasps.size(); ++i) {
      ASSERT_EQ(results[i].has_value(), alone[i].has_value());
      if (alone[i]) {
        EXPECT_EQ(results[i]->epsilon, alone[i]->epsilon);
        EXPECT_EQ(results[i]->weakest_contacts, alone[i]->weakest_contacts);
      }
    }
}

}  // namespace
}  // namespace srps::grasping
