#include "carving/camera_refinement.hpp"

#include "carving/detail/model_silhouette.hpp"
#include "modeling/geometry/mesh_from_occupancy.hpp"
#include "modeling/parallel_jobs.hpp"

#include <Eigen/Dense>
#include <opencv2/core.hpp>
#include <opencv2/core/optim.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

namespace srps::carving {

namespace {

// Wraps the mask's pixels without copying; the Mat must not outlive the mask.
cv::Mat wrap(const perception::Mask& mask) {
  return cv::Mat(mask.height, mask.width, CV_8U, const_cast<std::uint8_t*>(mask.pixels.data()));
}

// The motion's parameters in units that move the silhouette by about a pixel each, so that one
// simplex step suits all three: shift (px) and rotation (mrad). No scale: a silhouette drawn a
// pixel wide all round (a threshold, a dilation, a contour's line) cannot be told from a change of
// focal length, and the fit would take one for the other.
struct MotionParameters {
  double x = 0, y = 0, rotation_mrad = 0;
};

// Image rotation about `centre` and shift: silhouette pixel → where it should lie.
Eigen::Matrix3d motion(const MotionParameters& q, const Eigen::Vector2d& centre) {
  const double c = std::cos(q.rotation_mrad * 1e-3), n = std::sin(q.rotation_mrad * 1e-3);
  Eigen::Matrix3d H = Eigen::Matrix3d::Identity();
  H.topLeftCorner<2, 2>() << c, -n, n, c;
  H.topRightCorner<2, 1>() = centre - H.topLeftCorner<2, 2>() * centre + Eigen::Vector2d(q.x, q.y);
  return H;
}

// IoU of the silhouette moved by H with the target, both cut to the region of interest. The moved
// silhouette keeps its bilinear weights (a soft mask: intersection Σ min, union Σ max), so that
// the IoU changes smoothly with a sub-pixel motion and the simplex search converges. At
// `level` 1 both masks are halved first (area-averaged): the fit's first, coarse search costs a
// quarter.
class SilhouetteFit {
 public:
  SilhouetteFit(const perception::Mask& silhouette, const perception::Mask& target) {
    const cv::Mat s = wrap(silhouette), t = wrap(target);
    cv::Rect box = cv::boundingRect(s) | cv::boundingRect(t);
    constexpr int kMargin = 32;  // room for the motions the fit explores
    roi_ = (box + cv::Size(2 * kMargin, 2 * kMargin) - cv::Point(kMargin, kMargin)) &
           cv::Rect(0, 0, silhouette.width, silhouette.height);
    cv::compare(s(roi_), 0, silhouette_[0], cv::CMP_NE);
    cv::compare(t(roi_), 0, target_[0], cv::CMP_NE);
    cv::Moments m = cv::moments(silhouette_[0], true);
    for (cv::Mat* level : {silhouette_, target_})
      cv::resize(level[0], level[1], cv::Size((roi_.width + 1) / 2, (roi_.height + 1) / 2), 0, 0,
                 cv::INTER_AREA);
    centre_ = m.m00 > 0 ? Eigen::Vector2d(roi_.x + m.m10 / m.m00, roi_.y + m.m01 / m.m00)
                        : Eigen::Vector2d(roi_.x + roi_.width / 2.0, roi_.y + roi_.height / 2.0);
  }

  const Eigen::Vector2d& centre() const { return centre_; }

  // H in image coordinates.
  double iou(const Eigen::Matrix3d& H, int level = 0) const {
    // The same motion in the level's coordinates, relative to the region's corner.
    Eigen::Matrix3d to_level = Eigen::Matrix3d::Identity();
    to_level.topLeftCorner<2, 2>() *= level ? 0.5 : 1.0;
    to_level.topRightCorner<2, 1>() =
        -to_level.topLeftCorner<2, 2>() * Eigen::Vector2d(roi_.x, roi_.y);
    const Eigen::Matrix3d M = to_level * H * to_level.inverse();
    const cv::Mat A =
        (cv::Mat_<double>(2, 3) << M(0, 0), M(0, 1), M(0, 2), M(1, 0), M(1, 1), M(1, 2));
    const cv::Mat& silhouette = silhouette_[level];
    const cv::Mat& target = target_[level];
    cv::Mat moved;
    cv::warpAffine(silhouette, moved, A, silhouette.size(), cv::INTER_LINEAR);
    std::uint64_t both = 0, either = 0;
    for (int y = 0; y < moved.rows; ++y) {
      const std::uint8_t* m = moved.ptr<std::uint8_t>(y);
      const std::uint8_t* t = target.ptr<std::uint8_t>(y);
      for (int x = 0; x < moved.cols; ++x) {
        both += std::min(m[x], t[x]);
        either += std::max(m[x], t[x]);
      }
    }
    return either ? static_cast<double>(both) / static_cast<double>(either) : 1.0;
  }

 private:
  cv::Rect roi_;
  cv::Mat silhouette_[2], target_[2];  // 0 / 255 within the region, full and half size
  Eigen::Vector2d centre_;
};

class FitObjective : public cv::MinProblemSolver::Function {
 public:
  explicit FitObjective(std::function<double(const MotionParameters&)> cost)
      : cost_(std::move(cost)) {}
  int getDims() const override { return 3; }
  double calc(const double* x) const override { return cost_({x[0], x[1], x[2]}); }

 private:
  std::function<double(const MotionParameters&)> cost_;
};

struct RoundResult {
  Eigen::Matrix3d H = Eigen::Matrix3d::Identity();  // this round's correction
  double iou_before = 0, iou_after = 0;
};

RoundResult correctView(const std::vector<CarvingView>& views, std::size_t v,
                        const LeafLattice& lattice, const CameraRefinementOptions& options) {
  std::vector<CarvingView> others;
  for (std::size_t u = 0; u < views.size(); ++u)
    if (u != v) others.push_back(views[u]);
  const VisualHull hull = carveVisualHull(others, lattice, {.threads = 1, .progress = {}});
  if (hull.stats.occupied_leaves == 0)
    throw CarvingError("camera refinement: the other views' hull is empty for view " +
                       std::to_string(v) + ": the cameras disagree");
  // The smoothed surface of the leaves, as the B-Rep is made, not the leaf cubes: their projection
  // overshoots the outline by up to half a leaf's diagonal, most where the outline runs diagonally
  // to the leaves, which would pull the fit. Only its projection counts here, so it need not be
  // manifold.
  modeling::Mesh surface = modeling::makeVoxelSurface(hull.occupancy);
  modeling::taubinSmooth(surface, modeling::OccupancyMeshOptions{}.smoothing_iterations);
  const perception::Mask target = projectMesh(surface, views[v].camera);
  const SilhouetteFit fit(views[v].silhouette, target);

  RoundResult result;
  result.iou_before = fit.iou(Eigen::Matrix3d::Identity());
  // Nelder–Mead on the halved masks with steps of two units, then on the full ones with half-unit
  // steps from there.
  cv::Mat x = cv::Mat::zeros(1, 3, CV_64F);
  double cost = 1.0;
  for (const int level : {1, 0}) {
    auto objective = cv::makePtr<FitObjective>([&fit, level](const MotionParameters& q) {
      return 1.0 - fit.iou(motion(q, fit.centre()), level);
    });
    auto solver = cv::DownhillSolver::create(
        objective, cv::Mat(1, 3, CV_64F, cv::Scalar(level ? 2.0 : 0.5)),
        cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS,
                         level ? options.max_fit_evaluations : options.max_fit_evaluations / 3,
                         1e-6));
    cost = solver->minimize(x);
  }
  result.iou_after = 1.0 - cost;
  if (result.iou_after > result.iou_before) {
    result.H = motion({x.at<double>(0), x.at<double>(1), x.at<double>(2)}, fit.centre());
  } else {
    result.iou_after = result.iou_before;
  }
  return result;
}

perception::Camera corrected(const perception::Camera& camera, const Eigen::Matrix3d& H) {
  const perception::ProjectionMatrix P = H.inverse() * camera.projectionMatrix();
  perception::Camera result = perception::cameraFromProjection(P, camera.width, camera.height);
  // Distortion stays in the camera's own normalised coordinates: exact for a shift, close for a
  // roll of a few milliradians.
  result.distortion = camera.distortion;
  return result;
}

}  // namespace

CameraRefinement refineCameras(const std::vector<CarvingView>& views,
                               const modeling::AlignedBox& volume,
                               const CameraRefinementOptions& options) {
  if (views.size() < 3)
    throw CarvingError("camera refinement needs at least three views, got " +
                       std::to_string(views.size()));
  const LeafLattice lattice = makeLattice(volume, options.resolution);
  CameraRefinement result{views, std::vector<ViewCorrection>(views.size())};
  std::vector<Eigen::Matrix3d> total(views.size(), Eigen::Matrix3d::Identity());
  const unsigned threads = threadCount(options.threads);

  for (int round = 0; round < options.rounds; ++round) {
    std::vector<RoundResult> rounds(views.size());
    forEachParallel(views.size(), threads, [&](std::size_t v) {
      rounds[v] = correctView(result.views, v, lattice, options);
    });

    for (std::size_t v = 0; v < views.size(); ++v) {
      if (round == 0) result.corrections[v].iou_before = rounds[v].iou_before;
      result.corrections[v].iou_after = rounds[v].iou_after;
      total[v] = rounds[v].H * total[v];
      result.views[v].camera = corrected(views[v].camera, total[v]);
    }
  }

  for (std::size_t v = 0; v < views.size(); ++v) {
    const Eigen::Matrix3d& H = total[v];
    const perception::Mask& silhouette = views[v].silhouette;
    const cv::Rect box = cv::boundingRect(wrap(silhouette));
    const cv::Moments m = cv::moments(wrap(silhouette), true);
    const Eigen::Vector2d centroid =
        m.m00 > 0 ? Eigen::Vector2d(m.m10 / m.m00, m.m01 / m.m00) : Eigen::Vector2d::Zero();
    ViewCorrection& c = result.corrections[v];
    const Eigen::Matrix2d A = H.topLeftCorner<2, 2>();
    c.rotation_rad = std::atan2(A(1, 0), A(0, 0));
    c.shift_px = A * centroid + H.topRightCorner<2, 1>() - centroid;
    for (const Eigen::Vector2d& corner :
         {Eigen::Vector2d(box.x, box.y), Eigen::Vector2d(box.x + box.width, box.y),
          Eigen::Vector2d(box.x, box.y + box.height),
          Eigen::Vector2d(box.x + box.width, box.y + box.height)})
      c.largest_motion_px =
          std::max(c.largest_motion_px, (A * corner + H.topRightCorner<2, 1>() - corner).norm());
  }
  return result;
}

}  // namespace srps::carving
