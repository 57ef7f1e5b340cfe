// The grasp planner on analytic objects and on a corpus of real meshes: every grasp it returns
// passes independent checks (tests/grasping/planning/planning_fixture.cpp), a pitted prism gives
// form grasps by eq. (3), a sphere none, and the same seed gives the same grasps.
#include "grasping/planning/grasp_planner.hpp"
#include "grasping/evaluation/grasp_file.hpp"
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "tests/grasping/planning/pitted_prism.hpp"
#include "tests/grasping/planning/planning_fixture.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <ostream>
#include <string>

namespace srps::grasping {
namespace {

using test::PlanningScene;

GraspPlanningOptions fewGrasps(std::size_t count) {
  GraspPlanningOptions options;
  options.count = count;
  options.seed = 7;
  return options;
}

TEST(GraspPlanner, PittedPrismGivesFormGraspsAtItsThreeCorners) {
  const PlanningScene scene(test::makePittedPrism(0.025, 0.012));
  const GraspPlanningOptions options = fewGrasps(3);
  const GraspPlan plan = scene.plan(options);
  EXPECT_EQ(plan.statistics.concave_corners, 3u);
  EXPECT_EQ(plan.statistics.accessible_corners, 3u);
  EXPECT_EQ(plan.statistics.triplets, 1u);
  ASSERT_FALSE(plan.grasps.empty());
  const PlannedGrasp& form = plan.grasps.front();
  EXPECT_EQ(form.type, GraspType::form);
  ASSERT_TRUE(form.irregularity);
  EXPECT_LT(*form.irregularity, options.w_max);
  EXPECT_NEAR(*form.irregularity, 0.0, 1e-6);  // normals exactly 120° apart
  // Each fingertip sits in a pit and touches its four faces: twelve contacts.
  for (const FingertipSeat& seat : form.seats) {
    EXPECT_GE(seat.corner_vertex, 0);
    EXPECT_EQ(seat.contacts.size(), 4u);
  }
  EXPECT_EQ(form.grasp.contacts.size(), 12u);
  EXPECT_GT(form.form_epsilon, 0.0);  // holds without friction: form closure, as typed
  EXPECT_FALSE(form.equilibrium);     // no star
  EXPECT_EQ(plan.statistics.form_relabelled, 0u);
  EXPECT_TRUE(form.regions.empty());  // regions are a star's: a corner holds its fingertip
  for (const PlannedGrasp& planned : plan.grasps)
    test::expectValidGrasp(scene, planned, options, "pitted prism");
}

TEST(GraspPlanner, CornersThatHoldOnlyByFrictionAreNotCalledForm) {
  // Fingertips wider than the slots rest on the slots' long sides: every contact normal lies in
  // the vertical plane through its face's normal, so without friction nothing resists a turn
  // about the prism's axis. The corner triplet is force closure at μ = 0.5 but no form closure.
  const PlanningScene scene(test::makeSlottedPrism(0.025, 0.006, 0.006));
  const GraspPlanningOptions options = fewGrasps(3);
  const GraspPlan plan = scene.plan(options);
  EXPECT_EQ(plan.statistics.accessible_corners, 3u);
  EXPECT_EQ(plan.statistics.triplets, 1u);
  EXPECT_EQ(plan.statistics.form_relabelled, 1u);
  const auto corner_triplet =
      std::find_if(plan.grasps.begin(), plan.grasps.end(),
                   [](const PlannedGrasp& g) { return g.irregularity.has_value(); });
  ASSERT_NE(corner_triplet, plan.grasps.end());
  EXPECT_EQ(corner_triplet->type, GraspType::force);
  EXPECT_EQ(corner_triplet->form_epsilon, 0.0);
  EXPECT_TRUE(corner_triplet->quality.force_closure);
  for (const FingertipSeat& seat : corner_triplet->seats)
    for (const Contact& c : seat.contacts) {
      const Eigen::Vector3d face_normal(seat.centre.x(), seat.centre.y(), 0.0);
      EXPECT_NEAR(c.normal.dot(face_normal.normalized().cross(Eigen::Vector3d::UnitZ())), 0.0,
                  1e-6);
    }
  for (const PlannedGrasp& planned : plan.grasps) {
    EXPECT_NE(planned.type, GraspType::form);
    test::expectValidGrasp(scene, planned, options, "slotted prism");
  }
}

TEST(GraspPlanner, SphereHasNoCornersAndGetsForceGrasps) {
  const PlanningScene scene(modeling::makeIcosphere(Eigen::Vector3d(0.1, 0.0, 0.2), 0.03, 3));
  const GraspPlanningOptions options = fewGrasps(5);
  const GraspPlan plan = scene.plan(options);
  EXPECT_EQ(plan.statistics.concave_corners, 0u);
  EXPECT_EQ(plan.statistics.triplets, 0u);
  ASSERT_EQ(plan.grasps.size(), 5u);
  for (std::size_t i = 0; i < plan.grasps.size(); ++i) {
    EXPECT_EQ(plan.grasps[i].type, GraspType::force);
    ASSERT_TRUE(plan.grasps[i].grasp.star_centre);
    // Three forces towards the reported centre balance within their cones (eq. 4).
    ASSERT_TRUE(plan.grasps[i].equilibrium);
    EXPECT_TRUE(plan.grasps[i].equilibrium->holds());
    EXPECT_EQ(plan.grasps[i].form_epsilon, 0.0);  // three frictionless contacts never hold
    if (i > 0) {
      EXPECT_GE(plan.grasps[i - 1].quality.epsilon, plan.grasps[i].quality.epsilon);
    }
    test::expectValidGrasp(scene, plan.grasps[i], options, "sphere grasp " + std::to_string(i));
    // Pushed towards C near the ball's centre, every fingertip may land a step away on most of
    // its grid of eight and the grasp still holds (the places themselves are checked above).
    ASSERT_EQ(plan.grasps[i].regions.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_GE(plan.grasps[i].regions[k].size(), 6u) << "grasp " << i << " finger " << k;
    }
  }
}

TEST(GraspPlanner, SameSeedSameGraspsOtherSeedOtherGrasps) {
  const PlanningScene scene(
      test::scaledTo(modeling::makeIcosphere(Eigen::Vector3d::Zero(), 1.0, 2), 0.05));
  const auto serialised = [&](std::uint64_t seed) {
    GraspPlanningOptions options = fewGrasps(4);
    options.seed = seed;
    nlohmann::json all = nlohmann::json::array();
    for (const PlannedGrasp& planned : scene.plan(options).grasps) {
      nlohmann::json json = graspToJson(planned.grasp);
      for (const auto& q : planned.hand.configuration.fingers)
        json["q"].push_back({q[0], q[1], q[2], q[3]});
      json["palm"] = std::vector<double>(planned.hand.world_T_palm.data(),
                                         planned.hand.world_T_palm.data() + 16);
      all.push_back(json);
    }
    return all.dump();
  };
  EXPECT_EQ(serialised(3), serialised(3));
  EXPECT_NE(serialised(3), serialised(4));
}

TEST(GraspPlanner, SupportPlaneKeepsFingertipsOffTheTable) {
  // A can standing on the table: faces near the table are excluded, nothing touches it.
  modeling::Mesh can =
      test::scaledTo(modeling::makeIcosphere(Eigen::Vector3d::Zero(), 1.0, 3), 0.06);
  const double bottom = modeling::boundingBox(can).min.z();
  const PlanningScene scene(can, bottom);
  const GraspPlanningOptions options = fewGrasps(5);
  const GraspPlan plan = scene.plan(options);
  ASSERT_FALSE(plan.grasps.empty());
  for (std::size_t i = 0; i < plan.grasps.size(); ++i)
    test::expectValidGrasp(scene, plan.grasps[i], options, "on the table " + std::to_string(i));
}

TEST(GraspPlanner, ABarLyingOnTheTableIsPinchedTwoOnOneFromAbove) {
  // A bar 200 × 50 × 40 mm lying on the table, μ = 0.5 (cone half-angle 26.6°, 22.6° at 85 %).
  // A 120° star cannot hold it: in a level plane two arms meet a side 60° from its normal; in
  // a cross-section the arms that are not vertical meet the sides 30° from theirs. A two-on-one
  // pinch can: with C near the single finger's side, the pair 30 mm apart on the other side are
  // reached by arms down to atan(15 / 50) = 16.7° from their normal. Its end faces may not be
  // touched (near an end a side, the other side and the end face hold it too).
  const modeling::Mesh bar =
      modeling::makeBox(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.2, 0.05, 0.04));
  const PlanningScene scene(bar, 0.0);
  GraspPlanningOptions options = fewGrasps(4);
  for (std::size_t t = 0; t < bar.triangleCount(); ++t)
    options.untouchable_triangles.push_back(std::abs(bar.areaNormal(t).normalized().x()) > 0.5);
  options.max_pinch_starts = 0;
  const GraspPlan stars = scene.plan(options);
  EXPECT_TRUE(stars.grasps.empty()) << stars.grasps.size() << " grasps from 120° stars";
  EXPECT_EQ(stars.statistics.pinch_starts, 0u);

  options.max_pinch_starts = 1600;
  const GraspPlan pinches = scene.plan(options);
  ASSERT_FALSE(pinches.grasps.empty());
  EXPECT_GT(pinches.statistics.pinch_starts, 0u);
  for (std::size_t i = 0; i < pinches.grasps.size(); ++i) {
    const PlannedGrasp& planned = pinches.grasps[i];
    const std::string label = "pinch " + std::to_string(i);
    test::expectValidGrasp(scene, planned, options, label);
    // Every contact on a long side, two on one, one on the other, none below the exclusion band.
    int on_front = 0, on_back = 0;
    for (const Contact& c : planned.grasp.contacts) {
      EXPECT_GE(c.position.z(), options.support_exclusion) << label;
      if (c.normal.y() > 0.99) ++on_front;  // inward normal of the face y = 0
      if (c.normal.y() < -0.99) ++on_back;  // of the face y = 0.05
    }
    EXPECT_EQ(on_front + on_back, 3) << label;
    EXPECT_EQ(std::min(on_front, on_back), 1) << label;
    // The hand comes from above: its palm faces down.
    EXPECT_LT(planned.hand.world_T_palm.linear().col(2).z(), -0.9) << label;
  }
}

// ---- Real meshes
// ---------------------------------------------------------------------------------

struct CorpusMesh {
  std::string name;
  bool shared;        // from ../shared/data (metres) rather than libcgal-demo (unitless)
  double size = 0.0;  // longest side a libcgal-demo mesh is scaled to (m)
};

// Test listings name the mesh rather than dumping the parameter's bytes.
void PrintTo(const CorpusMesh& mesh, std::ostream* out) { *out << mesh.name; }

double meanEpsilon(const GraspPlan& plan) {
  double sum = 0.0;
  for (const PlannedGrasp& planned : plan.grasps) sum += planned.quality.epsilon;
  return plan.grasps.empty() ? 0.0 : sum / static_cast<double>(plan.grasps.size());
}

class GraspPlannerCorpus : public ::testing::TestWithParam<CorpusMesh> {};

TEST_P(GraspPlannerCorpus, EveryGraspPassesTheIndependentChecks) {
  const CorpusMesh& entry = GetParam();
  modeling::Mesh mesh;
  if (entry.shared) {
    const auto data = srps::test::sharedDataDir();
    SRPS_REQUIRE_DATA(data, "the shared data folder");
    const auto path = *data / "ycb_meshes" / entry.name;
    SRPS_REQUIRE_DATA(std::filesystem::exists(path) ? std::optional(path) : std::nullopt,
                      path.string());
    mesh = modeling::loadMesh(path);
  } else {
    const auto path = srps::test::cgalMesh(entry.name);
    SRPS_REQUIRE_DATA(path, "libcgal-demo's " + entry.name);
    mesh = test::scaledTo(modeling::loadMesh(*path), entry.size);
  }
  const PlanningScene scene(std::move(mesh));
  const GraspPlanningOptions options = fewGrasps(4);
  const GraspPlan plan = scene.plan(options);
  EXPECT_EQ(plan.grasps.size(), options.count) << entry.name;
  for (std::size_t i = 0; i < plan.grasps.size(); ++i)
    test::expectValidGrasp(scene, plan.grasps[i], options,
                           entry.name + " grasp " + std::to_string(i));
  // Refined over their stars' families, the grasps hold better than the stars the search found:
  // the same plan without refinement, its mean ε (measured 5-96 % higher with it on this corpus).
  GraspPlanningOptions unrefined = options;
  unrefined.refine_over_family = false;
  const GraspPlan plain = scene.plan(unrefined);
  EXPECT_EQ(plain.statistics.refined, 0u);
  EXPECT_GE(plan.statistics.refined, 1u) << entry.name;
  ASSERT_FALSE(plain.grasps.empty());
  EXPECT_GT(meanEpsilon(plan), meanEpsilon(plain)) << entry.name;
}

INSTANTIATE_TEST_SUITE_P(
    Cgal, GraspPlannerCorpus,
    // Sizes a three-fingered hand with 15 cm fingers takes in one hand; the
    // elephant's legs and trunk need 10 cm to be fingertip-sized.
    ::testing::Values(CorpusMesh{"cube.off", false, 0.07}, CorpusMesh{"sphere.off", false, 0.06},
                      CorpusMesh{"joint.off", false, 0.08}, CorpusMesh{"fandisk.off", false, 0.1},
                      CorpusMesh{"elephant.off", false, 0.1},
                      CorpusMesh{"bunny00.off", false, 0.1}),
    [](const auto& info) { return info.param.name.substr(0, info.param.name.find('.')); });
INSTANTIATE_TEST_SUITE_P(Ycb, GraspPlannerCorpus,
                         ::testing::Values(CorpusMesh{"YcbBanana.obj", true},
                                           CorpusMesh{"YcbCrackerBox.obj", true},
                                           CorpusMesh{"YcbMustardBottle.obj", true},
                                           CorpusMesh{"YcbPowerDrill.obj", true},
                                           CorpusMesh{"YcbTomatoSoupCan.obj", true}),
                         [](const auto& info) {
                           return info.param.name.substr(0, info.param.name.find('.'));
                         });

}  // namespace
}  // namespace srps::grasping
