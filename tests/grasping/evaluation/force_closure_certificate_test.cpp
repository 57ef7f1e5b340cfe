#include "grasping/evaluation/force_closure_certificate.hpp"

#include "grasping/evaluation/grasp_quality.hpp"
#include "grasping/planning/grasp_planner.hpp"
#include "grasping/planning/star_search.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "modeling/geometry/sharp_edges.hpp"
#include "tests/grasping/planning_scene.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace srps::grasping {
namespace {

// Three contacts at 120° on a circle of radius r about the z axis, normals towards the axis
// tilted by `tilt` (rad) up out of the plane.
std::vector<Contact> ringContacts(double r, double tilt, double mu) {
  std::vector<Contact> contacts;
  for (int i = 0; i < 3; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 3.0;
    const Eigen::Vector3d p(r * std::cos(a), r * std::sin(a), 0.0);
    const Eigen::Vector3d n =
        (std::cos(tilt) * -p.normalized() + std::sin(tilt) * Eigen::Vector3d::UnitZ()).normalized();
    contacts.push_back({p, n, mu});
  }
  return contacts;
}

bool evaluatedForceClosure(const std::vector<Contact>& contacts, const Eigen::Vector3d& com) {
  Grasp grasp;
  grasp.contacts = contacts;
  grasp.centre_of_mass = com;
  return evaluateGraspOneCall(grasp, {8, WrenchSpaceKind::l1, false}).force_closure;
}

TEST(ForceClosureCertificate, ThreePushesToTheCentreOfARingHaveTheInscribedPyramidsMargin) {
  const double mu = 0.5;
  const auto certificate =
      certifyStarForceClosure(ringContacts(0.04, 0.0, mu), Eigen::Vector3d::Zero(), 8);
  ASSERT_TRUE(certificate);
  // Each force is a third of the total along its normal; the inscribed pyramid's faces lie at
  // atan(μ cos(π/m)) from its axis.
  const double c = mu * std::cos(std::numbers::pi / 8.0);
  EXPECT_NEAR(certificate->margin, (1.0 / 3.0) * c / std::sqrt(1.0 + c * c), 1e-12);
  for (const Eigen::Vector3d& f : certificate->forces) EXPECT_NEAR(f.norm(), 1.0 / 3.0, 1e-12);
  EXPECT_TRUE(evaluatedForceClosure(ringContacts(0.04, 0.0, mu), Eigen::Vector3d::Zero()));
}

TEST(ForceClosureCertificate, NormalsTiltedBeyondTheConesCannotBalanceAndAreNotCertified) {
  // Every cone points 25° upwards with a half-angle of atan 0.3 = 16.7°: all forces push up.
  const std::vector<Contact> contacts = ringContacts(0.04, 25.0 * std::numbers::pi / 180.0, 0.3);
  EXPECT_FALSE(certifyStarForceClosure(contacts, Eigen::Vector3d::Zero(), 8));
  EXPECT_FALSE(certifyForceClosure(
      contacts, {contacts[0].normal, contacts[1].normal, contacts[2].normal}, 8));
  EXPECT_FALSE(evaluatedForceClosure(contacts, Eigen::Vector3d::Zero()));
  // At 15° the cones still hold the forces of the plane.
  EXPECT_TRUE(certifyStarForceClosure(ringContacts(0.04, 15.0 * std::numbers::pi / 180.0, 0.3),
                                      Eigen::Vector3d::Zero(), 8));
}

TEST(ForceClosureCertificate, ContactsOnOneLineAndBadInputAreNotCertified) {
  // Two opposite contacts and one between them: every torque about their line is free.
  std::vector<Contact> line = {{{-0.04, 0, 0}, {1, 0, 0}, 0.8},
                               {{0.04, 0, 0}, {-1, 0, 0}, 0.8},
                               {{0, 0, 0}, {0, 1, 0}, 0.8}};
  line[2].position = {0.01, 0.0, 0.0};
  EXPECT_FALSE(certifyForceClosure(line, {line[0].normal, line[1].normal, line[2].normal}, 8));
  std::vector<Contact> ring = ringContacts(0.04, 0.0, 0.5);
  EXPECT_FALSE(certifyForceClosure(ring, {ring[0].normal, ring[1].normal}, 8));  // a force missing
  ring[1].normal *= 2.0;
  EXPECT_FALSE(certifyStarForceClosure(ring, Eigen::Vector3d::Zero(), 8));  // not a unit normal
  ring = ringContacts(0.04, 0.0, 0.0);
  EXPECT_FALSE(certifyStarForceClosure(ring, Eigen::Vector3d::Zero(), 8));  // frictionless
  ring = ringContacts(0.04, 0.0, 0.5);
  EXPECT_FALSE(certifyStarForceClosure(ring, ring[0].position, 8));  // C on a contact
}

// Soundness against the independent Qhull evaluation: random contact triples with random
// normals and random trial points, certified ⇒ force closure; and the certificate is not
// vacuous, it proves a good share of the force-closure triples it is given.
TEST(ForceClosureCertificate, EveryCertifiedRandomTripleIsForceClosureUnderTheHullEvaluation) {
  std::mt19937_64 random(7);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto randomUnit = [&] {
    return Eigen::Vector3d(gauss(random), gauss(random), gauss(random)).normalized();
  };
  int certified = 0, closed = 0, closed_and_certified = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    std::vector<Contact> contacts;
    const double mu = 0.2 + 0.8 * unit(random);
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d p = 0.05 * randomUnit();
      // Normals roughly inward, as on a convex object, with noise.
      contacts.push_back({p, (-p.normalized() + 0.6 * randomUnit()).normalized(), mu});
    }
    const Eigen::Vector3d centre = 0.02 * randomUnit();
    const bool certificate = certifyStarForceClosure(contacts, centre, 8).has_value();
    const bool evaluated = evaluatedForceClosure(contacts, Eigen::Vector3d::Zero());
    if (certificate) {
      EXPECT_TRUE(evaluated) << "trial " << trial << " certified but not force closure";
      ++certified;
    }
    if (evaluated) ++closed;
    if (evaluated && certificate) ++closed_and_certified;
  }
  EXPECT_GT(certified, 100);
  EXPECT_GT(closed_and_certified, closed / 5) << closed << " force-closure triples";
}

// On real meshes, the stars the search returns: every certified one is force closure under the
// independent evaluation, and the certificate proves nearly all of those that are (their arms
// lie within 85% of the cone's half-angle, so the pushes towards C have room to spare).
void checkStarsOf(const modeling::Mesh& mesh, const std::string& name) {
  const test::PlanningScene scene(mesh);
  const GraspPlanningProblem problem = scene.problem();
  const GraspPlanningOptions options;
  const StarSearchOptions star_options = starSearchOptions(problem, options);
  const modeling::SharpEdges sharp_edges =
      sharpEdgesFor(mesh, modeling::analyzeTopology(mesh), star_options);
  const StarSearch search(*scene.surface, sharp_edges, scene.centre_of_gravity, star_options);
  const std::vector<double> weights = starStartWeights(mesh, star_options);
  std::discrete_distribution<int> face(weights.begin(), weights.end());
  std::mt19937_64 random(3);
  int stars = 0, closed = 0, certified = 0;
  for (int start = 0; start < 400 && stars < 60; ++start) {
    const auto begun =
        search.startAtFace(face(random), 2.0 * std::numbers::pi *
                                             std::uniform_real_distribution<double>(0, 1)(random));
    if (!begun) continue;
    const auto found = search.anneal(*begun, random);
    if (!found) continue;
    ++stars;
    std::vector<Contact> contacts;
    for (const FingertipSeat& seat : found->seats)
      contacts.insert(contacts.end(), seat.contacts.begin(), seat.contacts.end());
    const bool evaluated = evaluatedForceClosure(contacts, scene.centre_of_gravity);
    const bool certificate =
        certifyStarForceClosure(contacts, found->star.centre, options.friction_edges).has_value();
    if (certificate) {
      EXPECT_TRUE(evaluated) << name << ": star " << stars << " certified but not force closure";
    }
    closed += evaluated;
    certified += certificate && evaluated;
  }
  ASSERT_GT(stars, 10) << name;
  EXPECT_GE(certified, 0.9 * closed)
      << name << ": " << certified << " of " << closed << " force-closure stars certified";
}

TEST(ForceClosureCertificate, CertifiedStarsOnBunnyAreForceClosure) {
  const auto bunny = srps::test::cgalMesh("bunny00.off");
  SRPS_REQUIRE_DATA(bunny, "libcgal-demo's bunny00.off");
  checkStarsOf(test::scaledTo(modeling::loadMesh(*bunny), 0.1), "bunny00");
}

TEST(ForceClosureCertificate, CertifiedStarsOnTheYcbMeshesAreForceClosure) {
  const auto data = srps::test::sharedDataDir();
  SRPS_REQUIRE_DATA(data, "the shared data folder (ycb_meshes)");
  for (const char* name :
       {"YcbBanana", "YcbCrackerBox", "YcbMustardBottle", "YcbPowerDrill", "YcbTomatoSoupCan"}) {
    const auto path = *data / "ycb_meshes" / (std::string(name) + ".obj");
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found";
    checkStarsOf(modeling::loadMesh(path), name);
  }
}

}  // namespace
}  // namespace srps::grasping
