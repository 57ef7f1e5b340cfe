#pragma once
// The small inputs the command-line tests run on, bad and good, written into a folder: meshes,
// grasp files, programs, scenes, images and multi-view sets (see docs/errors.md for the list).
#include "perception/camera.hpp"
#include "perception/camera_yaml.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

namespace srps::test {

namespace fs = std::filesystem;

inline void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

// A ring of `count` cameras 1 m from a ball of 0.1 m radius at the origin, 64×48 pixels, each
// image the ball's white disc on black (or `fill` everywhere when fill >= 0), as OpenCV YAML
// views (or, with `par`, as a Middlebury *_par.txt). `away` turns every camera to look away.
inline void writeViews(const fs::path& folder, int count, int fill = -1, bool away = false,
                       bool par = false) {
  fs::create_directories(folder);
  std::ofstream par_file;
  if (par) par_file.open(folder / "ring_par.txt"), par_file << count << "\n";
  for (int v = 0; v < count; ++v) {
    const double angle = 2 * std::numbers::pi * v / count;
    const Eigen::Vector3d centre(std::cos(angle), std::sin(angle), 0.3);
    const Eigen::Vector3d z = (away ? centre : -centre).normalized();
    const Eigen::Vector3d x = Eigen::Vector3d::UnitZ().cross(z).normalized();
    perception::Camera camera;
    camera.K << 60, 0, 32, 0, 60, 24, 0, 0, 1;
    camera.width = 64;
    camera.height = 48;
    camera.world_T_camera.linear() << x, z.cross(x), z;
    camera.world_T_camera.translation() = centre;
    cv::Mat image(48, 64, CV_8UC3, cv::Scalar::all(fill >= 0 ? fill : 0));
    if (fill < 0) cv::circle(image, cv::Point(32, 24), 6, cv::Scalar::all(255), cv::FILLED);
    const std::string stem = "view" + std::to_string(v);
    cv::imwrite((folder / (stem + ".png")).string(), image);
    if (!par) {
      perception::saveCameraYaml(camera, folder / (stem + ".yaml"));
      continue;
    }
    const Eigen::Isometry3d camera_T_world = camera.cameraTWorld();
    par_file << stem << ".png 60 0 32 0 60 24 0 0 1";
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) par_file << " " << camera_T_world.linear()(r, c);
    for (int r = 0; r < 3; ++r) par_file << " " << camera_T_world.translation()(r);
    par_file << "\n";
  }
}

// The bad (and a few good) inputs the rows name, all small.
inline void writeCliInputs(const fs::path& dir) {
  fs::create_directories(dir);
  fs::copy(fs::path(SRPS_SOURCE_DIR) / "data", dir / "data", fs::copy_options::recursive);
  const std::string cube =
      "OFF\n8 6 0\n0 0 0\n0.06 0 0\n0.06 0.04 0\n0 0.04 0\n0 0 0.05\n0.06 0 0.05\n0.06 0.04 "
      "0.05\n0 0.04 0.05\n"
      "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
  write(dir / "cube.off", cube);
  std::string far = cube;
  far.replace(far.find("0.06 0.04 0.05"), 14, "0.06 0.04 1000");
  write(dir / "far.off", far);
  write(dir / "empty.off", "");
  fs::create_directories(dir / "folder");
  write(dir / "nan.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 nan 0\n3 0 1 2\n");
  write(dir / "huge.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1e30 0\n3 0 1 2\n");
  write(dir / "bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  write(
      dir / "truncated.ply",
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n" +
          std::string(20, '\0'));
  write(dir / "words.stl", "hello\n");
  write(dir / "open.off", "OFF\n4 2 0\n0 0 0\n0.05 0 0\n0 0.05 0\n0 0 0.05\n3 0 2 1\n3 0 1 3\n");
  write(dir / "flat.off", "OFF\n4 2 0\n0 0 0\n0.05 0 0\n0.05 0.05 0\n0 0.05 0\n3 0 1 2\n3 0 2 1\n");
  write(dir / "mesh.xyz", "0 0 0\n");
  write(dir / "library" / "cube.off", cube);

  write(dir / "grasp.json", R"({"contacts": [{"p": [0.05, 0, 0], "n": [-1, 0, 0], "mu": 0.5},
    {"p": [-0.025, 0.0433, 0], "n": [0.5, -0.866, 0], "mu": 0.5},
    {"p": [-0.025, -0.0433, 0], "n": [0.5, 0.866, 0], "mu": 0.5}], "com": [0, 0, 0]})");
  write(dir / "syntax.json", "{\"contacts\": [,]}");
  write(dir / "no_com.json", "{\"contacts\": []}");
  write(dir / "overflow.json", "{\"contacts\": [], \"com\": [0, 0, 1e999]}");
  write(dir / "zero_normal.json",
        R"({"contacts": [{"p": [0, 0, 0], "n": [0, 0, 0], "mu": 0.5}], "com": [0, 0, 0]})");
  write(dir / "empty_plan.json", R"({"grasps": [], "no_grasps_reason": "no surface to touch"})");
  std::string many = "{\"com\": [0, 0, 0], \"contacts\": [";
  for (int k = 0; k < 50; ++k) {
    const double a = 0.4 * k;
    many += (k ? ", " : "") + std::string("{\"p\": [") + std::to_string(0.05 * std::cos(a)) + ", " +
            std::to_string(0.05 * std::sin(a)) + ", " + std::to_string(0.001 * k) + "], \"n\": [" +
            std::to_string(-std::cos(a)) + ", " + std::to_string(-std::sin(a)) +
            ", 0], \"mu\": 0.5}";
  }
  write(dir / "many_contacts.json", many + "]}");

  write(dir / "unknown.srps", "GO nowhere\n");
  write(dir / "syntax.srps", "GO J 0 0\n");
  write(dir / "unreachable.srps", "GO P 5000 0 0 0 0 0\n");
  write(dir / "limits.srps", "LOAD a = J 0 400 0 0 0 0\nGO a\n");
  write(dir / "ghost.srps", "GRASPIN ghost\n");
  write(dir / "pop.srps", "UNFRAME\n");
  write(dir / "malformed.yaml", "objects: [\n");
  write(dir / "no_mesh_scene.yaml", "objects:\n  - name: thing\n    mesh: gone.off\n");
  write(dir / "broken_hand.yaml", "fingers: 3\n");
  write(dir / "photo.png", "");
  cv::imwrite((dir / "photo.png").string(), cv::Mat(48, 64, CV_8UC3, cv::Scalar(90, 120, 30)));
  write(dir / "not_an_image.png", "not a PNG\n");

  std::string long_program;
  for (int line = 0; line < 1'000'001; ++line) long_program += "GO p\n";
  write(dir / "long.srps", long_program);

  writeViews(dir / "views", 6);
  writeViews(dir / "one_view", 1);
  writeViews(dir / "dark", 6, 0);
  writeViews(dir / "bright", 6, 255);
  writeViews(dir / "blind", 6, -1, true);
  writeViews(dir / "mismatched", 6);
  cv::imwrite((dir / "mismatched" / "view2.png").string(),
              cv::Mat(24, 32, CV_8UC3, cv::Scalar::all(0)));
  writeViews(dir / "unposed", 6);
  perception::saveCameraYaml(perception::readCameraYaml(dir / "unposed" / "view3.yaml").camera,
                             dir / "unposed" / "view3.yaml", perception::SavedPose::left_out);
  writeViews(dir / "mismatched_par", 6, -1, false, true);
  cv::imwrite((dir / "mismatched_par" / "view2.png").string(),
              cv::Mat(24, 32, CV_8UC3, cv::Scalar::all(0)));
  fs::create_directories(dir / "no_cameras");
  cv::imwrite((dir / "no_cameras" / "view0.png").string(),
              cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(0)));
}

}  // namespace srps::test
