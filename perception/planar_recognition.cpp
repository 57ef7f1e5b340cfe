#include "perception/planar_recognition.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace srps::perception {
namespace {

cv::Mat grey(const ColorImage& image) {
  if (image.empty()) throw std::invalid_argument("planar recognition needs non-empty images");
  const cv::Mat bgr(image.height, image.width, CV_8UC3,
                    const_cast<std::uint8_t*>(image.bgr.data()));
  cv::Mat out;
  cv::cvtColor(bgr, out, cv::COLOR_BGR2GRAY);
  return out;
}

// A homography that keeps the target a convex quadrilateral with the reference's winding: one
// that folds it or mirrors it is a wrong consensus, not a view of a plane.
bool plausible(const std::array<Eigen::Vector2d, 4>& c) {
  double sign = 0.0;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d a = c[(k + 1) % 4] - c[k], b = c[(k + 2) % 4] - c[(k + 1) % 4];
    const double cross = a.x() * b.y() - a.y() * b.x();
    if (!(std::abs(cross) > 1e-9)) return false;
    if (sign == 0.0) sign = cross;
    if ((cross > 0) != (sign > 0)) return false;
  }
  return sign >
         0;  // image y points down: the reference's corners run clockwise on screen, cross > 0
}

}  // namespace

std::optional<PlanarDetection> findPlanarTarget(const ColorImage& reference,
                                                const ColorImage& scene,
                                                const PlanarMatchOptions& options,
                                                const Camera* camera, double width_m) {
  const cv::Mat ref = grey(reference), img = grey(scene);
  const cv::Ptr<cv::SIFT> sift = cv::SIFT::create();
  std::vector<cv::KeyPoint> ref_points, img_points;
  cv::Mat ref_descriptors, img_descriptors;
  sift->detectAndCompute(ref, cv::noArray(), ref_points, ref_descriptors);
  sift->detectAndCompute(img, cv::noArray(), img_points, img_descriptors);
  if (ref_points.size() < 4 || img_points.size() < 4) return std::nullopt;
  std::vector<std::vector<cv::DMatch>> pairs;
  cv::BFMatcher(cv::NORM_L2).knnMatch(ref_descriptors, img_descriptors, pairs, 2);
  std::vector<cv::Point2f> from, to;
  for (const auto& pair : pairs)
    if (pair.size() == 2 && pair[0].distance < options.ratio * pair[1].distance) {
      from.push_back(ref_points[static_cast<std::size_t>(pair[0].queryIdx)].pt);
      to.push_back(img_points[static_cast<std::size_t>(pair[0].trainIdx)].pt);
    }
  PlanarDetection detection;
  detection.matches = from.size();
  if (from.size() < 4) return std::nullopt;
  // OpenCV's RANSAC draws from its own generator, seeded the same way on every call.
  std::vector<unsigned char> mask;
  const cv::Mat H = cv::findHomography(from, to, cv::RANSAC, options.ransac_px, mask, 5000, 0.999);
  if (H.empty()) return std::nullopt;
  std::vector<cv::Point2f> in_from, in_to;
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) {
      in_from.push_back(from[i]);
      in_to.push_back(to[i]);
    }
  detection.inliers = in_from.size();
  if (static_cast<int>(detection.inliers) < options.min_inliers) return std::nullopt;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) detection.scene_H_reference(r, c) = H.at<double>(r, c);
  const double w = reference.width, h = reference.height;
  const std::array<Eigen::Vector2d, 4> reference_corners = {
      Eigen::Vector2d(0, 0), Eigen::Vector2d(w, 0), Eigen::Vector2d(w, h), Eigen::Vector2d(0, h)};
  for (int k = 0; k < 4; ++k)
    detection.corners[static_cast<std::size_t>(k)] =
        (detection.scene_H_reference * reference_corners[static_cast<std::size_t>(k)].homogeneous())
            .hnormalized();
  if (!plausible(detection.corners)) return std::nullopt;
  double sum = 0.0;
  for (std::size_t i = 0; i < in_from.size(); ++i) {
    const Eigen::Vector2d p =
        (detection.scene_H_reference * Eigen::Vector3d(in_from[i].x, in_from[i].y, 1))
            .hnormalized();
    sum += (p - Eigen::Vector2d(in_to[i].x, in_to[i].y)).squaredNorm();
  }
  detection.inlier_rms_px = std::sqrt(sum / static_cast<double>(in_from.size()));

  if (camera && width_m > 0.0) {
    const double metres_per_px = width_m / w;
    std::vector<cv::Point3f> object;
    for (const cv::Point2f& p : in_from)
      object.emplace_back(static_cast<float>(p.x * metres_per_px),
                          static_cast<float>(p.y * metres_per_px), 0.0f);
    cv::Mat K(3, 3, CV_64F), distortion(1, 5, CV_64F);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) K.at<double>(r, c) = camera->K(r, c);
    for (int k = 0; k < 5; ++k) distortion.at<double>(0, k) = camera->distortion[k];
    cv::Mat rvec, tvec;
    if (cv::solvePnP(object, in_to, K, distortion, rvec, tvec, false, cv::SOLVEPNP_IPPE)) {
      cv::Mat R;
      cv::Rodrigues(rvec, R);
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) pose.linear()(r, c) = R.at<double>(r, c);
        pose.translation()(r) = tvec.at<double>(r);
      }
      std::vector<cv::Point2f> projected;
      cv::projectPoints(object, rvec, tvec, K, distortion, projected);
      double squared = 0.0;
      for (std::size_t i = 0; i < projected.size(); ++i)
        squared += cv::norm(projected[i] - in_to[i]) * cv::norm(projected[i] - in_to[i]);
      detection.pose_rms_px = std::sqrt(squared / static_cast<double>(projected.size()));
      detection.camera_T_target = pose;
    }
  }
  return detection;
}

}  // namespace srps::perception
