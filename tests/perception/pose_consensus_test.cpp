#include "perception/detail/pose_consensus.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "modeling/geometry/surface_samples.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace srps;

namespace {

perception::OrientedPoints boxSamples() {
  // An L of two boxes: no symmetry that would make two poses equally good.
  modeling::Mesh mesh = modeling::makeBox({0, 0, 0}, {0.10, 0.04, 0.03});
  const modeling::Mesh arm = modeling::makeBox({0, 0.04, 0}, {0.03, 0.09, 0.05});
  const int offset = static_cast<int>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), arm.vertices.begin(), arm.vertices.end());
  for (const Eigen::Vector3i& t : arm.triangles)
    mesh.triangles.push_back(t + Eigen::Vector3i::Constant(offset));
  perception::OrientedPoints points;
  for (const auto& s : modeling::sampleSurface(mesh, 0.006, 5)) {
    points.points.push_back(s.point);
    points.normals.push_back(s.normal);
  }
  return points;
}

}  // namespace

// The object moved by a known pose; one match in ten right, the others to random input points.
// The consensus must find the pose exactly (noise-free data, refitted on all agreeing matches).
TEST(PoseConsensus, RecoversAKnownPoseFromTenPerCentRightMatches) {
  const perception::OrientedPoints object = boxSamples();
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  truth.linear() = Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  truth.translation() = Eigen::Vector3d(0.3, -0.2, 0.7);
  perception::OrientedPoints input;
  for (std::size_t i = 0; i < object.points.size(); ++i) {
    input.points.push_back(truth * object.points[i]);
    input.normals.push_back(truth.linear() * object.normals[i]);
  }
  std::mt19937 random(11);
  std::uniform_int_distribution<int> any(0, static_cast<int>(input.points.size()) - 1);
  std::vector<perception::PointMatch> matches;
  for (int i = 0; i < static_cast<int>(object.points.size()); ++i)
    matches.push_back({i, i % 10 == 0 ? i : any(random)});
  perception::PoseConsensusOptions options;
  options.inlier_distance = 0.003;
  options.min_edge = 0.01;
  const auto poses = perception::consensusPoses(object, input, matches, options);
  ASSERT_FALSE(poses.empty());
  const Eigen::Isometry3d error = truth.inverse() * poses.front().input_T_object;
  EXPECT_LT(error.translation().norm(), 1e-9);
  EXPECT_LT(Eigen::AngleAxisd(error.linear()).angle(), 1e-9);
  // Every right match agrees (and a few wrong ones by chance).
  EXPECT_GE(poses.front().inliers, object.points.size() / 10);

  // The same seed gives the same poses; too few matches give none.
  const auto again = perception::consensusPoses(object, input, matches, options);
  ASSERT_EQ(again.size(), poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k)
    EXPECT_EQ(again[k].input_T_object.matrix(), poses[k].input_T_object.matrix());
  EXPECT_TRUE(perception::consensusPoses(object, input, {{0, 0}, {1, 1}}, options).empty());
}
