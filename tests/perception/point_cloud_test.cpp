#include "perception/point_cloud.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "tests/support/test_data.hpp"
#include "tests/support/thrown_message.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

namespace fs = std::filesystem;
using namespace srps;
using ::testing::HasSubstr;

namespace {

void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

std::string cloudError(const fs::path& file) {
  return srps::test::thrownMessage<perception::PointCloudError>(
      [&] { perception::loadPointCloud(file); });
}

}  // namespace

// PCD as PCL documents it (pointclouds.org, "The PCD (Point Cloud Data) file format"): written by
// hand here, with a viewpoint and normals, and one NaN point as organised scans have.
TEST(PointCloud, ReadsPcdWithViewpointNormalsAndNaNs) {
  const fs::path file = test::scratchDir("point_cloud_pcd") / "scan.pcd";
  write(file,
        "# .PCD v0.7 - Point Cloud Data file format\n"
        "VERSION 0.7\nFIELDS x y z normal_x normal_y normal_z\nSIZE 4 4 4 4 4 4\nTYPE F F F F F F\n"
        "COUNT 1 1 1 1 1 1\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 1 2 3 1 0 0 0\nPOINTS 3\nDATA ascii\n"
        "1000 0 0 0 0 2\n0 500 0 0 1 0\nnan nan nan 0 0 1\n");
  const perception::PointCloud cloud = perception::loadPointCloud(file, 0.001);
  ASSERT_EQ(cloud.points.size(), 2u);
  EXPECT_EQ(cloud.points[0], Eigen::Vector3d(1.0, 0.0, 0.0));
  EXPECT_EQ(cloud.points[1], Eigen::Vector3d(0.0, 0.5, 0.0));
  ASSERT_EQ(cloud.normals.size(), 2u);
  EXPECT_EQ(cloud.normals[0], Eigen::Vector3d(0, 0, 1));  // made unit length
  ASSERT_TRUE(cloud.viewpoint.has_value());
  EXPECT_NEAR((*cloud.viewpoint - Eigen::Vector3d(0.001, 0.002, 0.003)).norm(), 0.0, 1e-9);
}

TEST(PointCloud, ReadsAVertexOnlyPly) {
  const fs::path file = test::scratchDir("point_cloud_ply") / "points.ply";
  write(file,
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty "
        "float z\n"
        "end_header\n0 0 0\n1 0 0\n0 1 0\n");
  const perception::PointCloud cloud = perception::loadPointCloud(file);
  ASSERT_EQ(cloud.points.size(), 3u);
  EXPECT_TRUE(cloud.normals.empty());
  EXPECT_EQ(cloud.points[2], Eigen::Vector3d(0, 1, 0));
}

TEST(PointCloud, BadCloudsAreNamedErrors) {
  const fs::path dir = test::scratchDir("point_cloud_bad");
  EXPECT_THAT(cloudError(dir / "missing.pcd"), HasSubstr("missing.pcd: no such file"));
  EXPECT_THAT(cloudError(dir), HasSubstr("not a point cloud (a folder or a device)"));
  write(dir / "empty.pcd",
        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 0\nHEIGHT 1\nPOINTS "
        "0\nDATA ascii\n");
  EXPECT_THAT(cloudError(dir / "empty.pcd"), HasSubstr("empty.pcd"));
  write(dir / "garbage.pcd", "this is not a point cloud\n");
  EXPECT_THAT(cloudError(dir / "garbage.pcd"),
              HasSubstr("garbage.pcd:1: expected a PCD header keyword"));
  write(dir / "headless.pcd", "VERSION 0.7\nWIDTH 3\nDATA ascii\n1 2 3\n");
  EXPECT_THAT(cloudError(dir / "headless.pcd"),
              HasSubstr("headless.pcd: the PCD header has no FIELDS line"));
  write(dir / "short.pcd",
        "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1000\nHEIGHT 1\nPOINTS "
        "1000\nDATA binary\nabc");
  EXPECT_THAT(
      cloudError(dir / "short.pcd"),
      HasSubstr("short.pcd: cannot read the point cloud (malformed or truncated .pcd file)"));
  write(dir / "far.ply",
        "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty "
        "float z\n"
        "end_header\n1e20 0 0\n");
  EXPECT_THAT(cloudError(dir / "far.ply"), HasSubstr("point 0 lies beyond 10 km"));
  write(dir / "cloud.xyz", "0 0 0\n");
  EXPECT_THAT(cloudError(dir / "cloud.xyz"),
              HasSubstr("expected a point cloud in .ply or .pcd format"));
}

// A closed mesh's samples face outward whatever its winding; an open one's face the scanner.
TEST(PointCloud, MeshSamplesFaceOutOfTheObjectOrTowardsTheScanner) {
  modeling::Mesh cube = modeling::makeBox({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5});
  for (Eigen::Vector3i& t : cube.triangles) std::swap(t[1], t[2]);  // inside out
  const perception::PointCloud closed =
      perception::cloudFromMesh(cube, 0.05, 1, Eigen::Vector3d(0, 0, 10));
  EXPECT_FALSE(closed.viewpoint.has_value());
  for (std::size_t i = 0; i < closed.points.size(); ++i)
    EXPECT_GT(closed.normals[i].dot(closed.points[i]), 0.0);

  modeling::Mesh lid = cube;
  lid.triangles.resize(2);  // one face of the cube: an open sheet
  const perception::PointCloud scan =
      perception::cloudFromMesh(lid, 0.05, 1, Eigen::Vector3d(0, 0, 10));
  ASSERT_TRUE(scan.viewpoint.has_value());
  for (std::size_t i = 0; i < scan.points.size(); ++i)
    EXPECT_GT(scan.normals[i].dot(Eigen::Vector3d(0, 0, 10) - scan.points[i]), 0.0);
}
