// 3-D recognition against its baseline and on carved models. Run by hand:
//   build/bin/recognition_bench
// - Parasaurolophus/{rs1,rs22}: srps's recognizer (library: the model alone) against OpenCV's
//   point-pair-feature detector (cv::ppf_match_3d, Drost et al. 2010) set up as opencv-doc's own
//   ppf_load_match sample sets it (PPF3DDetector(0.025, 0.05), match(1/40, 0.05), ICP(100, 0.005,
//   2.5, 8) on the two best poses), end to end: model preparation (the PPF training) included,
//   file reading not. Counter seen_within_3mm: the share of the model's vertices the scanner sees
//   that lie within 3 mm of the scan after the pose (tests/support/pose_error.hpp).
//   Goal: at least as accurate as PPF, ≥ 5× faster.
// - CarvedYcb: the five YCB objects at 20 resting poses each on a table, carved from 14 views at
//   192 leaves (carving not timed), recognised against the five; counters: right type share,
//   ADD-S ≤ 3 mm share, median / 95th percentile / largest ADD-S. Goal: type always right, ≥ 95 %
//   within 3 mm.
// - CarvedTenObjects: one carved YCB drill against a library of ten (the five YCB and five
//   libcgal-demo meshes scaled to their sizes), with the library prepared in the call (/0) and
//   before it (/1, PreparedLibrary, as a program that recognises many inputs does). Goal: ≤ 1 s
//   on 2 cores.
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/world/object_library.hpp"
#include "perception/recognition.hpp"
#include "tests/carving/carved_objects.hpp"
#include "tests/support/pose_error.hpp"
#include "tests/support/test_data.hpp"

#include <benchmark/benchmark.h>
#include <opencv2/surface_matching.hpp>
#include <opencv2/surface_matching/ppf_helpers.hpp>

#include <algorithm>
#include <fstream>
#include <random>

namespace fs = std::filesystem;
using namespace srps;

namespace {

const fs::path kSurfaceMatching = "/usr/share/doc/opencv-doc/examples/surface_matching/data";
const char* const kScenes[] = {"rs1_normals.ply", "rs22_proc2.ply"};

struct Scan {
  perception::PointCloud cloud;  // metres
  modeling::Mesh mesh;           // metres
  cv::Mat ppf_cloud;             // millimetres, with normals, as the PPF sample reads it
};

struct SurfaceMatching {
  modeling::ObjectLibrary library;
  perception::PointCloud model;  // vertices and file normals, metres
  modeling::Mesh model_mesh;     // metres
  cv::Mat ppf_model;
  std::vector<Scan> scans;
};

const SurfaceMatching* surfaceMatching() {
  static const std::unique_ptr<SurfaceMatching> loaded = []() -> std::unique_ptr<SurfaceMatching> {
    if (!fs::exists(kSurfaceMatching / "parasaurolophus_6700.ply")) return nullptr;
    auto data = std::make_unique<SurfaceMatching>();
    const fs::path folder = test::scratchDir("recognition_bench_library");
    std::ofstream(folder / "library.yaml")
        << "units: mm\nobjects:\n  - name: parasaurolophus\n    mesh: "
        << (kSurfaceMatching / "parasaurolophus_6700.ply").string() << "\n";
    data->library = modeling::loadObjectLibrary(folder);
    data->model = perception::loadPointCloud(kSurfaceMatching / "parasaurolophus_6700.ply", 0.001);
    data->model_mesh = data->library.objects.front().object.mesh;
    data->ppf_model =
        cv::ppf_match_3d::loadPLYSimple((kSurfaceMatching / "parasaurolophus_6700.ply").c_str(), 1);
    for (const char* scene : kScenes) {
      Scan scan;
      scan.cloud = perception::loadPointCloud(kSurfaceMatching / scene, 0.001);
      scan.mesh = modeling::loadMesh(kSurfaceMatching / scene);
      for (Eigen::Vector3d& v : scan.mesh.vertices) v *= 0.001;
      scan.ppf_cloud = cv::ppf_match_3d::loadPLYSimple((kSurfaceMatching / scene).c_str(), 1);
      data->scans.push_back(std::move(scan));
    }
    return data;
  }();
  return loaded.get();
}

double seenWithin3mm(const SurfaceMatching& data, const Scan& scan, const Eigen::Isometry3d& pose) {
  const test::ScanAgreement agreement =
      test::agreementWithScan(data.model, data.model_mesh, pose, scan.mesh, 0.003);
  return agreement.seen == 0
             ? 0.0
             : static_cast<double>(agreement.near) / static_cast<double>(agreement.seen);
}

void Parasaurolophus_Srps(benchmark::State& state) {
  const SurfaceMatching* data = surfaceMatching();
  if (!data) return state.SkipWithError("opencv-doc's surface-matching data not found");
  const Scan& scan = data->scans[static_cast<std::size_t>(state.range(0))];
  perception::RecognitionResult result;
  for (auto _ : state) result = perception::recognizeObjects(scan.cloud, data->library);
  state.counters["score"] = result.detections.front().score;
  state.counters["seen_within_3mm"] =
      seenWithin3mm(*data, scan, result.detections.front().input_T_object);
  state.SetLabel(kScenes[state.range(0)]);
}
BENCHMARK(Parasaurolophus_Srps)->DenseRange(0, 1)->Unit(benchmark::kMillisecond)->Iterations(3);

void Parasaurolophus_OpenCvPpf(benchmark::State& state) {
  const SurfaceMatching* data = surfaceMatching();
  if (!data) return state.SkipWithError("opencv-doc's surface-matching data not found");
  const Scan& scan = data->scans[static_cast<std::size_t>(state.range(0))];
  Eigen::Isometry3d best = Eigen::Isometry3d::Identity();
  for (auto _ : state) {
    cv::ppf_match_3d::PPF3DDetector detector(0.025, 0.05);
    detector.trainModel(data->ppf_model);
    std::vector<cv::ppf_match_3d::Pose3DPtr> poses;
    detector.match(scan.ppf_cloud, poses, 1.0 / 40.0, 0.05);
    poses.resize(std::min<std::size_t>(2, poses.size()));
    cv::ppf_match_3d::ICP icp(100, 0.005f, 2.5f, 8);
    icp.registerModelToScene(data->ppf_model, scan.ppf_cloud, poses);
    // The sample takes the first pose after ICP; the pose maps model millimetres to scene ones.
    if (!poses.empty())
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
          best.matrix()(r, c) = poses.front()->pose(r, c) * (c == 3 && r < 3 ? 0.001 : 1.0);
  }
  state.counters["seen_within_3mm"] = seenWithin3mm(*data, scan, best);
  state.SetLabel(kScenes[state.range(0)]);
}
BENCHMARK(Parasaurolophus_OpenCvPpf)
    ->DenseRange(0, 1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

std::optional<modeling::ObjectLibrary> ycbLibrary() {
  const auto data = test::sharedDataDir();
  if (!data || !fs::exists(*data / "ycb_meshes")) return std::nullopt;
  return modeling::loadObjectLibrary(*data / "ycb_meshes");
}

void CarvedYcb(benchmark::State& state) {
  const auto library = ycbLibrary();
  if (!library) return state.SkipWithError("../shared/data/ycb_meshes not found");
  const double leaf = perception::defaultRecognitionLeaf(*library);
  std::vector<double> errors, seconds;
  int right = 0;
  for (auto _ : state) {
    std::mt19937 random(29);
    for (const modeling::LibraryObject& entry : library->objects)
      for (int k = 0; k < 20; ++k) {
        state.PauseTiming();
        const Eigen::Isometry3d truth =
            carving::test::restingPose(entry.object.mesh, random, k % 2 == 1);
        modeling::Mesh placed = entry.object.mesh;
        for (Eigen::Vector3d& v : placed.vertices) v = truth * v;
        const perception::PointCloud input =
            perception::cloudFromMesh(carving::test::carvedOnTable(placed, 192), leaf / 3.0, 1);
        state.ResumeTiming();
        const perception::RecognitionResult result = perception::recognizeObjects(input, *library);
        state.PauseTiming();
        right += result.detections.front().name == entry.object.name;
        errors.push_back(
            test::addS(entry.object.mesh, result.detections.front().input_T_object, truth));
        seconds.push_back(result.seconds);
        state.ResumeTiming();
      }
  }
  std::sort(errors.begin(), errors.end());
  std::sort(seconds.begin(), seconds.end());
  const auto at = [&](double q) {
    return errors[static_cast<std::size_t>(q * static_cast<double>(errors.size() - 1))];
  };
  state.counters["cases"] = static_cast<double>(errors.size());
  state.counters["type_right"] = static_cast<double>(right) / static_cast<double>(errors.size());
  state.counters["adds_within_3mm"] =
      static_cast<double>(
          std::count_if(errors.begin(), errors.end(), [](double e) { return e <= 0.003; })) /
      static_cast<double>(errors.size());
  state.counters["adds_median_mm"] = 1000 * at(0.5);
  state.counters["adds_p95_mm"] = 1000 * at(0.95);
  state.counters["adds_max_mm"] = 1000 * errors.back();
  state.counters["median_s"] = seconds[seconds.size() / 2];
}
BENCHMARK(CarvedYcb)->Unit(benchmark::kSecond)->Iterations(1);

// The five YCB meshes and five libcgal-demo meshes scaled to their sizes, in one folder.
std::optional<modeling::ObjectLibrary> tenObjectLibrary() {
  const auto ycb = ycbLibrary();
  const auto cgal = test::cgalMeshDir();
  if (!ycb || !cgal) return std::nullopt;
  const fs::path folder = test::scratchDir("recognition_bench_ten");
  for (const modeling::LibraryObject& entry : ycb->objects)
    modeling::saveMesh(entry.object.mesh, folder / (entry.object.name + ".ply"));
  const char* const others[] = {"elephant.off", "cow.off", "fandisk.off", "joint.off", "camel.off"};
  for (std::size_t k = 0; k < 5; ++k) {
    modeling::Mesh mesh = modeling::loadMesh(*cgal / others[k]);
    const modeling::AlignedBox box = modeling::boundingBox(mesh);
    const modeling::AlignedBox like = modeling::boundingBox(ycb->objects[k].object.mesh);
    const double scale = (like.max - like.min).norm() / (box.max - box.min).norm();
    for (Eigen::Vector3d& v : mesh.vertices) v = scale * (v - box.min);
    modeling::saveMesh(mesh, folder / (fs::path(others[k]).stem().string() + ".ply"));
  }
  return modeling::loadObjectLibrary(folder);
}

void CarvedTenObjects(benchmark::State& state) {
  const auto ycb = ycbLibrary();
  const auto ten = tenObjectLibrary();
  if (!ycb || !ten)
    return state.SkipWithError("../shared/data/ycb_meshes or libcgal-demo meshes not found");
  const modeling::ObjectLibrary& library = *ten;
  const modeling::LibraryObject& drill = ycb->objects[3];
  std::mt19937 random(5);
  const Eigen::Isometry3d truth = carving::test::restingPose(drill.object.mesh, random, false);
  modeling::Mesh placed = drill.object.mesh;
  for (Eigen::Vector3d& v : placed.vertices) v = truth * v;
  const double leaf = perception::defaultRecognitionLeaf(library);
  const perception::PointCloud input =
      perception::cloudFromMesh(carving::test::carvedOnTable(placed, 192), leaf / 3.0, 1);
  perception::RecognitionResult result;
  if (state.range(0) == 0) {
    for (auto _ : state) result = perception::recognizeObjects(input, library);
  } else {
    const perception::PreparedLibrary prepared(library);
    for (auto _ : state) result = perception::recognizeObjects(input, prepared);
  }
  state.SetLabel(result.detections.front().name + (state.range(0) == 0
                                                       ? ", library prepared in the call"
                                                       : ", library prepared before"));
  state.counters["objects"] = static_cast<double>(library.objects.size());
  state.counters["adds_mm"] =
      1000 * test::addS(drill.object.mesh, result.detections.front().input_T_object, truth);
}
BENCHMARK(CarvedTenObjects)->DenseRange(0, 1)->Unit(benchmark::kMillisecond)->Iterations(3);

// Preparing the ten-object library alone (the difference between the two cases above).
void PrepareTenObjects(benchmark::State& state) {
  const auto ten = tenObjectLibrary();
  if (!ten)
    return state.SkipWithError("../shared/data/ycb_meshes or libcgal-demo meshes not found");
  for (auto _ : state)
    benchmark::DoNotOptimize(
        perception::PreparedLibrary(*ten, 0.0, 1, static_cast<int>(state.range(0))));
  state.SetLabel(std::to_string(state.range(0)) + " thread(s)");
}
BENCHMARK(PrepareTenObjects)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
