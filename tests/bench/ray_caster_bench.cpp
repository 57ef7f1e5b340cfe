// RayCaster throughput on the 75k-triangle Stanford bunny from libcgal-demo, one query at a time
// on the calling thread. Run by hand, e.g.
//   SRPS_CGAL_MESHES=<build>/test-data/cgal/data/meshes <build>/bin/modeling_bench
//       --benchmark_filter=RayCaster
#include "modeling/geometry/mesh.hpp"
#include "modeling/geometry/ray_caster.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace srps::modeling {
namespace {

using Eigen::Vector3d;

// Just enough OFF for the CGAL sample meshes: header, counts, vertex lines, polygon lines (fanned
// into triangles); '#' comments and trailing colour values are ignored. Kept here so the bench
// measures the caster alone, whatever state the project's own readers are in.
std::optional<Mesh> readOff(const std::filesystem::path& path) {
  std::ifstream file(path);
  if (!file) return std::nullopt;
  auto nextLine = [&file](std::istringstream& line) {
    std::string text;
    while (std::getline(file, text)) {
      if (const auto hash = text.find('#'); hash != std::string::npos) text.erase(hash);
      if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
      line.clear();
      line.str(text);
      return true;
    }
    return false;
  };
  std::istringstream line;
  std::string keyword;
  if (!nextLine(line) || !(line >> keyword) || keyword.size() < 3 ||
      keyword.compare(keyword.size() - 3, 3, "OFF") != 0) {
    return std::nullopt;
  }
  long vertexCount = 0;
  long faceCount = 0;
  if (!(line >> vertexCount >> faceCount) &&
      !(nextLine(line) && line >> vertexCount >> faceCount)) {
    return std::nullopt;
  }
  Mesh mesh;
  mesh.vertices.reserve(static_cast<std::size_t>(vertexCount));
  for (long i = 0; i < vertexCount; ++i) {
    Vector3d p;
    if (!nextLine(line) || !(line >> p.x() >> p.y() >> p.z())) return std::nullopt;
    mesh.vertices.push_back(p);
  }
  for (long f = 0; f < faceCount; ++f) {
    int corners = 0;
    if (!nextLine(line) || !(line >> corners) || corners < 3) return std::nullopt;
    std::vector<int> polygon(static_cast<std::size_t>(corners));
    for (int& index : polygon) {
      if (!(line >> index) || index < 0 || index >= vertexCount) return std::nullopt;
    }
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
      mesh.triangles.emplace_back(polygon[0], polygon[k], polygon[k + 1]);
    }
  }
  return mesh;
}

struct Bunny {
  Mesh mesh;
  std::unique_ptr<RayCaster> caster;
  Vector3d lower;
  Vector3d upper;
};

std::string& loadError() {
  static std::string message;
  return message;
}

// Loaded and built once for all benchmarks: the BVH build is not what is measured.
const Bunny* bunny(std::string& error) {
  static const std::optional<Bunny> loaded = []() -> std::optional<Bunny> {
    const char* env = std::getenv("SRPS_CGAL_MESHES");
    const std::filesystem::path folder =
        env != nullptr && env[0] != '\0' ? env : "build/test-data/cgal/data/meshes";
    std::optional<Mesh> mesh = readOff(folder / "bunny00.off");
    if (!mesh || mesh->empty()) {
      loadError() = (folder / "bunny00.off").string() +
                    " is missing or unreadable; set SRPS_CGAL_MESHES to the CGAL mesh folder";
      return std::nullopt;
    }
    Bunny result;
    result.mesh = std::move(*mesh);
    result.caster = std::make_unique<RayCaster>(result.mesh);
    result.lower = result.upper = result.mesh.vertices.front();
    for (const Vector3d& p : result.mesh.vertices) {
      result.lower = result.lower.cwiseMin(p);
      result.upper = result.upper.cwiseMax(p);
    }
    return result;
  }();
  if (!loaded) {
    error = loadError();
    return nullptr;
  }
  return &*loaded;
}

struct Ray {
  Vector3d origin;
  Vector3d direction;
};

// Rays from random points of the sphere circumscribing the bounding box, aimed at random points
// inside the box: most hit, some graze past the ears and miss.
std::vector<Ray> makeRays(const Bunny& b, std::size_t count) {
  std::mt19937 random(12345u);
  std::normal_distribution<double> gaussian;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Vector3d centre = 0.5 * (b.lower + b.upper);
  const double radius = 0.5 * (b.upper - b.lower).norm();
  std::vector<Ray> rays;
  rays.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const Vector3d onSphere =
        centre +
        radius * Vector3d(gaussian(random), gaussian(random), gaussian(random)).normalized();
    const Vector3d target =
        b.lower +
        (b.upper - b.lower).cwiseProduct(Vector3d(unit(random), unit(random), unit(random)));
    rays.push_back({onSphere, target - onSphere});
  }
  return rays;
}

void BM_RayCasterFirstHit(benchmark::State& state) {
  std::string error;
  const Bunny* b = bunny(error);
  if (b == nullptr) {
    state.SkipWithError(error.c_str());
    return;
  }
  const std::vector<Ray> rays = makeRays(*b, 1 << 16);
  std::size_t i = 0;
  std::size_t hits = 0;
  for (auto _ : state) {
    const Ray& ray = rays[i];
    const auto hit = b->caster->firstHit(ray.origin, ray.direction);
    hits += hit.has_value();
    benchmark::DoNotOptimize(hit);
    i = (i + 1) & (rays.size() - 1);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.counters["hit_fraction"] =
      static_cast<double>(hits) / static_cast<double>(std::max<int64_t>(state.iterations(), 1));
  state.counters["triangles"] = static_cast<double>(b->mesh.triangleCount());
}
BENCHMARK(BM_RayCasterFirstHit);

void BM_RayCasterAllHits(benchmark::State& state) {
  std::string error;
  const Bunny* b = bunny(error);
  if (b == nullptr) {
    state.SkipWithError(error.c_str());
    return;
  }
  const std::vector<Ray> rays = makeRays(*b, 1 << 16);
  std::size_t i = 0;
  for (auto _ : state) {
    const Ray& ray = rays[i];
    benchmark::DoNotOptimize(b->caster->allHits(ray.origin, ray.direction));
    i = (i + 1) & (rays.size() - 1);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_RayCasterAllHits);

// Query points spread through the bounding box grown by a quarter on each side: many lie far
// from the surface, where the search sphere overlaps many BVH leaves.
std::vector<Vector3d> queriesInBox(const Bunny& b, std::size_t count) {
  std::mt19937 random(54321u);
  std::uniform_real_distribution<double> unit(-0.25, 1.25);
  std::vector<Vector3d> queries(count);
  for (Vector3d& q : queries) {
    q = b.lower +
        (b.upper - b.lower).cwiseProduct(Vector3d(unit(random), unit(random), unit(random)));
  }
  return queries;
}

// Query points within about 1% of the bounding-box diagonal of the surface, as fingertip contact
// searches are.
std::vector<Vector3d> queriesNearSurface(const Bunny& b, std::size_t count) {
  std::mt19937 random(98765u);
  std::normal_distribution<double> gaussian;
  std::uniform_int_distribution<std::size_t> vertex(0, b.mesh.vertexCount() - 1);
  const double spread = 0.01 * (b.upper - b.lower).norm();
  std::vector<Vector3d> queries(count);
  for (Vector3d& q : queries) {
    q = b.mesh.vertices[vertex(random)] +
        spread * Vector3d(gaussian(random), gaussian(random), gaussian(random));
  }
  return queries;
}

void runClosestPoint(benchmark::State& state,
                     std::vector<Vector3d> (*makeQueries)(const Bunny&, std::size_t)) {
  std::string error;
  const Bunny* b = bunny(error);
  if (b == nullptr) {
    state.SkipWithError(error.c_str());
    return;
  }
  const std::vector<Vector3d> queries = makeQueries(*b, 1 << 16);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(b->caster->closestPoint(queries[i]));
    i = (i + 1) & (queries.size() - 1);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

void BM_RayCasterClosestPoint(benchmark::State& state) { runClosestPoint(state, &queriesInBox); }
BENCHMARK(BM_RayCasterClosestPoint);

void BM_RayCasterClosestPointNearSurface(benchmark::State& state) {
  runClosestPoint(state, &queriesNearSurface);
}
BENCHMARK(BM_RayCasterClosestPointNearSurface);

}  // namespace
}  // namespace srps::modeling
