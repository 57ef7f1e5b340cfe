// Property battery over every mesh that libcgal-demo ships: whatever the file, what srps reads
// and reports must agree with independent readings and formulas written here.
#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/mesh_report.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace srps::modeling {
namespace {

namespace fs = std::filesystem;

// Counts read straight from an OFF file: vertices, and triangles after fan triangulation of each
// n-gon (n − 2). Comments and the optional dimension line are skipped.
struct OffCounts {
  std::size_t vertices = 0, triangles = 0;
};
std::optional<OffCounts> readOffCounts(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::string> tokens;
  auto next_line = [&]() {
    while (std::getline(in, line)) {
      line = line.substr(0, line.find('#'));
      if (line.find_first_not_of(" \t\r") != std::string::npos) return true;
    }
    return false;
  };
  if (!next_line()) return std::nullopt;
  std::istringstream header(line);
  std::string magic;
  header >> magic;
  long v = -1, f = -1;
  if (!(header >> v >> f)) {
    if (!next_line()) return std::nullopt;
    std::istringstream counts(line);
    if (!(counts >> v >> f)) return std::nullopt;
  }
  OffCounts counts{static_cast<std::size_t>(v), 0};
  for (long i = 0; i < v; ++i)
    if (!next_line()) return std::nullopt;
  for (long i = 0; i < f; ++i) {
    if (!next_line()) return std::nullopt;
    std::istringstream face(line);
    long n = 0;
    face >> n;
    counts.triangles += static_cast<std::size_t>(std::max(0L, n - 2));
  }
  return counts;
}

// Heron's formula, independent of the cross-product area srps uses.
double heronArea(const Mesh& mesh) {
  double area = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    double s[3];
    for (int k = 0; k < 3; ++k) s[k] = (mesh.corner(t, k) - mesh.corner(t, (k + 1) % 3)).norm();
    std::sort(s, s + 3);  // Kahan's stable arrangement, a ≥ b ≥ c
    const double a = s[2], b = s[1], c = s[0];
    const double q = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
    area += 0.25 * std::sqrt(std::max(0.0, q));
  }
  return area;
}

// Volume as the flux of the field (x − x0, 0, 0) through the surface: ∑ area·n_x·mean(x − x0).
double fluxVolume(const Mesh& mesh) {
  const double x0 = mesh.vertices.empty() ? 0.0 : mesh.vertices[0].x();
  double volume = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3d area_normal = 0.5 * mesh.areaNormal(t);
    const double mean_x =
        (mesh.corner(t, 0).x() + mesh.corner(t, 1).x() + mesh.corner(t, 2).x()) / 3.0 - x0;
    volume += area_normal.x() * mean_x;
  }
  return volume;
}

// Generalised winding number: 1 inside a closed outward surface, 0 outside.
double windingNumber(const Mesh& mesh, const Eigen::Vector3d& x) {
  double total = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3d a = mesh.corner(t, 0) - x, b = mesh.corner(t, 1) - x,
                          c = mesh.corner(t, 2) - x;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    total += 2.0 * std::atan2(a.dot(b.cross(c)),
                              la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
  }
  return total / (4.0 * std::numbers::pi);
}

TEST(MeshCorpus, EveryCgalMeshAgreesWithIndependentReadings) {
  const auto dir = test::cgalMeshDir();
  SRPS_REQUIRE_DATA(dir, "libcgal-demo meshes (data.tar.gz unpacked by the build)");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(*dir)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_GT(files.size(), 100u);

  std::size_t loaded = 0, closed = 0, checked_off = 0;
  std::vector<std::string> rejected;
  for (const auto& file : files) {
    SCOPED_TRACE(file.filename().string());
    Mesh mesh;
    try {
      mesh = loadMesh(file);
    } catch (const MeshFileError& e) {
      // A rejection must say which file it is about.
      EXPECT_NE(std::string(e.what()).find(file.filename().string()), std::string::npos)
          << e.what();
      rejected.push_back(file.filename().string() + ": " + e.what());
      continue;
    }
    ++loaded;
    if (file.extension() == ".off") {
      const auto counts = readOffCounts(file);
      ASSERT_TRUE(counts) << "srps loaded a file the independent reader cannot read";
      EXPECT_EQ(mesh.vertexCount(), counts->vertices);
      EXPECT_EQ(mesh.triangleCount(), counts->triangles);
      ++checked_off;
    }
    const MeshReport report = inspectMesh(mesh);
    EXPECT_EQ(report.vertices, mesh.vertexCount());
    EXPECT_EQ(report.triangles, mesh.triangleCount());
    const double heron = heronArea(mesh);
    EXPECT_NEAR(report.area, heron, 1e-9 * std::max(1.0, heron));
    if (!report.closed || !report.orientable) {
      EXPECT_FALSE(report.volume.has_value());
      continue;
    }
    ++closed;
    ASSERT_TRUE(report.volume.has_value());
    EXPECT_GT(*report.volume, 0.0);
    const double diagonal = (report.bbox.max - report.bbox.min).norm();
    EXPECT_NEAR(*report.volume, fluxVolume(mesh), 1e-9 * diagonal * diagonal * diagonal);

    // Outward normals: just outside each sampled face the winding number is 0, just inside 1.
    const std::size_t samples = 6;
    int good = 0;
    for (std::size_t i = 0; i < samples; ++i) {
      const std::size_t t = (i * 7919 + 13) % mesh.triangleCount();
      const Eigen::Vector3d n = mesh.areaNormal(t);
      if (n.norm() < 1e-12 * diagonal * diagonal) continue;
      const Eigen::Vector3d centroid =
          (mesh.corner(t, 0) + mesh.corner(t, 1) + mesh.corner(t, 2)) / 3.0;
      const double offset = 1e-6 * diagonal;
      const double outside = windingNumber(mesh, centroid + offset * n.normalized());
      const double inside = windingNumber(mesh, centroid - offset * n.normalized());
      good += std::abs(outside) < 0.1 && std::abs(inside - 1.0) < 0.1;
    }
    EXPECT_GE(good, static_cast<int>(samples) - 1) << "normals do not point outward";
  }
  for (const auto& r : rejected) std::cout << "[ rejected ] " << r << '\n';
  std::cout << "[ corpus   ] " << loaded << " of " << files.size() << " meshes loaded, " << closed
            << " closed, " << checked_off << " OFF counts checked\n";
  // The corpus is real-world data; a handful of its files are deliberately broken.
  EXPECT_GE(loaded, files.size() * 9 / 10);
  EXPECT_GE(closed, 40u);
}

}  // namespace
}  // namespace srps::modeling
