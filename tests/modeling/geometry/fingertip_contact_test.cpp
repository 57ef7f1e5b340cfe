#include "modeling/geometry/fingertip_contact.hpp"

#include "modeling/geometry/primitive_meshes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace srps::modeling {
namespace {

TEST(FingertipContact, SphereAboveAFlatFacePenetratesByRadiusMinusHeight) {
  const ContactSurface box(makeBox(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 0)));
  const double r = 0.012;
  for (const double h : {0.011, 0.006, 0.0005}) {
    const auto contact = box.touch({Eigen::Vector3d(0.2, -0.3, h), r});
    ASSERT_TRUE(contact) << "height " << h;
    EXPECT_NEAR(contact->depth, r - h, 1e-12);
    EXPECT_TRUE(contact->normal.isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
    EXPECT_TRUE(contact->penetration.isApprox(Eigen::Vector3d(0, 0, -(r - h)), 1e-9));
    EXPECT_TRUE(contact->surface_point.isApprox(Eigen::Vector3d(0.2, -0.3, 0.0), 1e-12));
  }
}

TEST(FingertipContact, NoContactWhenTheSphereIsClear) {
  const ContactSurface box(makeBox(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 0)));
  EXPECT_FALSE(box.touch({Eigen::Vector3d(0, 0, 0.0125), 0.012}));
  EXPECT_FALSE(box.touch({Eigen::Vector3d(3, 0, 0), 0.5}));
}

TEST(FingertipContact, ACentreBelowTheSurfaceStillCountsItsFullDepth) {
  const ContactSurface box(makeBox(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 0)));
  const auto contact = box.touch({Eigen::Vector3d(0.1, 0.1, -0.004), 0.01});
  ASSERT_TRUE(contact);
  EXPECT_NEAR(contact->depth, 0.014, 1e-12);
  EXPECT_TRUE(contact->penetration.isApprox(Eigen::Vector3d(0, 0, -0.014), 1e-9));
}

TEST(FingertipContact, OnACurvedSurfaceTheNormalIsInterpolated) {
  // On a tessellated ball, eq. (1) normals follow the radial direction far more closely than the
  // flat face normals do, and the depth is the radial overlap.
  const double R = 0.05, r = 0.012, press = 0.002;
  const ContactSurface ball(makeIcosphere(Eigen::Vector3d::Zero(), R, 5));
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  double interpolated_error = 0.0, face_error = 0.0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d dir = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const auto contact = ball.touch({(R + r - press) * dir, r});
    ASSERT_TRUE(contact);
    // A level-5 sphere's faces sag at most R(1 − cos(0.022)) ≈ 1.2e-5 m below the true sphere.
    EXPECT_NEAR(contact->depth, press, 1.5e-5);
    const Eigen::Vector3d radial = contact->surface_point.normalized();
    interpolated_error += std::acos(std::min(1.0, contact->normal.dot(radial)));
    face_error += std::acos(
        std::min(1.0, ball.mesh().areaNormal(contact->triangle).normalized().dot(radial)));
    EXPECT_NEAR(contact->penetration.norm(), contact->depth, 1e-15);
    EXPECT_LT(contact->penetration.dot(dir), 0.0);  // into the object
  }
  EXPECT_LT(interpolated_error, 0.25 * face_error);
}

TEST(FingertipContact, RejectsABadSphere) {
  const ContactSurface box(makeBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()));
  EXPECT_THROW(box.touch({Eigen::Vector3d::Zero(), 0.0}), std::invalid_argument);
  EXPECT_THROW(box.touch({Eigen::Vector3d(NAN, 0, 0), 0.01}), std::invalid_argument);
}

}  // namespace
}  // namespace srps::modeling
