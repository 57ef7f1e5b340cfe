// Overlay rendering and silhouette extraction at camera resolution, one core. Run by hand, e.g.
//   <build>/bin/perception_bench --benchmark_filter=Overlay
// Goals: arm + hand + a 70k-triangle object over a 640x480 image in 20 ms or less;
// silhouettes of 16 views of 640x480 in 50 ms or less.
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/primitive_meshes.hpp"
#include "perception/multiview_dataset.hpp"
#include "perception/overlay_meshes.hpp"
#include "perception/overlay_renderer.hpp"
#include "perception/silhouette.hpp"
#include "tests/support/test_data.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

namespace srps::perception {
namespace {

// The object centred at the origin and scaled to 15 cm across, like a graspable part.
modeling::Mesh loadObject() {
  const auto dir = test::cgalMeshDir();
  if (!dir || !std::filesystem::exists(*dir / "bunny00.off")) return {};
  modeling::Mesh mesh = modeling::loadMesh(*dir / "bunny00.off");
  Eigen::Vector3d lo = mesh.vertices[0], hi = lo;
  for (const auto& v : mesh.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  const double scale = 0.15 / (hi - lo).maxCoeff();
  for (auto& v : mesh.vertices) v = (v - (lo + hi) / 2) * scale;
  return mesh;
}

// A six-link arm reaching over the object and a three-fingered hand of two phalanges each:
// 20 capsules and boxes.
std::vector<modeling::Mesh> armAndHand() {
  std::vector<modeling::Mesh> parts;
  const std::vector<Eigen::Vector3d> joints{{0.45, -0.3, -0.2},  {0.45, -0.3, 0.15},
                                            {0.3, -0.2, 0.3},    {0.15, -0.1, 0.32},
                                            {0.06, -0.04, 0.25}, {0.02, -0.01, 0.18}};
  for (std::size_t i = 0; i + 1 < joints.size(); ++i)
    parts.push_back(makeCapsule(joints[i], joints[i + 1], 0.035, 24));
  parts.push_back(modeling::makeBox({-0.05, -0.05, -0.25}, {0.5, 0.5, -0.22}));    // table
  parts.push_back(modeling::makeBox({0.38, -0.37, -0.22}, {0.52, -0.23, -0.15}));  // base
  parts.push_back(modeling::makeBox({-0.03, -0.04, 0.14}, {0.05, 0.03, 0.17}));    // palm
  for (int f = 0; f < 3; ++f) {
    const double a = 2 * M_PI * f / 3;
    const Eigen::Vector3d root(0.01 + 0.035 * std::cos(a), -0.005 + 0.035 * std::sin(a), 0.14);
    const Eigen::Vector3d mid =
        root + Eigen::Vector3d(0.02 * std::cos(a), 0.02 * std::sin(a), -0.04);
    const Eigen::Vector3d tip =
        mid + Eigen::Vector3d(-0.01 * std::cos(a), -0.01 * std::sin(a), -0.035);
    parts.push_back(makeCapsule(root, mid, 0.009, 16));
    parts.push_back(makeCapsule(mid, tip, 0.008, 16));
    parts.push_back(makeContactMarker(tip, 0.006));
    parts.push_back(
        makeFrictionCone(tip, (Eigen::Vector3d(0, 0, 0.05) - tip).normalized(), 0.5, 0.03, 16));
  }
  return parts;
}

Camera benchCamera() {
  Camera camera;
  camera.K << 540, 0, 320, 0, 540, 240, 0, 0, 1;
  camera.distortion << -0.25, 0.08, 0.001, -0.0005, 0;
  camera.width = 640;
  camera.height = 480;
  const Eigen::Vector3d eye(0.55, -0.6, 0.45), target(0.1, 0, 0);
  const Eigen::Vector3d z = (target - eye).normalized(),
                        x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  camera.world_T_camera.linear() << x, z.cross(x), z;
  camera.world_T_camera.translation() = eye;
  return camera;
}

ColorImage photo(int width, int height) {
  ColorImage image(width, height);
  std::mt19937 random(11);
  std::uniform_int_distribution<int> noise(0, 40);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(60 + noise(random));
      p[1] = static_cast<std::uint8_t>(70 + (x * 80) / width);
      p[2] = static_cast<std::uint8_t>(80 + (y * 80) / height);
    }
  return image;
}

void BM_OverlayArmHandObject(benchmark::State& state) {
  const modeling::Mesh object = loadObject();
  if (object.empty()) {
    state.SkipWithError("bunny00.off (libcgal-demo) not found");
    return;
  }
  const std::vector<modeling::Mesh> parts = armAndHand();
  std::vector<OverlayItem> items;
  OverlayItem o;
  o.mesh = &object;
  o.colour = {255, 150, 30};
  o.alpha = 0.6;
  items.push_back(o);
  std::size_t triangles = object.triangleCount();
  for (const auto& part : parts) {
    OverlayItem p;
    p.mesh = &part;
    p.colour = {170, 175, 185};
    items.push_back(p);
    triangles += part.triangleCount();
  }
  const Camera camera = benchCamera();
  const ColorImage background = photo(640, 480);
  RenderResult r;
  for (auto _ : state) {
    renderOverlay(background, camera, items, r);
    benchmark::DoNotOptimize(r);
  }
  state.counters["items"] = static_cast<double>(items.size());
  state.counters["triangles"] = static_cast<double>(triangles);
}
BENCHMARK(BM_OverlayArmHandObject)->Unit(benchmark::kMillisecond);

void BM_Silhouettes16Views(benchmark::State& state) {
  // Middlebury's dino when present (real photographs), else synthetic 640x480 images.
  std::vector<ColorImage> images;
  if (const auto data = test::sharedDataDir();
      data && std::filesystem::exists(*data / "middlebury_dinoSparseRing")) {
    for (const auto& view : loadDataset(*data / "middlebury_dinoSparseRing").views)
      images.push_back(loadColorImage(view.image));
  }
  while (images.size() < 16) images.push_back(photo(640, 480));
  images.resize(16);
  for (auto _ : state) {
    std::vector<Mask> masks;
    masks.reserve(images.size());
    for (const auto& image : images) masks.push_back(thresholdSilhouette(image));
    benchmark::DoNotOptimize(masks);
  }
  state.counters["views"] = static_cast<double>(images.size());
}
BENCHMARK(BM_Silhouettes16Views)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace srps::perception
