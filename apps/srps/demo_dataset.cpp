#include "apps/srps/demo_dataset.hpp"

#include "modeling/geometry/mesh_io.hpp"

#include "modeling/geometry/primitive_meshes.hpp"
#include "perception/camera.hpp"
#include "perception/camera_yaml.hpp"
#include "perception/image.hpp"
#include "perception/overlay_renderer.hpp"
#include "perception/procedural_texture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

namespace srps::app {
namespace {

constexpr int kWidth = 640, kHeight = 480;
constexpr int kRingViews = 10;

modeling::Mesh demoObject() {
  // 2 × 2 × 2 cells of 3 cm with one column taken out: an L-shaped prism.
  modeling::VoxelGrid grid(2, 2, 2, 0.03, Eigen::Vector3d::Zero());
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) grid.set(i, j, k, !(i == 1 && j == 1));
  return modeling::makeVoxelSurface(grid);
}

perception::Camera lookingAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  perception::Camera camera;
  camera.width = kWidth;
  camera.height = kHeight;
  camera.K << 900.0, 0.0, 319.5, 0.0, 900.0, 239.5, 0.0, 0.0, 1.0;
  const Eigen::Vector3d forward = (target - eye).normalized();
  // OpenCV axes: z forward, y down the image, x to the right.
  Eigen::Vector3d down = -Eigen::Vector3d::UnitZ() + forward.z() * forward;
  if (down.norm() < 1e-9) down = Eigen::Vector3d::UnitY();
  down.normalize();
  camera.world_T_camera.linear().col(0) = down.cross(forward);
  camera.world_T_camera.linear().col(1) = down;
  camera.world_T_camera.linear().col(2) = forward;
  camera.world_T_camera.translation() = eye;
  return camera;
}

// The block's printed texture: value noise of 2 mm cells, so that multi-view stereo has
// something to match on every face.
constexpr double kTextureCell = 0.002;

// Modulates the rendered object's shaded colour by the texture at the surface point each pixel
// shows (from the renderer's depth).
void printTexture(perception::RenderResult& render, const perception::Camera& camera) {
  const Eigen::Matrix3d K_inv = camera.K.inverse();
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const std::size_t p = static_cast<std::size_t>(y) * camera.width + x;
      if (render.item[p] < 0) continue;
      const Eigen::Vector3d point =
          camera.world_T_camera * (render.depth[p] * (K_inv * Eigen::Vector3d(x, y, 1.0)));
      const double gain = 0.45 + 1.1 * perception::valueNoise(point, kTextureCell);
      std::uint8_t* pixel = render.image.pixel(x, y);
      for (int c = 0; c < 3; ++c)
        pixel[c] = static_cast<std::uint8_t>(std::clamp(std::lround(pixel[c] * gain), 0L, 255L));
    }
}

}  // namespace

DemoDataset writeDemoDataset(const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder / "masks");
  DemoDataset dataset{demoObject(), 0};
  const Eigen::Vector3d target(0.03, 0.03, 0.03);
  std::vector<perception::Camera> cameras;
  for (int k = 0; k < kRingViews; ++k) {
    const double azimuth = 2.0 * std::numbers::pi * k / kRingViews,
                 elevation = 35.0 * std::numbers::pi / 180.0;
    cameras.push_back(
        lookingAt(target + 0.4 * Eigen::Vector3d(std::cos(azimuth) * std::cos(elevation),
                                                 std::sin(azimuth) * std::cos(elevation),
                                                 std::sin(elevation)),
                  target));
  }
  cameras.push_back(lookingAt(target + Eigen::Vector3d(0.08, 0.06, 0.38), target));
  cameras.push_back(lookingAt(target + Eigen::Vector3d(-0.05, 0.1, 0.37), target));

  // A grey table top with a faint grid, so the photographs are not blank around the object.
  perception::ColorImage background(kWidth, kHeight, 70);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      if (x % 40 == 0 || y % 40 == 0) std::fill_n(background.pixel(x, y), 3, 90);
  const std::vector<perception::OverlayItem> items{
      {&dataset.object, Eigen::Isometry3d::Identity(), {230, 150, 60}, 1.0, true}};
  for (std::size_t v = 0; v < cameras.size(); ++v) {
    char stem[32];
    std::snprintf(stem, sizeof stem, "view_%02zu", v);
    perception::RenderResult render = perception::renderOverlay(background, cameras[v], items);
    printTexture(render, cameras[v]);
    perception::ColorImage mask(kWidth, kHeight, 0);
    for (std::size_t p = 0; p < render.item.size(); ++p)
      if (render.item[p] >= 0) std::fill_n(mask.bgr.data() + 3 * p, 3, 255);
    perception::saveImage(render.image, folder / (std::string(stem) + ".png"));
    perception::saveImage(mask, folder / "masks" / (std::string(stem) + ".png"));
    perception::saveCameraYaml(cameras[v], folder / (std::string(stem) + ".yaml"));
    ++dataset.views;
  }
  modeling::saveMesh(dataset.object, folder / "reference.ply");
  return dataset;
}

}  // namespace srps::app
