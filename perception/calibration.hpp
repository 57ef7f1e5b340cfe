#pragma once

#include "modeling/error.hpp"

#include "perception/camera.hpp"
#include "perception/image.hpp"

#include <Eigen/Geometry>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace srps::perception {

// Calibration that cannot proceed: a missing image file, no usable view, a board that makes no
// sense. The message names the file (or every file tried, with the reason each was rejected).
class CalibrationError : public Error {
 public:
  using Error::Error;
};

enum class BoardType {
  chessboard,  // a plain chessboard, found by its inner corners
  charuco,     // a chessboard with ArUco markers in its white squares; partial views still count
};

// The printed target. Board frame: origin at the first inner corner, x along a row of corners,
// y along a column, z into the board (so that the board faces a camera looking along +z with
// the image's x and y; OpenCV's convention). Lengths in metres.
struct CalibrationBoard {
  BoardType type = BoardType::chessboard;
  // chessboard: inner corners per row × per column (OpenCV's pattern size, 9 × 6 for its sample);
  // charuco: squares along x × along y (the inner corners are (columns − 1) × (rows − 1)).
  int columns = 9;
  int rows = 6;
  double square = 0.025;
  double marker = 0;                  // charuco: side of the markers, less than `square`
  std::string dictionary = "4X4_50";  // charuco: OpenCV's predefined DICT_<name>

  // Inner corners along x and y: (columns, rows) for a chessboard, one less each for ChArUco.
  int cornersX() const;
  int cornersY() const;
  // Inner corner `id` (row-major, x fastest) in the board frame: (i·square, j·square, 0) for
  // a chessboard; ChArUco corners are numbered the same way, from the first inner corner.
  Eigen::Vector3d corner(int id) const;
  std::string describe() const;  // "9x6 chessboard, 25 mm squares"
};

// Throws CalibrationError when sizes are not positive (a chessboard needs at least 2 × 2 inner
// corners, a ChArUco board 2 × 2 squares), the square is not positive, the marker does not fit in
// its square, or the dictionary is unknown.
void validateBoard(const CalibrationBoard& board);

// Board corners found in one image: image_points[i] (pixels, sub-pixel refined) sees corner
// ids[i] of the board.
struct BoardDetection {
  std::vector<int> ids;
  std::vector<Eigen::Vector2d> image_points;
};

// Finds the board and refines its corners (cornerSubPix, an 11 × 11 window as in OpenCV's
// calibration sample). nullopt when the board is not found (a chessboard must be seen whole;
// ChArUco needs at least 4 corners). A chessboard whose inner-corner counts differ in parity
// (9 × 6) has its corners ordered from the end next to the black outer square, so that the
// board's pose is unambiguous; with equal parity (9 × 7) a half turn cannot be told apart: use
// ChArUco for extrinsics then.
std::optional<BoardDetection> detectBoard(const ColorImage& image, const CalibrationBoard& board);

struct CalibrationOptions {
  bool fix_aspect_ratio = false;  // fx = fy (OpenCV's CALIB_FIX_ASPECT_RATIO with ratio 1)
  bool zero_tangential = false;   // p1 = p2 = 0
  bool fix_k3 = false;            // k3 = 0: fewer, sturdier parameters for narrow lenses
  int min_views = 3;              // Zhang's method needs three views of a plane for a full K
};

struct CalibrationView {
  std::filesystem::path image;
  int corners = 0;
  double rms_px = 0;                 // RMS distance of this view's corners to their reprojection
  Eigen::Isometry3d camera_T_board;  // the board's pose in this view
};

struct RejectedView {
  std::filesystem::path image;
  std::string reason;  // "board not found", "cannot read image", "image is 640x480 but ..."
};

struct CalibrationResult {
  Camera camera;      // K, distortion and the image size; world_T_camera identity
  double rms_px = 0;  // RMS over every corner of every used view (calibrateCamera's return value)
  std::vector<CalibrationView> views;  // in the order given
  std::vector<RejectedView> rejected;  // in the order given
};

// Intrinsics from detections already made (or synthesised). Every view must have the same
// `width` × `height`; views with fewer than 4 corners are rejected as "too few corners". Throws
// CalibrationError when fewer than options.min_views remain or OpenCV refuses the problem.
struct DetectedView {
  std::filesystem::path image;  // only used to label results and messages
  BoardDetection detection;
};
CalibrationResult calibrateFromDetections(const std::vector<DetectedView>& views,
                                          const CalibrationBoard& board, int width, int height,
                                          const CalibrationOptions& options = {});

// Intrinsics from image files. A path that does not exist is an error (most likely a typo); an
// image that exists but cannot be decoded, shows no board, or differs in size from the first
// readable image is rejected with the reason and the rest go on. Throws CalibrationError when
// too few views remain, listing every image and why it was rejected.
CalibrationResult calibrateIntrinsics(const std::vector<std::filesystem::path>& images,
                                      const CalibrationBoard& board,
                                      const CalibrationOptions& options = {});

struct ExtrinsicResult {
  Eigen::Isometry3d world_T_camera;
  Eigen::Isometry3d camera_T_board;
  double rms_px = 0;  // RMS reprojection error of the board's corners through the full camera
  int corners = 0;
};

// The pose of a calibrated camera from a board lying at a known pose in the world (robot) frame
// (PnP: iterative, then Levenberg–Marquardt refinement). Throws CalibrationError when fewer than
// 4 corners are given, ids are out of the board's range, or the pose cannot be solved.
ExtrinsicResult calibrateExtrinsics(const Camera& intrinsics, const BoardDetection& detection,
                                    const CalibrationBoard& board,
                                    const Eigen::Isometry3d& world_T_board);

// The same from an image file; throws CalibrationError naming the file when it cannot be read,
// its size differs from the camera's, or the board is not found in it.
ExtrinsicResult calibrateExtrinsics(const Camera& intrinsics, const std::filesystem::path& image,
                                    const CalibrationBoard& board,
                                    const Eigen::Isometry3d& world_T_board);

// A printable image of the board: white margins of `margin_px`, `pixels_per_square` per square
// (ChArUco markers drawn by OpenCV). pixel_T_board maps board-frame points (x, y, 1), metres, to
// pixel coordinates (pixel centres at integers), so that synthetic views can be made by warping.
struct BoardImage {
  ColorImage image;
  Eigen::Matrix3d pixel_T_board;
};
BoardImage renderBoardImage(const CalibrationBoard& board, int pixels_per_square, int margin_px);

// "9x6" → (9, 6); throws CalibrationError for anything else.
std::pair<int, int> parseBoardSize(const std::string& text);

}  // namespace srps::perception
