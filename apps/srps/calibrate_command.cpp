#include "apps/srps/command.hpp"
#include "apps/srps/json_output.hpp"
#include "apps/srps/number_checks.hpp"
#include "apps/srps/output_check.hpp"

#include "modeling/geometry/roll_pitch_yaw.hpp"
#include "perception/calibration.hpp"
#include "perception/camera_yaml.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace srps::app {

namespace {

struct CalibrateOptions {
  std::string board = "9x6";
  double square = 0.025;
  bool charuco = false;
  double marker = 0;
  std::string dictionary = "4X4_50";
  bool fix_aspect = false;
  bool zero_tangent = false;
  bool fix_k3 = false;
  std::vector<std::string> images;
  std::string out;
  std::string pose_image;
  std::vector<double> board_pose;  // x y z (m), roll pitch yaw (degrees)
};

}  // namespace

Command addCalibrateCommand(CLI::App& app) {
  auto options = std::make_shared<CalibrateOptions>();
  CLI::App* sub = app.add_subcommand(
      "calibrate",
      "Intrinsic camera calibration from chessboard or ChArUco images (OpenCV), and optionally the "
      "camera's pose from one image of the board at a known pose in the robot frame");
  sub->add_option("IMAGES", options->images, "calibration images")->required();
  sub->add_option("--board", options->board,
                  "chessboard inner corners COLUMNSxROWS (9x6 for OpenCV's sample), or ChArUco "
                  "squares with --charuco")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](const std::string& text) -> std::string {
            try {
              const auto [columns, rows] = perception::parseBoardSize(text);
              if (columns < 2 || rows < 2) return "a board needs at least 2x2, got " + text;
            } catch (const std::exception& e) {
              return e.what();
            }
            return {};
          },
          "COLUMNSxROWS"));
  sub->add_option("--square", options->square, "square side, metres")
      ->capture_default_str()
      ->check(finitePositive());
  sub->add_flag("--charuco", options->charuco, "the board is a ChArUco board (needs --marker)");
  sub->add_option("--marker", options->marker, "ChArUco marker side, metres");
  sub->add_option("--dictionary", options->dictionary,
                  "ChArUco marker dictionary (OpenCV's DICT_ names: 4X4_50, 5X5_100, ...)")
      ->capture_default_str();
  sub->add_flag("--fix-aspect", options->fix_aspect, "constrain fx = fy");
  sub->add_flag("--zero-tangent", options->zero_tangent, "constrain p1 = p2 = 0");
  sub->add_flag("--fix-k3", options->fix_k3, "constrain k3 = 0");
  sub->add_option("--out", options->out, "write the camera as OpenCV YAML (atomically)");
  sub->add_option("--pose-image", options->pose_image,
                  "image of the board at --board-pose: solve world_T_camera");
  sub->add_option("--board-pose", options->board_pose,
                  "world_T_board: X Y Z (metres) ROLL PITCH YAW (degrees)")
      ->expected(6);

  auto run = [options]() {
    if (!options->out.empty()) checkOutputFile(options->out);
    perception::CalibrationBoard board;
    board.type =
        options->charuco ? perception::BoardType::charuco : perception::BoardType::chessboard;
    std::tie(board.columns, board.rows) = perception::parseBoardSize(options->board);
    board.square = options->square;
    board.marker = options->marker;
    board.dictionary = options->dictionary;
    if (options->pose_image.empty() != options->board_pose.empty())
      throw std::invalid_argument("--pose-image and --board-pose go together");

    perception::CalibrationOptions calibration;
    calibration.fix_aspect_ratio = options->fix_aspect;
    calibration.zero_tangential = options->zero_tangent;
    calibration.fix_k3 = options->fix_k3;
    const std::vector<std::filesystem::path> images(options->images.begin(), options->images.end());
    std::cerr << "calibrate: detecting the " << board.describe() << " in " << images.size()
              << " images\n";
    perception::CalibrationResult result =
        perception::calibrateIntrinsics(images, board, calibration);
    for (const auto& rejected : result.rejected)
      std::cerr << "calibrate: " << rejected.image.string() << ": " << rejected.reason
                << " (view not used)\n";

    nlohmann::json json;
    const Eigen::Matrix3d& K = result.camera.K;
    json["fx"] = K(0, 0);
    json["fy"] = K(1, 1);
    json["cx"] = K(0, 2);
    json["cy"] = K(1, 2);
    json["distortion"] = {result.camera.distortion[0], result.camera.distortion[1],
                          result.camera.distortion[2], result.camera.distortion[3],
                          result.camera.distortion[4]};
    json["image_size"] = {result.camera.width, result.camera.height};
    json["rms"] = result.rms_px;
    json["board"] = board.describe();
    nlohmann::json per_view = nlohmann::json::array(), used = nlohmann::json::array(),
                   rejected = nlohmann::json::array();
    for (const auto& view : result.views) {
      per_view.push_back(
          {{"image", view.image.string()}, {"rms", view.rms_px}, {"corners", view.corners}});
      used.push_back(view.image.string());
    }
    for (const auto& r : result.rejected)
      rejected.push_back({{"image", r.image.string()}, {"reason", r.reason}});
    json["per_view"] = per_view;
    json["views_used"] = used;
    json["views_rejected"] = rejected;

    if (!options->pose_image.empty()) {
      const auto& p = options->board_pose;
      Eigen::Isometry3d world_T_board = Eigen::Isometry3d::Identity();
      constexpr double kDeg = M_PI / 180.0;
      world_T_board.linear() = modeling::rotationFromRpy(p[3] * kDeg, p[4] * kDeg, p[5] * kDeg);
      world_T_board.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
      const perception::ExtrinsicResult extrinsic =
          perception::calibrateExtrinsics(result.camera, options->pose_image, board, world_T_board);
      result.camera.world_T_camera = extrinsic.world_T_camera;
      json["extrinsics"] = {{"image", options->pose_image},
                            {"world_T_camera", poseRows(extrinsic.world_T_camera)},
                            {"rms", extrinsic.rms_px},
                            {"corners", extrinsic.corners}};
    }
    if (!options->out.empty()) {
      // Without a pose image nothing measured where the camera is: the file says so by leaving
      // world_T_camera out.
      perception::saveCameraYaml(result.camera, options->out,
                                 options->pose_image.empty() ? perception::SavedPose::left_out
                                                             : perception::SavedPose::included);
      json["out"] = options->out;
    }
    emitJson(json);
    return 0;
  };
  return {sub, run};
}

}  // namespace srps::app
