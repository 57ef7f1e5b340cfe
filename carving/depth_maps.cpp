#include "carving/depth_maps.hpp"

#include "carving/detail/pinhole.hpp"
#include "modeling/parallel_jobs.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace srps::carving {
namespace {

// Half the span (pixels) over which a depth map's gradient gives the surface's normal: wide
// enough that the depth's own noise does not tilt it.
constexpr int kNormalBaselinePx = 2;

cv::Matx33d toCv(const Eigen::Matrix3d& m) {
  cv::Matx33d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m(r, c);
  return out;
}

// A view as the sweep needs it: grey levels and silhouette through the ideal pinhole.
struct PinholeView {
  cv::Mat1f grey;
  cv::Mat1b silhouette;  // 255 object
  Pinhole pinhole;
};

PinholeView pinholeView(const CarvingView& view, const perception::ColorImage& colour) {
  const perception::Camera& camera = view.camera;
  cv::Mat bgr(colour.height, colour.width, CV_8UC3, const_cast<std::uint8_t*>(colour.bgr.data()));
  cv::Mat grey8;
  cv::cvtColor(bgr, grey8, cv::COLOR_BGR2GRAY);
  cv::Mat silhouette(view.silhouette.height, view.silhouette.width, CV_8U,
                     const_cast<std::uint8_t*>(view.silhouette.pixels.data()));
  silhouette = silhouette != 0;
  PinholeView out{{}, {}, Pinhole(camera)};
  if (!camera.distortion.isZero()) {
    const cv::Matx33d K = toCv(camera.K);
    std::vector<double> distortion(camera.distortion.data(), camera.distortion.data() + 5);
    cv::Mat map_x, map_y;
    cv::initUndistortRectifyMap(K, distortion, cv::noArray(), K, grey8.size(), CV_32FC1, map_x,
                                map_y);
    cv::Mat grey_pinhole, silhouette_pinhole;
    cv::remap(grey8, grey_pinhole, map_x, map_y, cv::INTER_LINEAR);
    cv::remap(silhouette, silhouette_pinhole, map_x, map_y, cv::INTER_NEAREST);
    grey8 = grey_pinhole;
    silhouette = silhouette_pinhole;
  }
  grey8.convertTo(out.grey, CV_32F);
  out.silhouette = silhouette;
  return out;
}

Eigen::Vector3d viewingDirection(const perception::Camera& camera) {
  return camera.world_T_camera.linear().col(2);
}

// The neighbours of view `r` nearest to it in viewing direction within the allowed angles.
std::vector<std::size_t> neighboursOf(const std::vector<CarvingView>& views, std::size_t r,
                                      const DepthMapOptions& options) {
  std::vector<std::pair<double, std::size_t>> candidates;
  const Eigen::Vector3d axis = viewingDirection(views[r].camera);
  for (std::size_t n = 0; n < views.size(); ++n) {
    if (n == r) continue;
    const double angle =
        std::acos(std::clamp(axis.dot(viewingDirection(views[n].camera)), -1.0, 1.0));
    if (angle >= options.min_neighbour_angle && angle <= options.max_neighbour_angle)
      candidates.emplace_back(angle, n);
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < candidates.size() && static_cast<int>(i) < options.neighbours; ++i)
    out.push_back(candidates[i].second);
  return out;
}

// The homography taking a reference pixel to the neighbour's pixel of the point at camera depth
// `depth` on its ray: H = depth · A + b e₃ᵀ.
struct PlaneHomography {
  Eigen::Matrix3d A;
  Eigen::Vector3d b;
  Eigen::Matrix3d at(double depth) const {
    Eigen::Matrix3d H = depth * A;
    H.col(2) += b;
    return H;
  }
};

PlaneHomography planeHomography(const Pinhole& ref, const Pinhole& neighbour) {
  return {neighbour.K * neighbour.camera_R_world * ref.world_R_camera * ref.K_inv,
          neighbour.K * neighbour.camera_R_world * (ref.eye - neighbour.eye)};
}

cv::Mat1f box(const cv::Mat1f& image, int radius) {
  cv::Mat1f out;
  cv::boxFilter(image, out, CV_32F, cv::Size(2 * radius + 1, 2 * radius + 1), cv::Point(-1, -1),
                true, cv::BORDER_REPLICATE);
  return out;
}

// The depths between which the visual hull lies at each pixel of a view: the nearest and the
// farthest surface leaf centre projected there, widened by half a leaf's diagonal and spread over
// a leaf's footprint. Pixels no leaf covers have near = +inf, far = 0.
struct HullDepths {
  cv::Mat1f near, far;
};

HullDepths hullDepths(const PinholeView& view, const std::vector<Eigen::Vector3d>& surface,
                      double leaf_size) {
  HullDepths out{cv::Mat1f(view.grey.size(), std::numeric_limits<float>::infinity()),
                 cv::Mat1f(view.grey.size(), 0.0f)};
  double nearest = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& centre : surface) {
    double depth = 0;
    int x = 0, y = 0;
    if (!view.pinhole.project(centre, depth, x, y)) continue;
    out.near(y, x) = std::min(out.near(y, x), static_cast<float>(depth));
    out.far(y, x) = std::max(out.far(y, x), static_cast<float>(depth));
    nearest = std::min(nearest, depth);
  }
  if (!std::isfinite(nearest)) return out;
  const double half_diagonal = leaf_size * std::sqrt(3.0) / 2;
  const double focal = std::max(view.pinhole.K(0, 0), view.pinhole.K(1, 1));
  const int radius = static_cast<int>(std::ceil(focal * half_diagonal / nearest)) + 1;
  const cv::Mat kernel =
      cv::getStructuringElement(cv::MORPH_RECT, {2 * radius + 1, 2 * radius + 1});
  cv::erode(out.near, out.near, kernel, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  cv::dilate(out.far, out.far, kernel, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  out.near -= static_cast<float>(half_diagonal);
  out.far += static_cast<float>(half_diagonal);
  return out;
}

// A window is matched where the neighbour's image holds the whole of it: the image of its centre
// (x, y) through `H` lies a window's radius (and a pixel for the interpolation) inside the border.
bool holdsWindow(const cv::Matx33d& H, int x, int y, const cv::Mat1f& image, int radius) {
  const double w = H(2, 0) * x + H(2, 1) * y + H(2, 2);
  if (!(w > 0)) return false;
  const double u = (H(0, 0) * x + H(0, 1) * y + H(0, 2)) / w;
  const double v = (H(1, 0) * x + H(1, 1) * y + H(1, 2)) / w;
  const double lo = radius + 1;
  return u >= lo && v >= lo && u <= image.cols - radius - 2 && v <= image.rows - radius - 2;
}

DepthMap sweepView(const std::vector<PinholeView>& pinholes, std::size_t r,
                   const std::vector<std::size_t>& neighbours,
                   const std::vector<Eigen::Vector3d>& surface, double leaf_size,
                   const DepthMapOptions& options) {
  const PinholeView& ref = pinholes[r];
  DepthMap map;
  map.width = ref.grey.cols;
  map.height = ref.grey.rows;
  const std::size_t pixels = static_cast<std::size_t>(map.width) * map.height;
  map.depth.assign(pixels, 0.0f);
  map.correlation.assign(pixels, 0.0f);
  for (std::size_t n : neighbours) map.neighbours.push_back(static_cast<int>(n));
  if (neighbours.size() < 2) return map;

  // Pixels whose whole window is object, with texture enough to correlate.
  const int radius = options.window_radius_px;
  const cv::Mat kernel =
      cv::getStructuringElement(cv::MORPH_RECT, {2 * radius + 1, 2 * radius + 1});
  cv::Mat1b inside;
  cv::erode(ref.silhouette, inside, kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, 0);
  const HullDepths hull = hullDepths(ref, surface, leaf_size);
  inside.setTo(0, hull.near == std::numeric_limits<float>::infinity());
  const cv::Rect roi = cv::boundingRect(inside);
  if (roi.empty()) return map;
  double near = 0, far = 0;
  cv::minMaxLoc(hull.near, &near, nullptr, nullptr, nullptr, inside);
  cv::minMaxLoc(hull.far, nullptr, &far, nullptr, nullptr, inside);
  near = std::max(near, 1e-3 * far);
  if (!(far > near)) return map;

  const cv::Rect window_roi = (roi + cv::Size(2 * radius, 2 * radius)) - cv::Point(radius, radius);
  const cv::Rect padded = window_roi & cv::Rect(0, 0, map.width, map.height);
  const cv::Mat1f I = ref.grey(padded);
  const cv::Mat1f mean_I = box(I, radius);
  const cv::Mat1f mean_II = box(I.mul(I), radius);
  const cv::Mat1f near_at = hull.near(padded), far_at = hull.far(padded);
  const cv::Mat1b inside_at = inside(padded);

  std::vector<PlaneHomography> homographies;
  for (std::size_t n : neighbours)
    homographies.push_back(planeHomography(ref.pinhole, pinholes[n].pinhole));
  // Planes uniform in inverse depth, as many as the largest image motion across the range needs.
  double motion = 0.0;
  for (const PlaneHomography& h : homographies)
    for (const cv::Point& p :
         {roi.tl(), roi.br(), cv::Point(roi.x + roi.width / 2, roi.y + roi.height / 2)}) {
      const Eigen::Vector3d pixel(p.x, p.y, 1.0);
      const Eigen::Vector3d a = h.at(near) * pixel, b = h.at(far) * pixel;
      if (a.z() <= 0 || b.z() <= 0) continue;
      motion = std::max(motion, (a.hnormalized() - b.hnormalized()).norm());
    }
  const int planes = std::clamp(static_cast<int>(std::ceil(motion / options.plane_step_px)) + 1, 2,
                                options.max_planes);
  map.plane_spacing = (far - near) / (planes - 1);
  map.planes = planes;

  const std::size_t count = neighbours.size();
  // Per neighbour at the current plane: the homography from the area to its image, and the box
  // means of its warped image, its square and its product with the reference.
  std::vector<cv::Matx33d> to_other(count);
  std::vector<unsigned char> all_inside(count);  // every window of the area lies in its image
  std::vector<cv::Mat1f> mean_J(count), mean_JJ(count), mean_IJ(count);
  // Per pixel: the best score, its plane, and the scores of the planes either side of it (for a
  // parabola through the three: depth finer than the planes' spacing).
  cv::Mat1f best(padded.size(), -1.0f), before_best(padded.size(), -1.0f),
      after_best(padded.size(), -1.0f), last(padded.size(), -1.0f);
  cv::Mat1i best_plane(padded.size(), -1), last_plane(padded.size(), -2);
  const auto inverseDepth = [&](double plane) {
    return 1.0 / far + (1.0 / near - 1.0 / far) * plane / (planes - 1);
  };
  for (int plane = 0; plane < planes; ++plane) {
    const float depth = static_cast<float>(1.0 / inverseDepth(plane));
    // Only the pixels where the plane passes through the hull are matched at it: the band of the
    // view those are in, with the margin their windows need.
    const cv::Mat1b active = inside_at & (near_at <= depth) & (far_at >= depth);
    const cv::Rect band = cv::boundingRect(active);
    if (band.empty()) continue;
    const cv::Rect area = ((band + cv::Size(2 * radius, 2 * radius)) - cv::Point(radius, radius)) &
                          cv::Rect(0, 0, padded.width, padded.height);
    const Eigen::Matrix3d to_area =
        (Eigen::Matrix3d() << 1, 0, padded.x + area.x, 0, 1, padded.y + area.y, 0, 0, 1).finished();
    const cv::Mat1f I_area = I(area);
    for (std::size_t n = 0; n < count; ++n) {
      to_other[n] = toCv(homographies[n].at(depth) * to_area);
      // The area's image is the convex quadrilateral of its corners' (where w > 0 at all four).
      all_inside[n] = true;
      for (const cv::Point& corner :
           {cv::Point(0, 0), cv::Point(area.width - 1, 0), cv::Point(0, area.height - 1),
            cv::Point(area.width - 1, area.height - 1)})
        all_inside[n] = all_inside[n] && holdsWindow(to_other[n], corner.x, corner.y,
                                                     pinholes[neighbours[n]].grey, radius);
      cv::Mat1f J;
      cv::warpPerspective(pinholes[neighbours[n]].grey, J, to_other[n], area.size(),
                          cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT, 0);
      mean_J[n] = box(J, radius);
      mean_JJ[n] = box(J.mul(J), radius);
      mean_IJ[n] = box(I_area.mul(J), radius);
    }
    // The correlations are needed at the active pixels only, a fraction of the area the box
    // filters need.
    for (int y = 0; y < area.height; ++y)
      for (int x = 0; x < area.width; ++x) {
        const int py = y + area.y, px = x + area.x;
        if (!active(py, px)) continue;
        const float mI = mean_I(py, px);
        const float var_I = mean_II(py, px) - mI * mI;
        float first = -2.0f, second = -2.0f;
        for (std::size_t n = 0; n < count; ++n) {
          if (!all_inside[n] &&
              !holdsWindow(to_other[n], x, y, pinholes[neighbours[n]].grey, radius))
            continue;
          const float mJ = mean_J[n](y, x);
          const float var_J = mean_JJ[n](y, x) - mJ * mJ;
          const float cov = mean_IJ[n](y, x) - mI * mJ;
          const float denominator = var_I * var_J;
          const float c = denominator > 1e-6f ? cov / std::sqrt(denominator) : -1.0f;
          if (c > first) {
            second = first;
            first = c;
          } else if (c > second) {
            second = c;
          }
        }
        const float score = second < -1.5f ? -1.0f : 0.5f * (first + second);
        if (score > best(py, px)) {
          best(py, px) = score;
          best_plane(py, px) = plane;
          before_best(py, px) = last_plane(py, px) == plane - 1 ? last(py, px) : -1.0f;
          after_best(py, px) = -1.0f;
        } else if (best_plane(py, px) == plane - 1) {
          after_best(py, px) = score;
        }
        last(py, px) = score;
        last_plane(py, px) = plane;
      }
  }

  const float min_variance = static_cast<float>(options.min_texture * options.min_texture);
  for (int y = 0; y < padded.height; ++y)
    for (int x = 0; x < padded.width; ++x) {
      const int ix = x + padded.x, iy = y + padded.y;
      if (!inside(iy, ix)) continue;
      if (mean_II(y, x) - mean_I(y, x) * mean_I(y, x) < min_variance) continue;
      if (best(y, x) < options.min_correlation) continue;
      const std::size_t p = static_cast<std::size_t>(iy) * map.width + ix;
      double offset = 0.0;
      const double a = before_best(y, x), b = best(y, x), c = after_best(y, x);
      if (a > -1.0 && c > -1.0 && a - 2 * b + c < 0) offset = 0.5 * (a - c) / (a - 2 * b + c);
      map.depth[p] =
          static_cast<float>(1.0 / inverseDepth(best_plane(y, x) + std::clamp(offset, -0.5, 0.5)));
      map.correlation[p] = best(y, x);
    }

  // The surface a depth map measures faces its camera; where the map's own gradient says that it
  // is seen at a grazing angle, the fronto-parallel windows did not match it (a window there spans
  // a long stretch of depth) and the depth is dropped.
  const double min_cosine = std::cos(options.max_surface_angle);
  const auto point = [&](int x, int y) -> Eigen::Vector3d {
    return ref.pinhole.cameraPoint(x, y, map.at(x, y));
  };
  std::vector<float> kept(pixels, 0.0f);
  const int h = kNormalBaselinePx;
  for (int y = h; y + h < map.height; ++y)
    for (int x = h; x + h < map.width; ++x) {
      if (map.at(x, y) <= 0 || map.at(x - h, y) <= 0 || map.at(x + h, y) <= 0 ||
          map.at(x, y - h) <= 0 || map.at(x, y + h) <= 0)
        continue;
      const Eigen::Vector3d normal =
          (point(x + h, y) - point(x - h, y)).cross(point(x, y + h) - point(x, y - h));
      const Eigen::Vector3d ray = point(x, y);
      if (std::abs(normal.dot(ray)) < min_cosine * normal.norm() * ray.norm()) continue;
      kept[static_cast<std::size_t>(y) * map.width + x] = map.at(x, y);
      ++map.depths;
    }
  for (std::size_t p = 0; p < pixels; ++p)
    if (kept[p] <= 0) map.correlation[p] = 0.0f;
  map.depth = std::move(kept);
  return map;
}

}  // namespace

std::vector<DepthMap> planeSweepDepthMaps(const std::vector<CarvingView>& views,
                                          const std::vector<perception::ColorImage>& colours,
                                          const modeling::VoxelGrid& hull,
                                          const LeafLattice& lattice,
                                          const DepthMapOptions& options) {
  checkCarvingViews(views);
  if (views.size() < 2)
    throw CarvingError("stereo needs at least two views, got " + std::to_string(views.size()));
  if (colours.size() != views.size())
    throw CarvingError("stereo got " + std::to_string(colours.size()) + " colour images for " +
                       std::to_string(views.size()) + " views");
  for (std::size_t v = 0; v < views.size(); ++v)
    if (colours[v].width != views[v].camera.width || colours[v].height != views[v].camera.height)
      throw CarvingError("view " + std::to_string(v) + ": its colour image is " +
                         std::to_string(colours[v].width) + "x" +
                         std::to_string(colours[v].height) + ", its camera " +
                         std::to_string(views[v].camera.width) + "x" +
                         std::to_string(views[v].camera.height));

  // The hull's surface leaves bound every view's depths.
  std::vector<Eigen::Vector3d> surface;
  for (int k = 0; k < hull.nz; ++k)
    for (int j = 0; j < hull.ny; ++j)
      for (int i = 0; i < hull.nx; ++i)
        if (hull.onSurface(i, j, k)) surface.push_back(lattice.leafCentre(i, j, k));

  std::vector<PinholeView> pinholes;
  for (const CarvingView& view : views) pinholes.push_back({{}, {}, Pinhole(view.camera)});
  std::vector<DepthMap> maps(views.size());
  const unsigned threads = threadCount(options.threads);
  forEachParallel(views.size(), threads,
                  [&](std::size_t v) { pinholes[v] = pinholeView(views[v], colours[v]); });
  forEachParallel(views.size(), threads, [&](std::size_t v) {
    maps[v] = sweepView(pinholes, v, neighboursOf(views, v, options), surface, lattice.leaf_size,
                        options);
  });
  return maps;
}

}  // namespace srps::carving
