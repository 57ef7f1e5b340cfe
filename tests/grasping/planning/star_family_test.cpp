#include "grasping/planning/star_family.hpp"

#include "grasping/planning/detail/unit_vectors.hpp"
#include "tests/grasping/planning/star_ball.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace srps::grasping {
namespace {

constexpr double kBallRadius = test::StarBall::kRadius;

struct FamilyBall : test::StarBall {
  // The moved stars alone.
  std::vector<StarGrasp> familyOfCentred(int steps) const {
    StarFamilyOptions options;
    options.steps = steps;
    options.region_steps = 0;
    return starFamily(search, centred(), options);
  }
};

// Whether every fingertip of `a` is within `distance` of one of `b`'s, written out here apart from
// the code under test.
bool allNear(const std::array<FingertipSeat, 3>& a, const std::array<FingertipSeat, 3>& b,
             double distance) {
  for (const FingertipSeat& seat : a) {
    bool near = false;
    for (const FingertipSeat& other : b)
      near = near || (seat.centre - other.centre).norm() <= distance;
    if (!near) return false;
  }
  return true;
}

TEST(StarFamily, EveryTurnOfAStarThroughTheBallsCentreIsAMember) {
  const FamilyBall ball;
  const std::vector<StarGrasp> family = ball.familyOfCentred(3);
  int turned = 0;
  for (const StarGrasp& member : family) turned += member.star.centre.norm() < 1e-12;
  // Three axes, both ways, three steps each; every one moves some fingertip by more than the
  // duplicate distance from every other.
  EXPECT_EQ(turned, 18);
}

TEST(StarFamily, ShiftsAlongThePlaneNormalEndWhereTheArmsLeaveTheirCones) {
  const FamilyBall ball;
  const std::vector<StarGrasp> family = ball.familyOfCentred(5);
  // C at height h over the star's plane: every arm meets the sphere at asin(h / R) from its
  // normal, inside the cone while h ≤ R sin(0.85 atan μ) = 15.3 mm. Steps of 6 mm: ±6 and ±12.
  const double limit =
      kBallRadius * std::sin(ball.options.cone_fraction * std::atan(ball.options.seat.mu));
  ASSERT_GT(limit, 0.012);
  ASSERT_LT(limit, 0.018);
  std::vector<double> heights;
  for (const StarGrasp& member : family) {
    const double h = member.star.centre.dot(ball.plane_normal);
    if ((member.star.centre - h * ball.plane_normal).norm() < 1e-12 && std::abs(h) > 1e-12)
      heights.push_back(h);
  }
  std::sort(heights.begin(), heights.end());
  ASSERT_EQ(heights.size(), 4u);
  EXPECT_NEAR(heights[0], -0.012, 1e-12);
  EXPECT_NEAR(heights[1], -0.006, 1e-12);
  EXPECT_NEAR(heights[2], 0.006, 1e-12);
  EXPECT_NEAR(heights[3], 0.012, 1e-12);
}

TEST(StarFamily, AStarShiftedOutOfItsConesIsRecentredOnTheContactsItMakes) {
  // C 20 mm from the ball's centre in the star's plane, across the first arm: that arm meets the
  // sphere asin(20 / 40) = 30° off its normal, outside the 22.6° cone. Recentred, C goes back to
  // where the normals meet (the ball's centre, to the facets' normals) and the arms are aimed at
  // the same contacts.
  const FamilyBall ball;
  const Eigen::Vector3d first(1.0, 0.4, 0.1);
  const GraspStar centred = regularStar(Eigen::Vector3d::Zero(), ball.plane_normal, first);
  const Eigen::Vector3d across = ball.plane_normal.cross(centred.directions[0]).normalized();
  const GraspStar shifted = regularStar(0.02 * across, ball.plane_normal, first);
  EXPECT_FALSE(ball.search.seated(shifted));
  const auto recentred = ball.search.seated(shifted, true);
  ASSERT_TRUE(recentred);
  EXPECT_LT(recentred->star.centre.norm(), 1e-3);
  const auto contacts =
      castStar(ball.surface, shifted, ball.options.seat.mu, Eigen::Vector3d::Zero());
  ASSERT_TRUE(contacts);
  const double cone = ball.options.cone_fraction * std::atan(ball.options.seat.mu);
  for (std::size_t i = 0; i < 3; ++i) {
    // The fingertip settles on the facets near the arm's exit (within the seat's settling limit).
    EXPECT_LT(
        (recentred->seats[i].contacts.front().position - contacts->contacts[i].position).norm(),
        ball.options.seat.max_settling)
        << "arm " << i;
    EXPECT_LE(angleBetween(-recentred->star.directions[i], recentred->seats[i].approach), cone)
        << "arm " << i;
  }
  // Shifted along the plane's normal by 20 mm, every arm is asin(20 / 40) off: no centre in the
  // plane helps.
  EXPECT_FALSE(
      ball.search.seated(regularStar(0.02 * ball.plane_normal, ball.plane_normal, first), true));
}

TEST(StarFamily, RecentringLetsTheShiftsAcrossTheFirstArmGoOn) {
  // Across the first arm, shifts of 18 and 24 mm leave the cones (26.7° and 36.9°); recentred, they
  // are grasps with C back at the ball's centre. Without recentring the family has none such.
  const FamilyBall ball;
  const StarGrasp found = ball.centred();
  StarFamilyOptions options;
  options.region_steps = 0;
  options.recentre = false;
  const std::vector<StarGrasp> plain = starFamily(ball.search, found, options);
  options.recentre = true;
  const std::vector<StarGrasp> recentred = starFamily(ball.search, found, options);
  const auto nearCentreNotTurned = [](const std::vector<StarGrasp>& family) {
    int count = 0;
    for (const StarGrasp& member : family)
      count += member.star.centre.norm() > 1e-12 && member.star.centre.norm() < 1e-3;
    return count;
  };
  EXPECT_EQ(nearCentreNotTurned(plain), 0);
  EXPECT_GE(nearCentreNotTurned(recentred), 4);
  EXPECT_GT(recentred.size(), plain.size());
}

TEST(StarFamily, MembersAreDistinctGraspsWithArmsInTheirCones) {
  const FamilyBall ball;
  const StarGrasp found = ball.centred();
  const StarFamilyOptions options;
  const std::vector<StarGrasp> family = starFamily(ball.search, found, options);
  ASSERT_GE(family.size(), 24u);
  const double cone = ball.options.cone_fraction * std::atan(ball.options.seat.mu);
  const double r = ball.options.seat.tip_radius;
  for (std::size_t m = 0; m < family.size(); ++m) {
    const StarGrasp& member = family[m];
    EXPECT_FALSE(allNear(member.seats, found.seats, options.duplicate_distance)) << "member " << m;
    for (std::size_t n = 0; n < m; ++n)
      EXPECT_FALSE(allNear(member.seats, family[n].seats, options.duplicate_distance))
          << "members " << n << ", " << m;
    for (std::size_t i = 0; i < 3; ++i) {
      // On the sphere, pushed towards its centre (to the facets' sag), within the cone of the
      // sphere's own normal there, the fingertip resting outside.
      const Eigen::Vector3d& p = member.seats[i].contacts.front().position;
      EXPECT_NEAR(p.norm(), kBallRadius, 2e-4) << "member " << m << " arm " << i;
      EXPECT_LE(angleBetween(member.star.directions[i], p), cone + 0.01)
          << "member " << m << " arm " << i;
      EXPECT_NEAR(member.seats[i].centre.norm(), kBallRadius + r, 2e-4)
          << "member " << m << " arm " << i;
    }
  }
}

TEST(StarFamily, SameStarSameFamily) {
  const FamilyBall ball;
  const StarGrasp found = ball.centred();
  const std::vector<StarGrasp> a = starFamily(ball.search, found);
  const std::vector<StarGrasp> b = starFamily(ball.search, found);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t m = 0; m < a.size(); ++m) {
    EXPECT_EQ(a[m].star.centre, b[m].star.centre);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(a[m].seats[i].centre, b[m].seats[i].centre);
  }
}

TEST(StarFamily, NoStepsOrNoStepLengthGiveNoMembers) {
  const FamilyBall ball;
  const StarGrasp found = ball.centred();
  StarFamilyOptions options;
  options.steps = 0;
  options.region_steps = 0;
  EXPECT_TRUE(starFamily(ball.search, found, options).empty());
  // Without moves the regions' choices are the family: every arm from the ball's centre keeps
  // its whole grid, 9³ − 1 choices.
  options.region_steps = 1;
  const std::vector<StarGrasp> regions = starFamily(ball.search, found, options);
  EXPECT_EQ(regions.size(), 728u);
  for (const StarGrasp& member : regions) EXPECT_EQ(member.star.centre, found.star.centre);
  options.steps = 4;
  options.step = 0.0;
  EXPECT_TRUE(starFamily(ball.search, found, options).empty());
}

}  // namespace
}  // namespace srps::grasping
