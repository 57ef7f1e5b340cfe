#include "perception/calibration.hpp"

#include <Eigen/Eigenvalues>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <system_error>

namespace srps::perception {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& message) { throw CalibrationError(message); }

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  return s;
}

const std::map<std::string, int>& dictionaries() {
  static const std::map<std::string, int> names{{"4X4_50", cv::aruco::DICT_4X4_50},
                                                {"4X4_100", cv::aruco::DICT_4X4_100},
                                                {"4X4_250", cv::aruco::DICT_4X4_250},
                                                {"4X4_1000", cv::aruco::DICT_4X4_1000},
                                                {"5X5_50", cv::aruco::DICT_5X5_50},
                                                {"5X5_100", cv::aruco::DICT_5X5_100},
                                                {"5X5_250", cv::aruco::DICT_5X5_250},
                                                {"5X5_1000", cv::aruco::DICT_5X5_1000},
                                                {"6X6_50", cv::aruco::DICT_6X6_50},
                                                {"6X6_100", cv::aruco::DICT_6X6_100},
                                                {"6X6_250", cv::aruco::DICT_6X6_250},
                                                {"6X6_1000", cv::aruco::DICT_6X6_1000},
                                                {"7X7_50", cv::aruco::DICT_7X7_50},
                                                {"7X7_100", cv::aruco::DICT_7X7_100},
                                                {"7X7_250", cv::aruco::DICT_7X7_250},
                                                {"7X7_1000", cv::aruco::DICT_7X7_1000},
                                                {"ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL},
                                                {"APRILTAG_16H5", cv::aruco::DICT_APRILTAG_16h5},
                                                {"APRILTAG_25H9", cv::aruco::DICT_APRILTAG_25h9},
                                                {"APRILTAG_36H10", cv::aruco::DICT_APRILTAG_36h10},
                                                {"APRILTAG_36H11", cv::aruco::DICT_APRILTAG_36h11}};
  return names;
}

cv::Ptr<cv::aruco::Dictionary> dictionaryOf(const CalibrationBoard& board) {
  std::string name = upper(board.dictionary);
  if (name.rfind("DICT_", 0) == 0) name = name.substr(5);
  const auto found = dictionaries().find(name);
  if (found == dictionaries().end()) {
    std::string known;
    for (const auto& [key, value] : dictionaries()) known += (known.empty() ? "" : ", ") + key;
    fail("unknown ArUco dictionary '" + board.dictionary + "' (known: " + known + ")");
  }
  return cv::aruco::getPredefinedDictionary(found->second);
}

cv::Ptr<cv::aruco::CharucoBoard> charucoOf(const CalibrationBoard& board) {
  return cv::aruco::CharucoBoard::create(board.columns, board.rows,
                                         static_cast<float>(board.square),
                                         static_cast<float>(board.marker), dictionaryOf(board));
}

cv::Mat wrap(const ColorImage& image) {
  return cv::Mat(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.bgr.data()));
}

Eigen::Isometry3d poseOf(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) pose.linear()(r, c) = R.at<double>(r, c);
    pose.translation()[r] = tvec.at<double>(r);
  }
  return pose;
}

cv::Mat cameraMatrixOf(const Camera& camera) {
  cv::Mat K(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) K.at<double>(r, c) = camera.K(r, c);
  return K;
}

cv::Mat distortionOf(const Camera& camera) {
  cv::Mat d(1, 5, CV_64F);
  for (int i = 0; i < 5; ++i) d.at<double>(i) = camera.distortion[i];
  return d;
}

// Board corners collinear (or all at one point) leave a planar calibration without a homography.
bool collinear(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p.head<2>();
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const auto& p : points) scatter += (p.head<2>() - mean) * (p.head<2>() - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter);
  return !(eig.eigenvalues()[0] > 1e-12 * std::max(eig.eigenvalues()[1], 1e-300));
}

std::string sizeText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

void checkDetection(const BoardDetection& detection, const CalibrationBoard& board,
                    const std::string& label) {
  if (detection.ids.size() != detection.image_points.size())
    fail(label + ": " + std::to_string(detection.ids.size()) + " corner ids for " +
         std::to_string(detection.image_points.size()) + " image points");
  const int count = board.cornersX() * board.cornersY();
  std::set<int> seen;
  for (std::size_t i = 0; i < detection.ids.size(); ++i) {
    const int id = detection.ids[i];
    if (id < 0 || id >= count)
      fail(label + ": corner id " + std::to_string(id) + " is outside the board's " +
           std::to_string(count) + " corners (" + board.describe() + ")");
    if (!seen.insert(id).second)
      fail(label + ": corner id " + std::to_string(id) + " appears twice");
    if (!detection.image_points[i].allFinite())
      fail(label + ": corner " + std::to_string(id) + " is not finite");
  }
}

// findChessboardCorners may list the corners from either end. When the number of squares
// along x plus along y is odd, the two outer corner squares at the ends of the list differ in
// colour, which fixes the order: the first corner is the one next to the black outer square (as
// renderBoardImage draws it). Each outer square is sampled at its centre, half a diagonal step
// beyond its corner; when either lies off the image the order is left as found. OpenCV 4.6
// already reports asymmetric boards in this order; the check pins the convention the board frame
// is defined by, whatever the detector's version.
bool firstCornerOnWhite(const cv::Mat& grey, const std::vector<cv::Point2f>& corners,
                        const CalibrationBoard& board) {
  const int nx = board.cornersX(), ny = board.cornersY();
  if ((nx + ny) % 2 == 0 || nx < 2 || ny < 2)
    return false;  // (nx + 1) + (ny + 1) squares: odd sum ⇔ asymmetric
  const auto outside = [&](int corner, int inner) -> std::optional<double> {
    const cv::Point2f p = corners[static_cast<std::size_t>(corner)];
    const cv::Point2f q = corners[static_cast<std::size_t>(inner)];
    const cv::Point2f s = p + 0.5f * (p - q);
    const int x = static_cast<int>(std::lround(s.x)), y = static_cast<int>(std::lround(s.y));
    if (x < 1 || y < 1 || x >= grey.cols - 1 || y >= grey.rows - 1) return std::nullopt;
    return cv::mean(grey(cv::Rect(x - 1, y - 1, 3, 3)))[0];
  };
  const int last = nx * ny - 1;
  const auto first_square = outside(0, nx + 1);
  const auto last_square = outside(last, last - nx - 1);
  return first_square && last_square && *first_square > *last_square;
}

}  // namespace

int CalibrationBoard::cornersX() const {
  return type == BoardType::chessboard ? columns : columns - 1;
}
int CalibrationBoard::cornersY() const { return type == BoardType::chessboard ? rows : rows - 1; }

Eigen::Vector3d CalibrationBoard::corner(int id) const {
  const int nx = std::max(cornersX(), 1);
  return {(id % nx) * square, (id / nx) * square, 0.0};
}

std::string CalibrationBoard::describe() const {
  std::ostringstream s;
  s << columns << 'x' << rows << (type == BoardType::chessboard ? " chessboard" : " ChArUco board")
    << ", " << square * 1000 << " mm squares";
  if (type == BoardType::charuco) s << ", " << marker * 1000 << " mm " << dictionary << " markers";
  return s.str();
}

void validateBoard(const CalibrationBoard& board) {
  const bool chess = board.type == BoardType::chessboard;
  if (chess && (board.columns < 2 || board.rows < 2))
    fail("a chessboard needs at least 2x2 inner corners, got " +
         sizeText(board.columns, board.rows));
  if (!chess && (board.columns < 2 || board.rows < 2))
    fail("a ChArUco board needs at least 2x2 squares, got " + sizeText(board.columns, board.rows));
  if (!(board.square > 0) || !std::isfinite(board.square))
    fail("board square size must be a positive length in metres, got " +
         std::to_string(board.square));
  if (!chess) {
    if (!(board.marker > 0) || !(board.marker < board.square))
      fail("ChArUco marker size must be positive and smaller than the square (" +
           std::to_string(board.square) + " m), got " + std::to_string(board.marker));
    const auto dictionary = dictionaryOf(board);
    const int markers = board.columns * board.rows / 2;
    if (dictionary->bytesList.rows < markers)
      fail("ArUco dictionary " + board.dictionary + " has " +
           std::to_string(dictionary->bytesList.rows) + " markers but a " +
           sizeText(board.columns, board.rows) + " ChArUco board needs " + std::to_string(markers));
  }
}

std::optional<BoardDetection> detectBoard(const ColorImage& image, const CalibrationBoard& board) {
  validateBoard(board);
  if (image.empty() || image.bgr.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    fail("detectBoard: image has inconsistent size " + sizeText(image.width, image.height));
  cv::Mat grey;
  cv::cvtColor(wrap(image), grey, cv::COLOR_BGR2GRAY);
  BoardDetection detection;
  if (board.type == BoardType::chessboard) {
    std::vector<cv::Point2f> corners;
    const bool found =
        cv::findChessboardCorners(grey, cv::Size(board.columns, board.rows), corners,
                                  cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
    if (!found) return std::nullopt;
    cv::cornerSubPix(grey, corners, cv::Size(11, 11), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 1e-4));
    if (firstCornerOnWhite(grey, corners, board)) std::reverse(corners.begin(), corners.end());
    for (std::size_t i = 0; i < corners.size(); ++i) {
      detection.ids.push_back(static_cast<int>(i));
      detection.image_points.emplace_back(corners[i].x, corners[i].y);
    }
    return detection;
  }
  const auto charuco = charucoOf(board);
  std::vector<std::vector<cv::Point2f>> marker_corners;
  std::vector<int> marker_ids;
  cv::aruco::detectMarkers(grey, charuco->dictionary, marker_corners, marker_ids);
  if (marker_ids.empty()) return std::nullopt;
  std::vector<cv::Point2f> corners;
  std::vector<int> ids;
  cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, grey, charuco, corners, ids);
  if (ids.size() < 4) return std::nullopt;
  // interpolateCornersCharuco's own refinement stops at 0.1 px and, in OpenCV 4.6, leaves its
  // corners about half a pixel off on synthetic boards; refine again to convergence. The window
  // stays inside the white gap between a corner and the nearest marker, so that marker edges do
  // not pull the corner.
  double side_px = 0;
  for (const auto& quad : marker_corners)
    for (int k = 0; k < 4; ++k) side_px += cv::norm(quad[k] - quad[(k + 1) % 4]) / 4;
  side_px /= static_cast<double>(marker_corners.size());
  const double gap_px = (board.square - board.marker) / 2 * side_px / board.marker;
  const int half = std::clamp(static_cast<int>(std::floor(gap_px * 0.9)), 2, 11);
  cv::cornerSubPix(grey, corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-4));
  for (std::size_t i = 0; i < ids.size(); ++i) {
    detection.ids.push_back(ids[i]);
    detection.image_points.emplace_back(corners[i].x, corners[i].y);
  }
  return detection;
}

CalibrationResult calibrateFromDetections(const std::vector<DetectedView>& views,
                                          const CalibrationBoard& board, int width, int height,
                                          const CalibrationOptions& options) {
  validateBoard(board);
  if (width <= 0 || height <= 0)
    fail("calibration image size " + sizeText(width, height) + " is not positive");
  CalibrationResult result;
  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> image_points;
  std::vector<const DetectedView*> used;
  for (const auto& view : views) {
    checkDetection(view.detection, board, view.image.string());
    std::vector<Eigen::Vector3d> board_points;
    for (int id : view.detection.ids) board_points.push_back(board.corner(id));
    if (view.detection.ids.size() < 4) {
      result.rejected.push_back(
          {view.image, "too few corners (" + std::to_string(view.detection.ids.size()) + ")"});
      continue;
    }
    if (collinear(board_points)) {
      result.rejected.push_back({view.image, "the corners found lie on one line"});
      continue;
    }
    std::vector<cv::Point3f> object;
    std::vector<cv::Point2f> pixels;
    for (std::size_t i = 0; i < board_points.size(); ++i) {
      object.emplace_back(static_cast<float>(board_points[i].x()),
                          static_cast<float>(board_points[i].y()), 0.0f);
      pixels.emplace_back(static_cast<float>(view.detection.image_points[i].x()),
                          static_cast<float>(view.detection.image_points[i].y()));
    }
    object_points.push_back(std::move(object));
    image_points.push_back(std::move(pixels));
    used.push_back(&view);
  }
  const int min_views = std::max(1, options.min_views);
  if (static_cast<int>(used.size()) < min_views) {
    std::string message = used.empty() ? "no usable view of the " + board.describe()
                                       : "only " + std::to_string(used.size()) +
                                             " usable views of the " + board.describe() +
                                             ", at least " + std::to_string(min_views) + " needed";
    for (const auto& r : result.rejected) message += "\n  " + r.image.string() + ": " + r.reason;
    fail(message);
  }

  int flags = 0;
  if (options.fix_aspect_ratio) flags |= cv::CALIB_FIX_ASPECT_RATIO;
  if (options.zero_tangential) flags |= cv::CALIB_ZERO_TANGENT_DIST;
  if (options.fix_k3) flags |= cv::CALIB_FIX_K3;
  cv::Mat K = cv::Mat::eye(3, 3, CV_64F);
  cv::Mat dist = cv::Mat::zeros(1, 5, CV_64F);
  std::vector<cv::Mat> rvecs, tvecs;
  double rms = 0;
  try {
    rms = cv::calibrateCamera(object_points, image_points, cv::Size(width, height), K, dist, rvecs,
                              tvecs, flags);
  } catch (const cv::Exception& e) {
    fail("calibration of " + std::to_string(used.size()) + " views of the " + board.describe() +
         " failed: " + e.msg);
  }

  Camera camera;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) camera.K(r, c) = K.at<double>(r, c);
  for (int i = 0; i < 5; ++i) camera.distortion[i] = dist.at<double>(i);
  camera.width = width;
  camera.height = height;
  try {
    validateCamera(camera);
  } catch (const CameraError& e) {
    fail("calibration of the " + board.describe() + " gave an invalid camera: " + e.what());
  }
  result.camera = camera;
  result.rms_px = rms;
  for (std::size_t v = 0; v < used.size(); ++v) {
    std::vector<cv::Point2f> projected;
    cv::projectPoints(object_points[v], rvecs[v], tvecs[v], K, dist, projected);
    double sum = 0;
    for (std::size_t i = 0; i < projected.size(); ++i) {
      const double dx = projected[i].x - image_points[v][i].x,
                   dy = projected[i].y - image_points[v][i].y;
      sum += dx * dx + dy * dy;
    }
    CalibrationView view;
    view.image = used[v]->image;
    view.corners = static_cast<int>(projected.size());
    view.rms_px = std::sqrt(sum / static_cast<double>(projected.size()));
    view.camera_T_board = poseOf(rvecs[v], tvecs[v]);
    result.views.push_back(view);
  }
  return result;
}

CalibrationResult calibrateIntrinsics(const std::vector<fs::path>& images,
                                      const CalibrationBoard& board,
                                      const CalibrationOptions& options) {
  validateBoard(board);
  if (images.empty()) fail("no calibration images given");
  for (const auto& image : images) {
    std::error_code ec;
    if (!fs::is_regular_file(image, ec)) fail(image.string() + ": image not found");
  }
  std::vector<DetectedView> detected;
  std::vector<std::pair<std::size_t, RejectedView>> rejected;
  int width = 0, height = 0;
  fs::path first;
  for (std::size_t i = 0; i < images.size(); ++i) {
    const fs::path& file = images[i];
    cv::Mat decoded;
    try {
      decoded = cv::imread(file.string(), cv::IMREAD_COLOR | cv::IMREAD_IGNORE_ORIENTATION);
    } catch (const cv::Exception&) {
      decoded.release();
    }
    if (decoded.empty()) {
      rejected.push_back({i, {file, "cannot read image"}});
      continue;
    }
    if (width == 0) {
      width = decoded.cols;
      height = decoded.rows;
      first = file;
    } else if (decoded.cols != width || decoded.rows != height) {
      rejected.push_back(
          {i,
           {file, "image is " + sizeText(decoded.cols, decoded.rows) + " but " +
                      first.filename().string() + " is " + sizeText(width, height)}});
      continue;
    }
    ColorImage image(decoded.cols, decoded.rows);
    cv::Mat target = wrap(image);
    decoded.copyTo(target);
    auto detection = detectBoard(image, board);
    if (!detection) {
      rejected.push_back({i, {file, "board not found (" + board.describe() + ")"}});
      continue;
    }
    detected.push_back({file, std::move(*detection)});
  }

  std::map<fs::path, std::size_t> order;
  for (std::size_t i = 0; i < images.size(); ++i) order.emplace(images[i], i);
  auto sortedRejections = [&](std::vector<RejectedView> later) {
    for (auto& r : later) rejected.push_back({order.at(r.image), std::move(r)});
    std::stable_sort(rejected.begin(), rejected.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<RejectedView> out;
    for (auto& r : rejected) out.push_back(r.second);
    return out;
  };

  const int min_views = std::max(1, options.min_views);
  if (static_cast<int>(detected.size()) < min_views) {
    const std::vector<RejectedView> all = sortedRejections({});
    std::string message = detected.empty()
                              ? "no " + board.describe() + " found in any of the " +
                                    std::to_string(images.size()) + " images"
                              : "the " + board.describe() + " was found in only " +
                                    std::to_string(detected.size()) + " of " +
                                    std::to_string(images.size()) + " images, at least " +
                                    std::to_string(min_views) + " needed";
    for (const auto& r : all) message += "\n  " + r.image.string() + ": " + r.reason;
    fail(message);
  }
  CalibrationResult result;
  try {
    result = calibrateFromDetections(detected, board, width, height, options);
  } catch (const CalibrationError& e) {
    std::string message = e.what();
    for (const auto& r : sortedRejections({}))
      message += "\n  " + r.image.string() + ": " + r.reason;
    fail(message);
  }
  result.rejected = sortedRejections(std::move(result.rejected));
  return result;
}

ExtrinsicResult calibrateExtrinsics(const Camera& intrinsics, const BoardDetection& detection,
                                    const CalibrationBoard& board,
                                    const Eigen::Isometry3d& world_T_board) {
  validateBoard(board);
  checkDetection(detection, board, "extrinsic calibration");
  if (detection.ids.size() < 4)
    fail("extrinsic calibration needs at least 4 board corners, got " +
         std::to_string(detection.ids.size()));
  if (!world_T_board.matrix().allFinite())
    fail("extrinsic calibration: the board pose is not finite");
  validateCamera(intrinsics, {.allow_skew = true, .require_size = false});

  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> pixels;
  for (std::size_t i = 0; i < detection.ids.size(); ++i) {
    const Eigen::Vector3d p = board.corner(detection.ids[i]);
    object.emplace_back(p.x(), p.y(), p.z());
    pixels.emplace_back(detection.image_points[i].x(), detection.image_points[i].y());
  }
  const cv::Mat K = cameraMatrixOf(intrinsics);
  const cv::Mat dist = distortionOf(intrinsics);
  cv::Mat rvec, tvec;
  try {
    if (!cv::solvePnP(object, pixels, K, dist, rvec, tvec, false, cv::SOLVEPNP_ITERATIVE))
      fail("extrinsic calibration: PnP found no pose for " + std::to_string(object.size()) +
           " corners");
    cv::solvePnPRefineLM(
        object, pixels, K, dist, rvec, tvec,
        cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-12));
  } catch (const cv::Exception& e) {
    fail("extrinsic calibration: PnP failed: " + e.msg);
  }
  ExtrinsicResult result;
  result.camera_T_board = poseOf(rvec, tvec);
  result.world_T_camera = world_T_board * result.camera_T_board.inverse(Eigen::Isometry);
  result.corners = static_cast<int>(object.size());
  Camera posed = intrinsics;
  posed.world_T_camera = result.world_T_camera;
  double sum = 0;
  for (std::size_t i = 0; i < detection.ids.size(); ++i) {
    const auto pixel = posed.project(world_T_board * board.corner(detection.ids[i]));
    if (!pixel)
      fail("extrinsic calibration: board corner " + std::to_string(detection.ids[i]) +
           " lies behind the solved camera");
    sum += (*pixel - detection.image_points[i]).squaredNorm();
  }
  result.rms_px = std::sqrt(sum / static_cast<double>(detection.ids.size()));
  return result;
}

ExtrinsicResult calibrateExtrinsics(const Camera& intrinsics, const fs::path& image,
                                    const CalibrationBoard& board,
                                    const Eigen::Isometry3d& world_T_board) {
  std::error_code ec;
  if (!fs::is_regular_file(image, ec)) fail(image.string() + ": image not found");
  cv::Mat decoded;
  try {
    decoded = cv::imread(image.string(), cv::IMREAD_COLOR | cv::IMREAD_IGNORE_ORIENTATION);
  } catch (const cv::Exception&) {
    decoded.release();
  }
  if (decoded.empty()) fail(image.string() + ": cannot read image");
  if (intrinsics.width > 0 &&
      (decoded.cols != intrinsics.width || decoded.rows != intrinsics.height))
    fail(image.string() + ": image is " + sizeText(decoded.cols, decoded.rows) +
         " but the camera was calibrated at " + sizeText(intrinsics.width, intrinsics.height));
  ColorImage pixels(decoded.cols, decoded.rows);
  cv::Mat target = wrap(pixels);
  decoded.copyTo(target);
  const auto detection = detectBoard(pixels, board);
  if (!detection) fail(image.string() + ": board not found (" + board.describe() + ")");
  try {
    return calibrateExtrinsics(intrinsics, *detection, board, world_T_board);
  } catch (const CalibrationError& e) {
    fail(image.string() + ": " + e.what());
  }
}

BoardImage renderBoardImage(const CalibrationBoard& board, int pixels_per_square, int margin_px) {
  validateBoard(board);
  if (pixels_per_square < 4 || margin_px < 0)
    fail("board image needs at least 4 pixels per square and a non-negative margin");
  const int squares_x = board.type == BoardType::chessboard ? board.columns + 1 : board.columns;
  const int squares_y = board.type == BoardType::chessboard ? board.rows + 1 : board.rows;
  const int width = squares_x * pixels_per_square + 2 * margin_px;
  const int height = squares_y * pixels_per_square + 2 * margin_px;
  cv::Mat grey;
  if (board.type == BoardType::chessboard) {
    grey = cv::Mat(height, width, CV_8U, cv::Scalar(255));
    for (int j = 0; j < squares_y; ++j)
      for (int i = 0; i < squares_x; ++i)
        if ((i + j) % 2 == 0)
          grey(cv::Rect(margin_px + i * pixels_per_square, margin_px + j * pixels_per_square,
                        pixels_per_square, pixels_per_square)) = 0;
  } else {
    charucoOf(board)->draw(cv::Size(width, height), grey, margin_px, 1);
  }
  BoardImage out;
  out.image = ColorImage(width, height);
  cv::Mat target = wrap(out.image);
  cv::cvtColor(grey, target, cv::COLOR_GRAY2BGR);
  // The board's outer corner, one square before the first inner corner, is the edge of pixel
  // (margin, margin), at coordinate margin − 0.5 with pixel centres at integers.
  const double scale = pixels_per_square / board.square;
  out.pixel_T_board << scale, 0, margin_px + pixels_per_square - 0.5, 0, scale,
      margin_px + pixels_per_square - 0.5, 0, 0, 1;
  return out;
}

std::pair<int, int> parseBoardSize(const std::string& text) {
  const auto x = text.find_first_of("xX");
  auto number = [&](const std::string& part) {
    if (part.empty() || part.size() > 6 ||
        !std::all_of(part.begin(), part.end(), [](unsigned char c) { return std::isdigit(c); }))
      fail("board size '" + text + "' is not COLUMNSxROWS (e.g. 9x6)");
    return std::stoi(part);
  };
  if (x == std::string::npos) fail("board size '" + text + "' is not COLUMNSxROWS (e.g. 9x6)");
  return {number(text.substr(0, x)), number(text.substr(x + 1))};
}

}  // namespace srps::perception
