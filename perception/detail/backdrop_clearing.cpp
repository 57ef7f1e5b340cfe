#include "perception/detail/backdrop_clearing.hpp"

#include <Eigen/Dense>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <string>

namespace srps::perception {

namespace {

cv::Mat disk(int radius) {
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1));
}

// A Gaussian colour model: mean and inverse covariance of the samples.
struct ColourModel {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inverse_covariance = Eigen::Matrix3d::Identity();

  double distance(const Eigen::Vector3d& c) const {
    const Eigen::Vector3d d = c - mean;
    return std::sqrt(std::max(0.0, d.dot(inverse_covariance * d)));
  }
};

ColourModel fitModel(const cv::Mat& lab, const cv::Mat& where, std::size_t& count) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  count = 0;
  for (int y = 0; y < lab.rows; ++y) {
    const cv::Vec3f* row = lab.ptr<cv::Vec3f>(y);
    const std::uint8_t* in = where.ptr<std::uint8_t>(y);
    for (int x = 0; x < lab.cols; ++x)
      if (in[x]) {
        const Eigen::Vector3d c(row[x][0], row[x][1], row[x][2]);
        sum += c;
        outer += c * c.transpose();
        ++count;
      }
  }
  ColourModel model;
  if (count == 0) return model;
  const double n = static_cast<double>(count);
  model.mean = sum / n;
  Eigen::Matrix3d covariance = outer / n - model.mean * model.mean.transpose();
  // A backdrop of one flat colour has a near-singular covariance; a floor of 1 Lab unit² keeps the
  // distance finite without widening a textured model noticeably.
  covariance += Eigen::Matrix3d::Identity();
  model.inverse_covariance = covariance.inverse();
  return model;
}

}  // namespace

BackdropClearing clearBackdrop(const Mask& silhouette, const ColorImage& image,
                               const BackdropClearingOptions& options) {
  if (silhouette.width != image.width || silhouette.height != image.height)
    throw SilhouetteError("clearBackdrop: the silhouette is " + std::to_string(silhouette.width) +
                          "x" + std::to_string(silhouette.height) + " but the image is " +
                          std::to_string(image.width) + "x" + std::to_string(image.height));
  BackdropClearing result{silhouette, 0};
  const cv::Mat full(silhouette.height, silhouette.width, CV_8U,
                     const_cast<std::uint8_t*>(silhouette.pixels.data()));
  const cv::Rect bounds = cv::boundingRect(full);
  if (bounds.empty()) return result;
  // Everything happens in the silhouette's box grown by the outer band.
  const int reach = options.band_gap_px + options.band_width_px + 1;
  const cv::Rect roi = (bounds + cv::Size(2 * reach, 2 * reach) - cv::Point(reach, reach)) &
                       cv::Rect(0, 0, silhouette.width, silhouette.height);
  cv::Mat inside;
  cv::compare(full(roi), 0, inside, cv::CMP_NE);

  cv::Mat near_out, far_out, near_in, far_in;
  cv::dilate(inside, near_out, disk(options.band_gap_px));
  cv::dilate(inside, far_out, disk(options.band_gap_px + options.band_width_px));
  cv::erode(inside, near_in, disk(options.band_gap_px));
  cv::erode(inside, far_in, disk(options.band_gap_px + options.band_width_px));
  const cv::Mat outer_band = far_out & ~near_out, inner_band = near_in & ~far_in;

  const cv::Mat bgr(image.height, image.width, CV_8UC3,
                    const_cast<std::uint8_t*>(image.bgr.data()));
  cv::Mat lab;
  bgr(roi).convertTo(lab, CV_32F, 1.0 / 255.0);
  cv::cvtColor(lab, lab, cv::COLOR_BGR2Lab);

  std::size_t backdrop_samples = 0, object_samples = 0;
  const ColourModel backdrop = fitModel(lab, outer_band, backdrop_samples);
  const ColourModel object = fitModel(lab, inner_band, object_samples);
  if (backdrop_samples < options.min_band_pixels || object_samples < options.min_band_pixels)
    return result;

  cv::Mat cleared(inside.size(), CV_8U, cv::Scalar(0));
  for (int y = 0; y < lab.rows; ++y) {
    const cv::Vec3f* row = lab.ptr<cv::Vec3f>(y);
    const std::uint8_t* in = inside.ptr<std::uint8_t>(y);
    std::uint8_t* out = cleared.ptr<std::uint8_t>(y);
    for (int x = 0; x < lab.cols; ++x) {
      if (!in[x]) continue;
      const Eigen::Vector3d c(row[x][0], row[x][1], row[x][2]);
      const double to_backdrop = backdrop.distance(c);
      if (to_backdrop <= options.max_backdrop_distance && to_backdrop < object.distance(c))
        out[x] = 255;
    }
  }
  if (options.opening_radius_px > 0)
    cv::morphologyEx(cleared, cleared, cv::MORPH_OPEN, disk(options.opening_radius_px));

  for (int y = 0; y < cleared.rows; ++y) {
    const std::uint8_t* c = cleared.ptr<std::uint8_t>(y);
    std::uint8_t* target =
        result.mask.pixels.data() + static_cast<std::size_t>(y + roi.y) * silhouette.width + roi.x;
    for (int x = 0; x < cleared.cols; ++x)
      if (c[x] && target[x]) {
        target[x] = 0;
        ++result.cleared_pixels;
      }
  }
  return result;
}

}  // namespace srps::perception
