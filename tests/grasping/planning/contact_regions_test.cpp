#include "grasping/planning/detail/contact_regions.hpp"

#include "grasping/evaluation/grasp_evaluator.hpp"
#include "grasping/planning/detail/unit_vectors.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "tests/grasping/planning/pitted_prism.hpp"
#include "tests/grasping/planning/star_ball.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <vector>

namespace srps::grasping {
namespace {

constexpr double kRadius = test::StarBall::kRadius;

using Ball = test::StarBall;

TEST(ContactRegions, AStarThroughTheBallsCentreHasTheWholeGridAroundEveryContact) {
  // Every arm from the centre meets the sphere along its normal, so all eight neighbours of each
  // contact are places: a step of 6 mm along the arc (chord 2R sin(s / 2R)) along the plane and
  // across it, 8.5 mm on the diagonals, all farther apart than the 5 mm duplicate distance.
  const Ball ball;
  const StarGrasp found = ball.centred();
  const ContactRegionOptions options;
  const ContactRegions regions = contactRegions(ball.search, found, options);
  const double angle = options.step / kRadius;
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_EQ(regions.places[i].size(), 9u) << "arm " << i;
    EXPECT_EQ(regions.places[i].front().centre, found.seats[i].centre);
    const Eigen::Vector3d contact = found.seats[i].contacts.front().position;
    int along = 0, diagonal = 0;
    for (std::size_t p = 1; p < 9; ++p) {
      const Eigen::Vector3d q = regions.places[i][p].contacts.front().position;
      EXPECT_NEAR(q.norm(), kRadius, 1e-4) << "arm " << i << " place " << p;
      EXPECT_LE(angleBetween(regions.arms[i][p], q), 0.02) << "arm " << i << " place " << p;
      const double apart =
          std::acos(std::clamp(q.normalized().dot(contact.normalized()), -1.0, 1.0));
      // Within the fingertips' settling on the facets (0.3 mm here).
      along += std::abs(apart - angle) < 0.012;
      diagonal += std::abs(apart - std::acos(std::cos(angle) * std::cos(angle))) < 0.012;
    }
    EXPECT_EQ(along, 4) << "arm " << i;
    EXPECT_EQ(diagonal, 4) << "arm " << i;
  }
  // Every choice but the star's own: 9³ − 1, the fingertips 90 mm apart.
  const std::vector<StarGrasp> grasps = regionGrasps(found, regions, ball.search);
  EXPECT_EQ(grasps.size(), 728u);
}

TEST(ContactRegions, PlacesLeaveTheRegionWhereTheCentresPushLeavesTheirCone) {
  // A prism on an equilateral triangle with flat side faces 18 mm from its axis, the star in its
  // middle cross-section with every arm along a face's normal. A step turns an arm by
  // θ = 6 mm / 18 mm = 0.333 rad, so a fingertip a step along or across keeps its push θ from
  // the face's normal, inside the 0.394 rad cone, and one a step diagonally acos(cos² θ) = 0.466
  // rad from it, outside: every region holds its contact and the four places beside it.
  const double inradius = 0.018;
  const modeling::Mesh mesh = test::makePittedPrism(inradius, 0.0);
  const modeling::ContactSurface surface{mesh};
  const StarSearchOptions options{};
  const modeling::SharpEdges sharp_edges{mesh, modeling::analyzeTopology(mesh),
                                         modeling::ContactSurface::kDefaultCreaseAngle,
                                         2.0 * options.min_edge_distance};
  const double height = 2.0 * std::sqrt(3.0) * inradius;
  const Eigen::Vector3d middle(0.0, 0.0, 0.5 * height);
  const StarSearch search{surface, sharp_edges, middle, options};
  const auto found =
      search.seated(regularStar(middle, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX()));
  ASSERT_TRUE(found);
  const ContactRegionOptions region_options;
  const ContactRegions regions = contactRegions(search, *found, region_options);
  const double theta = region_options.step / inradius;
  const double cone = options.cone_fraction * std::atan(options.seat.mu);
  ASSERT_LT(theta, cone);
  ASSERT_GT(std::acos(std::cos(theta) * std::cos(theta)), cone);
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_EQ(regions.places[i].size(), 5u) << "arm " << i;
    const Eigen::Vector3d& normal = found->seats[i].approach;
    for (std::size_t p = 1; p < 5; ++p) {
      // Resting flat on the face, one radius out, where the turned arm meets it.
      const FingertipSeat& place = regions.places[i][p];
      EXPECT_NEAR(angleBetween(place.approach, normal), 0.0, 1e-9) << "arm " << i << " place " << p;
      EXPECT_NEAR(angleBetween(regions.arms[i][p], -normal), theta, 1e-9)
          << "arm " << i << " place " << p;
      const Eigen::Vector3d q = place.contacts.front().position;
      EXPECT_NEAR((q - middle).dot(-normal), inradius, 1e-9) << "arm " << i << " place " << p;
      EXPECT_NEAR((q - found->seats[i].contacts.front().position).norm(),
                  inradius * std::tan(theta), 1e-9)
          << "arm " << i << " place " << p;
    }
  }
}

TEST(ContactRegions, PlacesNearerThanTheDuplicateDistanceToAnotherAreDropped) {
  // Steps of 2.5 mm on the contacts, two each way: a 5 × 5 grid whose fingertip centres, 52 mm from
  // the ball's centre against the contacts' 40, lie 3.25 mm apart along it and 4.6 mm diagonally.
  // Kept in order, a place within 5 mm of one kept before is dropped, which leaves every second
  // row and column: the 3 × 3 grid 6.5 mm apart.
  const Ball ball;
  const StarGrasp found = ball.centred();
  ContactRegionOptions options;
  options.step = 0.0025;
  options.steps = 2;
  const ContactRegions regions = contactRegions(ball.search, found, options);
  std::vector<Eigen::Vector3d> centres;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(regions.places[i].size(), 9u) << "arm " << i;
    for (const FingertipSeat& place : regions.places[i]) centres.push_back(place.centre);
  }
  for (std::size_t a = 0; a < centres.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      EXPECT_GT((centres[a] - centres[b]).norm(), options.duplicate_distance);
  options.steps = 0;
  for (const std::vector<FingertipSeat>& places :
       contactRegions(ball.search, found, options).places)
    EXPECT_EQ(places.size(), 1u);
}

TEST(ContactRegions, ChoicesOnTheBallCloseUnderTheEvaluator) {
  // Every choice pushes along the ball's normals towards its centre (up to the 8.5 mm steps'
  // tilt of the arms to the facets): the evaluator, which knows nothing of the regions, finds
  // each force closure.
  const Ball ball;
  const StarGrasp found = ball.centred();
  const std::vector<StarGrasp> grasps =
      regionGrasps(found, contactRegions(ball.search, found), ball.search);
  ASSERT_EQ(grasps.size(), 728u);
  EvaluationOptions evaluation;
  evaluation.space = WrenchSpaceKind::l1;
  evaluation.hull_measures = false;
  for (std::size_t g = 0; g < grasps.size(); g += 7) {
    Grasp grasp;
    for (const FingertipSeat& seat : grasps[g].seats)
      grasp.contacts.push_back(seat.contacts.front());
    EXPECT_EQ(grasps[g].star.centre, found.star.centre);
    EXPECT_TRUE(evaluateGrasp(grasp, evaluation).force_closure) << "choice " << g;
  }
}

TEST(ContactRegions, ChoicesWithFingertipsTooCloseAreLeftOut) {
  // With the fingertips 90.0 mm apart and at most 89.5 mm allowed, only the choices whose moves
  // bring every pair nearer remain (all three a step across the plane the same way: 89.1 mm):
  // fewer than all, and every one within the span.
  const Ball ball;
  StarSearchOptions options;
  options.max_tip_separation = 0.0895;
  const StarSearch narrow{ball.surface, ball.sharp_edges, Eigen::Vector3d::Zero(), options};
  const StarGrasp found = ball.centred();
  const ContactRegions regions = contactRegions(ball.search, found);
  const std::vector<StarGrasp> grasps = regionGrasps(found, regions, narrow);
  EXPECT_GT(grasps.size(), 0u);
  EXPECT_LT(grasps.size(), 728u);
  for (const StarGrasp& grasp : grasps)
    for (std::size_t i = 0; i < 3; ++i)
      EXPECT_LE((grasp.seats[i].centre - grasp.seats[(i + 1) % 3].centre).norm(), 0.0895);
}

}  // namespace
}  // namespace srps::grasping
