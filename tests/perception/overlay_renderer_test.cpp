#include "perception/overlay_renderer.hpp"

#include "modeling/geometry/primitive_meshes.hpp"
#include "perception/overlay_meshes.hpp"

#include "tests/support/thrown_message.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

namespace srps::perception {
namespace {

// world_T_camera of a camera at `eye` looking at `target`, OpenCV axes (x right, y down, z ahead).
Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                         const Eigen::Vector3d& up) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(up).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() << x, y, z;
  pose.translation() = eye;
  return pose;
}

Camera makeCamera(const Eigen::Isometry3d& world_T_camera) {
  Camera camera;
  camera.K << 500, 0, 319.5, 0, 505, 241.25, 0, 0, 1;
  camera.width = 640;
  camera.height = 480;
  camera.world_T_camera = world_T_camera;
  return camera;
}

// OpenCV's projection of world points, independent of our camera model and renderer.
std::vector<cv::Point2d> cvProject(const Camera& camera,
                                   const std::vector<Eigen::Vector3d>& world) {
  const Eigen::Isometry3d camera_T_world = camera.world_T_camera.inverse();
  cv::Mat R(3, 3, CV_64F), rvec, tvec(3, 1, CV_64F), K(3, 3, CV_64F), dist(1, 5, CV_64F);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      R.at<double>(r, c) = camera_T_world.linear()(r, c);
      K.at<double>(r, c) = camera.K(r, c);
    }
    tvec.at<double>(r) = camera_T_world.translation()[r];
  }
  for (int i = 0; i < 5; ++i) dist.at<double>(i) = camera.distortion[i];
  cv::Rodrigues(R, rvec);
  std::vector<cv::Point3d> points;
  for (const auto& p : world) points.emplace_back(p.x(), p.y(), p.z());
  std::vector<cv::Point2d> pixels;
  cv::projectPoints(points, rvec, tvec, K, dist, pixels);
  return pixels;
}

OverlayItem item(const modeling::Mesh& mesh, Rgb colour, double alpha = 1, bool outline = false,
                 const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity()) {
  OverlayItem out;
  out.mesh = &mesh;
  out.world_T_mesh = pose;
  out.colour = colour;
  out.alpha = alpha;
  out.outline = outline;
  return out;
}

int countItem(const RenderResult& r, int id) {
  return static_cast<int>(std::count(r.item.begin(), r.item.end(), id));
}

TEST(OverlayRenderer, BoxCoversTheHullOfItsProjectedCorners) {
  const Camera camera = makeCamera(lookAt({0.35, -0.42, 0.3}, {0.01, 0.02, 0.0}, {0, 0, 1}));
  const modeling::Mesh box = modeling::makeBox({-0.05, -0.03, -0.02}, {0.06, 0.05, 0.04});
  const Eigen::Isometry3d pose(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  const RenderResult r =
      renderOverlay(ColorImage(640, 480), camera, {item(box, {255, 255, 255}, 1, false, pose)});

  std::vector<Eigen::Vector3d> corners;
  for (const auto& v : box.vertices) corners.push_back(pose * v);
  std::vector<cv::Point2f> projected, hull;
  for (const auto& p : cvProject(camera, corners))
    projected.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
  cv::convexHull(projected, hull);
  // Pixel centres more than half a pixel inside the projected outline are drawn, those more than
  // half a pixel outside are not.
  int inside = 0, wrong = 0, drawn = 0;
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) {
      const double d = cv::pointPolygonTest(
          hull, cv::Point2f(static_cast<float>(x), static_cast<float>(y)), true);
      const bool on = r.item[static_cast<std::size_t>(y) * 640 + x] == 0;
      drawn += on;
      if (d > 0.5) ++inside;
      if ((d > 0.5 && !on) || (d < -0.5 && on)) ++wrong;
    }
  EXPECT_GT(inside, 5000);
  EXPECT_EQ(wrong, 0);
  EXPECT_NEAR(drawn, cv::contourArea(hull), 0.02 * cv::contourArea(hull));
}

TEST(OverlayRenderer, LensDistortionMatchesProjectPoints) {
  Camera camera = makeCamera(lookAt({0, 0, 0.6}, {0, 0, 0}, {0, 1, 0}));
  camera.distortion << -0.32, 0.12, 0.0015, -0.001, -0.02;
  // Small cubes over the whole field of view; the centroid of each one's pixels must sit on the
  // distorted projection of its centre.
  std::vector<modeling::Mesh> cubes;
  std::vector<Eigen::Vector3d> centres;
  for (int j = -1; j <= 1; ++j)
    for (int i = -1; i <= 1; ++i) {
      const Eigen::Vector3d c(i * 0.33, j * 0.24, 0.0);
      centres.push_back(c);
      cubes.push_back(modeling::makeBox(c - Eigen::Vector3d::Constant(0.004),
                                        c + Eigen::Vector3d::Constant(0.004)));
    }
  std::vector<OverlayItem> items;
  for (const auto& cube : cubes) items.push_back(item(cube, {255, 0, 0}));
  const RenderResult r = renderOverlay(ColorImage(640, 480), camera, items);
  const auto expected = cvProject(camera, centres);
  Camera pinhole = camera;
  pinhole.distortion.setZero();
  const auto undistorted = cvProject(pinhole, centres);
  for (std::size_t k = 0; k < cubes.size(); ++k) {
    double sx = 0, sy = 0;
    int n = 0;
    for (int y = 0; y < 480; ++y)
      for (int x = 0; x < 640; ++x)
        if (r.item[static_cast<std::size_t>(y) * 640 + x] == static_cast<int>(k))
          sx += x, sy += y, ++n;
    ASSERT_GT(n, 10) << "cube " << k;
    const Eigen::Vector2d centroid(sx / n, sy / n);
    EXPECT_LT((centroid - Eigen::Vector2d(expected[k].x, expected[k].y)).norm(), 0.5)
        << "cube " << k;
    if (k != 4) {  // off-centre cubes move by many pixels under this lens
      EXPECT_GT((centroid - Eigen::Vector2d(undistorted[k].x, undistorted[k].y)).norm(), 5.0)
          << "cube " << k;
    }
  }
}

TEST(OverlayRenderer, DistortedEdgesFollowTheLens) {
  // A large plate filling most of the image: its border is a curve under distortion. Points on
  // its edges projected by OpenCV must lie on the boundary of the drawn region.
  Camera camera = makeCamera(lookAt({0, 0, 0.5}, {0, 0, 0}, {0, 1, 0}));
  camera.distortion << -0.25, 0.05, 0, 0, 0;
  const modeling::Mesh plate = modeling::makeBox({-0.25, -0.18, -0.01}, {0.25, 0.18, 0.0});
  const RenderResult r = renderOverlay(ColorImage(640, 480), camera, {item(plate, {0, 255, 0})});
  std::vector<Eigen::Vector3d> edge;
  for (int i = 0; i <= 50; ++i) {
    const double s = -1 + 2.0 * i / 50;
    edge.push_back({0.25 * s, -0.18, 0});
    edge.push_back({0.25 * s, 0.18, 0});
    edge.push_back({0.25, 0.18 * s, 0});
    edge.push_back({-0.25, 0.18 * s, 0});
  }
  int checked = 0;
  for (const auto& p : cvProject(camera, edge)) {
    const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
    if (x < 2 || y < 2 || x > 637 || y > 477) continue;
    // Along the boundary both drawn and undrawn pixels lie within 1 px.
    bool drawn = false, empty = false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const bool on = r.item[static_cast<std::size_t>(y + dy) * 640 + (x + dx)] == 0;
        drawn |= on;
        empty |= !on;
      }
    EXPECT_TRUE(drawn && empty) << "edge point " << p;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(OverlayRenderer, TheNearBoxHidesTheFarBoxInEitherOrder) {
  const Camera camera = makeCamera(lookAt({0, 0, 1.0}, {0, 0, 0}, {0, 1, 0}));
  const modeling::Mesh far_box =
      modeling::makeBox({-0.1, -0.1, -0.3}, {0.1, 0.1, -0.1});  // front face z = -0.1
  const modeling::Mesh near_box =
      modeling::makeBox({0.0, -0.05, 0.1}, {0.08, 0.05, 0.2});  // front face z = 0.2
  for (bool near_first : {false, true}) {
    std::vector<OverlayItem> items{item(far_box, {0, 0, 255}), item(near_box, {255, 0, 0})};
    if (near_first) std::swap(items[0], items[1]);
    const int near_id = near_first ? 0 : 1, far_id = 1 - near_id;
    const RenderResult r = renderOverlay(ColorImage(640, 480), camera, items);
    // The near box's centre pixel: camera at z = 1 looks down -z, near front face 0.8 m away.
    const auto centre = camera.project({0.04, 0, 0.2});
    ASSERT_TRUE(centre);
    const std::size_t p =
        static_cast<std::size_t>(std::lround(centre->y())) * 640 + std::lround(centre->x());
    EXPECT_EQ(r.item[p], near_id);
    EXPECT_NEAR(r.depth[p], 0.8, 1e-5);
    const std::uint8_t* bgr = r.image.pixel(static_cast<int>(std::lround(centre->x())),
                                            static_cast<int>(std::lround(centre->y())));
    EXPECT_GT(bgr[2], 200);
    EXPECT_EQ(bgr[0], 0);
    // Where only the far box is, it is seen at its own depth.
    const auto left = camera.project({-0.06, 0, -0.1});
    const std::size_t q =
        static_cast<std::size_t>(std::lround(left->y())) * 640 + std::lround(left->x());
    EXPECT_EQ(r.item[q], far_id);
    EXPECT_NEAR(r.depth[q], 1.1, 1e-5);
    // Nowhere is the far box drawn over a pixel the near box covers when drawn alone.
    const RenderResult alone =
        renderOverlay(ColorImage(640, 480), camera, {item(near_box, {255, 0, 0})});
    int near_pixels = 0;
    for (std::size_t k = 0; k < alone.item.size(); ++k)
      if (alone.item[k] == 0) {
        ++near_pixels;
        EXPECT_EQ(r.item[k], near_id) << k;
      }
    EXPECT_GT(near_pixels, 1000);
  }
}

TEST(OverlayRenderer, GeometryBehindTheCameraIsNotDrawnAndTheNearPlaneClips) {
  const Camera camera =
      makeCamera(Eigen::Isometry3d::Identity());  // looks along +z from the origin
  ColorImage photo(640, 480, 17);
  modeling::Mesh behind;
  behind.vertices = {{-1, -1, -0.5}, {1, -1, -0.5}, {0, 1, -0.2}};
  behind.triangles = {{0, 1, 2}};
  const RenderResult none = renderOverlay(photo, camera, {item(behind, {255, 255, 255})});
  EXPECT_EQ(none.image.bgr, photo.bgr);
  EXPECT_EQ(countItem(none, 0), 0);

  // A triangle reaching from behind the camera to 1 m ahead: only the part in front is drawn,
  // nothing at a depth nearer than the near plane, and its far corner's pixel is covered.
  modeling::Mesh crossing;
  crossing.vertices = {{-0.3, 0.2, -1.0}, {0.3, 0.2, -1.0}, {0.0, 0.2, 1.0}};
  crossing.triangles = {{0, 1, 2}};
  RenderOptions options;
  options.near = 0.05;
  const RenderResult some =
      renderOverlay(photo, camera, {item(crossing, {255, 255, 255})}, options);
  const int drawn = countItem(some, 0);
  EXPECT_GT(drawn, 100);
  for (std::size_t k = 0; k < some.item.size(); ++k)
    if (some.item[k] == 0) {
      EXPECT_GE(some.depth[k], 0.05f * (1 - 1e-6f));
    }
  const auto tip = camera.project({0.0, 0.2, 0.99});
  ASSERT_TRUE(tip);
  EXPECT_EQ(
      some.item[static_cast<std::size_t>(std::lround(tip->y())) * 640 + std::lround(tip->x())], 0);
  // The rows above the plane's horizon line (y = 0.2 ahead, so image rows below the centre) stay
  // empty.
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 640; ++x) EXPECT_NE(some.item[static_cast<std::size_t>(y) * 640 + x], 0);
}

TEST(OverlayRenderer, FlatShadingAndAlphaBlending) {
  const Camera camera = makeCamera(lookAt({0, 0, 1.0}, {0, 0, 0}, {0, 1, 0}));
  // Put the principal point on the face's centre so that the centre pixel is seen face-on.
  const modeling::Mesh box = modeling::makeBox({-0.1, -0.1, -0.1}, {0.1, 0.1, 0.0});
  ColorImage photo(640, 480);
  for (std::size_t k = 0; k < photo.bgr.size(); k += 3)
    photo.bgr[k] = 10, photo.bgr[k + 1] = 20, photo.bgr[k + 2] = 30;
  const Rgb colour{200, 100, 50};
  const RenderResult opaque = renderOverlay(photo, camera, {item(box, colour)});
  const auto centre = camera.project({0, 0, 0});
  const int cx = static_cast<int>(std::lround(centre->x())),
            cy = static_cast<int>(std::lround(centre->y()));
  const std::uint8_t* p = opaque.image.pixel(cx, cy);
  EXPECT_EQ(p[0], 50);
  EXPECT_EQ(p[1], 100);
  EXPECT_EQ(p[2], 200);
  // A face turned by 60° to the view keeps ambient + (1 − ambient) cos 60° of the colour.
  const Eigen::Isometry3d turned(Eigen::AngleAxisd(M_PI / 3, Eigen::Vector3d::UnitY()));
  const modeling::Mesh plate = modeling::makeBox({-0.05, -0.05, -0.001}, {0.05, 0.05, 0.0});
  const RenderResult tilted = renderOverlay(photo, camera, {item(plate, colour, 1, false, turned)});
  RenderOptions defaults;
  // The face's centre is on the optical axis, so the view ray is the axis itself.
  const double s = defaults.ambient + (1 - defaults.ambient) * 0.5;
  const std::uint8_t* q = tilted.image.pixel(cx, cy);
  EXPECT_NEAR(q[2], 200 * s, 3.0);
  EXPECT_NEAR(q[1], 100 * s, 2.0);

  const RenderResult half = renderOverlay(photo, camera, {item(box, colour, 0.5)});
  const std::uint8_t* h = half.image.pixel(cx, cy);
  EXPECT_NEAR(h[0], 0.5 * 10 + 0.5 * 50, 1.0);
  EXPECT_NEAR(h[1], 0.5 * 20 + 0.5 * 100, 1.0);
  EXPECT_NEAR(h[2], 0.5 * 30 + 0.5 * 200, 1.0);
  EXPECT_EQ(half.item[static_cast<std::size_t>(cy) * 640 + cx], 0);
  // Far from the box the photo is untouched.
  EXPECT_EQ(half.image.pixel(5, 5)[0], 10);

  // A transparent box in front of an opaque one tints it; behind it, it is hidden.
  const modeling::Mesh front = modeling::makeBox({-0.05, -0.05, 0.1}, {0.05, 0.05, 0.2});
  const modeling::Mesh back = modeling::makeBox({-0.05, -0.05, -0.4}, {0.05, 0.05, -0.3});
  const RenderResult tint =
      renderOverlay(photo, camera, {item(box, colour), item(front, {0, 0, 255}, 0.5)});
  EXPECT_NEAR(tint.image.pixel(cx, cy)[0], 0.5 * 50 + 0.5 * 255, 1.0);
  EXPECT_EQ(tint.item[static_cast<std::size_t>(cy) * 640 + cx], 1);
  const RenderResult hidden =
      renderOverlay(photo, camera, {item(box, colour), item(back, {0, 0, 255}, 0.5)});
  EXPECT_EQ(hidden.image.bgr, opaque.image.bgr);
}

TEST(OverlayRenderer, OutlinesDarkenTheSilhouette) {
  const Camera camera = makeCamera(lookAt({0.3, -0.4, 0.5}, {0, 0, 0}, {0, 0, 1}));
  const modeling::Mesh box = modeling::makeBox({-0.05, -0.05, -0.05}, {0.05, 0.05, 0.05});
  const Rgb colour{200, 200, 200};
  const RenderResult plain =
      renderOverlay(ColorImage(640, 480), camera, {item(box, colour, 1, false)});
  const RenderResult lined =
      renderOverlay(ColorImage(640, 480), camera, {item(box, colour, 1, true)});
  EXPECT_EQ(plain.item, lined.item);
  const int dark = static_cast<int>(std::lround(200 * RenderOptions{}.outline_darkness));
  int silhouette = 0, crease = 0;
  for (int y = 1; y < 479; ++y)
    for (int x = 1; x < 639; ++x) {
      const std::size_t p = static_cast<std::size_t>(y) * 640 + x;
      if (lined.item[p] != 0) continue;
      const bool border = lined.item[p - 1] < 0 || lined.item[p + 1] < 0 ||
                          lined.item[p - 640] < 0 || lined.item[p + 640] < 0;
      const bool is_dark = lined.image.pixel(x, y)[0] == dark;
      if (border) {
        EXPECT_TRUE(is_dark) << x << "," << y;
        ++silhouette;
      } else if (is_dark) {
        ++crease;  // the three visible faces meet in three crease lines
      }
    }
  EXPECT_GT(silhouette, 200);
  EXPECT_GT(crease, 100);
}

TEST(OverlayRenderer, SameInputSameBytes) {
  Camera camera = makeCamera(lookAt({0.25, -0.3, 0.2}, {0, 0, 0}, {0, 0, 1}));
  camera.distortion << -0.2, 0.05, 0.001, 0.001, 0;
  const modeling::Mesh ball = modeling::makeIcosphere({0, 0, 0.02}, 0.05, 4);
  const modeling::Mesh box = modeling::makeBox({-0.1, -0.1, -0.03}, {0.1, 0.1, -0.01});
  const modeling::Mesh cone = makeFrictionCone({0.05, 0, 0.02}, {-1, 0, 0}, 0.5, 0.05);
  ColorImage photo(640, 480);
  for (std::size_t k = 0; k < photo.bgr.size(); ++k)
    photo.bgr[k] = static_cast<std::uint8_t>((k * 7919) % 251);
  const std::vector<OverlayItem> items{item(box, {90, 90, 90}, 1, true),
                                       item(ball, {250, 200, 20}, 0.6, true),
                                       item(cone, {20, 200, 20}, 0.5, true)};
  const RenderResult a = renderOverlay(photo, camera, items);
  const RenderResult b = renderOverlay(photo, camera, items);
  EXPECT_EQ(a.image.bgr, b.image.bgr);
  EXPECT_EQ(a.item, b.item);
  EXPECT_NE(a.image.bgr, photo.bgr);
}

TEST(OverlayRenderer, BadItemsAreRefused) {
  const Camera camera = makeCamera(Eigen::Isometry3d::Identity());
  const modeling::Mesh box = modeling::makeBox({0, 0, 1}, {0.1, 0.1, 1.1});
  OverlayItem no_mesh;
  EXPECT_THROW(renderOverlay(ColorImage(640, 480), camera, {no_mesh}), std::invalid_argument);
  EXPECT_THROW(renderOverlay(ColorImage(640, 480), camera, {item(box, {1, 1, 1}, 1.5)}),
               std::invalid_argument);
  EXPECT_THROW(renderOverlay(ColorImage(), camera, {item(box, {1, 1, 1})}), std::invalid_argument);
  EXPECT_THROW(renderOverlay(ColorImage(320, 240), camera, {item(box, {1, 1, 1})}),
               std::invalid_argument);
  modeling::Mesh broken = box;
  broken.triangles[5][1] = 8;
  EXPECT_THAT(
      srps::test::thrownMessage<std::invalid_argument>([&] {
        renderOverlay(ColorImage(640, 480), camera,
                      {item(box, {1, 1, 1}), item(broken, {1, 1, 1})});
      }),
      ::testing::HasSubstr("item 1: triangle 5 refers to vertex 8 but the mesh has 8 vertices"));
}

// Signed volume by the divergence theorem, written here independently of the mesh library.
double signedVolume(const modeling::Mesh& mesh) {
  double v = 0;
  for (std::size_t f = 0; f < mesh.triangleCount(); ++f)
    v += mesh.corner(f, 0).dot(mesh.corner(f, 1).cross(mesh.corner(f, 2))) / 6;
  return v;
}

TEST(OverlayMeshes, FrictionConeHasTheFrictionAngle) {
  const Eigen::Vector3d p(0.1, -0.2, 0.3), n = Eigen::Vector3d(1, 2, -2).normalized();
  const double mu = 0.4, h = 0.05;
  const int segments = 32;
  const modeling::Mesh cone = makeFrictionCone(p, n, mu, h, segments);
  EXPECT_EQ(cone.vertices[0], p);
  for (std::size_t i = 1; i <= static_cast<std::size_t>(segments); ++i) {
    const Eigen::Vector3d d = cone.vertices[i] - p;
    EXPECT_NEAR(std::acos(d.normalized().dot(-n)), std::atan(mu), 1e-12);
    EXPECT_NEAR(d.dot(-n), h, 1e-12);
  }
  const double r = mu * h;
  EXPECT_NEAR(signedVolume(cone), h / 3 * segments / 2.0 * r * r * std::sin(2 * M_PI / segments),
              1e-12);
  EXPECT_THROW(makeFrictionCone(p, Eigen::Vector3d::Zero(), mu, h), std::invalid_argument);
}

TEST(OverlayMeshes, CapsuleAndMarkerAreClosedSolids) {
  const Eigen::Vector3d a(0, 0, 0), b(0.3, 0.1, -0.2);
  const double r = 0.04;
  const modeling::Mesh capsule = makeCapsule(a, b, r, 32);
  const double exact = M_PI * r * r * (b - a).norm() + 4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_NEAR(signedVolume(capsule), exact, 0.03 * exact);
  for (const auto& v : capsule.vertices) {
    const double t = std::clamp((v - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    EXPECT_NEAR((v - (a + t * (b - a))).norm(), r, 1e-12);
  }
  const modeling::Mesh marker = makeContactMarker({1, 2, 3}, 0.01);
  EXPECT_NEAR(signedVolume(marker), 4.0 / 3.0 * M_PI * 1e-6, 0.05 * 4.0 / 3.0 * M_PI * 1e-6);
  // A 24-sided prism: n/2 · r² sin(2π/n) · length, outward (positive).
  const modeling::Mesh cylinder = makeCylinder(0.05, 0.2, 24);
  EXPECT_NEAR(signedVolume(cylinder), 12.0 * 0.05 * 0.05 * std::sin(2.0 * M_PI / 24) * 0.2, 1e-15);
  EXPECT_THROW(makeCylinder(0.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace srps::perception
