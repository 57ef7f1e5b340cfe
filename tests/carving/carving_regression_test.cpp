// Dataset-driven regression: every real data set of data/regression/carving.json is carved with
// the working volume found from its views, and checked against the manifest's tolerances in its
// good views: those whose silhouette the other views do not contradict (see the manifest).
// Entries with refine_cameras carve with the cameras corrected by silhouette coherence first.

#include "carving/camera_refinement.hpp"
#include "carving/carving_input.hpp"
#include "carving/detail/model_silhouette.hpp"
#include "carving/detail/silhouette_coverage.hpp"
#include "carving/visual_hull.hpp"
#include "carving/working_volume.hpp"
#include "modeling/geometry/mesh_from_occupancy.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/mesh_topology.hpp"
#include "perception/multiview_dataset.hpp"
#include "tests/support/test_data.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <limits>

namespace srps::carving {
namespace {

nlohmann::json manifest() {
  std::ifstream in(std::string(SRPS_SOURCE_DIR) + "/data/regression/carving.json");
  return nlohmann::json::parse(in);
}

// Bounds of the occupied leaf cubes.
modeling::AlignedBox occupiedBox(const modeling::VoxelGrid& g) {
  Eigen::Vector3i lo = Eigen::Vector3i::Constant(std::numeric_limits<int>::max()), hi = -lo;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        if (g.at(i, j, k)) {
          lo = lo.cwiseMin(Eigen::Vector3i(i, j, k));
          hi = hi.cwiseMax(Eigen::Vector3i(i, j, k));
        }
  return {g.origin + g.voxel_size * lo.cast<double>(),
          g.origin + g.voxel_size * (hi.array() + 1).matrix().cast<double>()};
}

double minOf(const std::vector<double>& values) {
  return values.empty() ? 0.0 : *std::min_element(values.begin(), values.end());
}
double medianOf(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

// The projected silhouette IoU of a carved model in the good views (silhouetteCoverage of the
// leaves within the manifest's band): the B-Rep's (the smoothed mesh of the leaves, what the
// grasp planner takes) against the entry's min_iou and median_iou, the leaves' own against
// min_leaf_iou.
struct ViewConsistency {
  std::vector<double> ious, leaf_ious;  // good views, in order
  std::string set_aside;                // the others, named with their band width
};

ViewConsistency checkGoodViews(const perception::MultiViewDataset& dataset,
                               const std::vector<CarvingView>& views, const CarvingInput& input,
                               const VisualHull& hull, const nlohmann::json& entry,
                               double max_band_px) {
  ViewConsistency result;
  const modeling::Mesh mesh = modeling::meshFromOccupancy(hull.occupancy);
  const OccupancySilhouette occupancy_silhouette(hull.occupancy);
  for (std::size_t v = 0; v < views.size(); ++v) {
    const auto& view = views[v];
    const perception::Mask leaves = occupancy_silhouette.inView(view.camera);
    const double band = silhouetteCoverage(view.silhouette, leaves).uncoveredBandPx();
    const std::string image = dataset.views[input.dataset_index[v]].image.filename().string();
    if (band > max_band_px) {
      char why[64];
      std::snprintf(why, sizeof why, " %s (%.1f px)", image.c_str(), band);
      result.set_aside += why;
      continue;
    }
    result.ious.push_back(maskIoU(projectMesh(mesh, view.camera), view.silhouette));
    result.leaf_ious.push_back(maskIoU(leaves, view.silhouette));
    EXPECT_GE(result.ious.back(), entry.at("min_iou").get<double>()) << image;
    EXPECT_GE(result.leaf_ious.back(), entry.at("min_leaf_iou").get<double>()) << image;
  }
  // The criterion sets aside the odd inconsistent view, never a data set's bulk.
  EXPECT_GE(10 * result.ious.size(), 9 * views.size());
  if (result.ious.empty())
    ADD_FAILURE() << "no good view";
  else
    EXPECT_GE(medianOf(result.ious), entry.at("median_iou").get<double>());
  return result;
}

// The views to carve: the input's, or with the cameras corrected when the entry asks for it.
std::vector<CarvingView> viewsToCarve(const CarvingInput& input, const modeling::AlignedBox& volume,
                                      const nlohmann::json& entry) {
  if (!entry.value("refine_cameras", false)) return input.views;
  const auto start = std::chrono::steady_clock::now();
  const CameraRefinement refined = refineCameras(input.views, volume, {.threads = 2});
  double largest = 0;
  for (const ViewCorrection& c : refined.corrections)
    largest = std::max(largest, c.largest_motion_px);
  std::printf("%-16s cameras refined in %.1f s: largest correction %.1f px\n",
              entry.at("name").get<std::string>().c_str(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
              largest);
  return refined.views;
}

modeling::AlignedBox tightBoxOf(const nlohmann::json& entry) {
  const auto& b = entry.at("tight_box");
  const auto corner = [](const nlohmann::json& c) {
    return Eigen::Vector3d(c[0].get<double>(), c[1].get<double>(), c[2].get<double>());
  };
  return {corner(b[0]), corner(b[1])};
}

TEST(CarvingRegression, RealDataSetsMeetTheManifestTolerances) {
  const auto data = srps::test::sharedDataDir();
  SRPS_REQUIRE_DATA(data, "the shared real data folder");
  const nlohmann::json about = manifest();
  const nlohmann::json& cases = about.at("datasets");
  const double max_band_px = about.at("good_view_max_uncovered_band_px").get<double>();
  ASSERT_GE(cases.size(), 3u);
  std::printf("%-16s %5s %5s %5s %9s %8s %8s %9s %9s %10s %7s %6s\n", "data set", "views", "good",
              "res", "leaves", "min IoU", "med IoU", "leaf min", "leaf med", "box excess", "closed",
              "time");
  for (const auto& entry : cases) {
    const std::string name = entry.at("name");
    const auto folder = *data / entry.at("folder").get<std::string>();
    if (!std::filesystem::exists(folder)) {
      std::printf("%-16s skipped: %s absent\n", name.c_str(), folder.string().c_str());
      continue;
    }
    SCOPED_TRACE(name);
    const auto start = std::chrono::steady_clock::now();
    const perception::MultiViewDataset dataset = perception::loadDataset(folder);
    const CarvingInput input = prepareCarvingInput(dataset);
    const modeling::AlignedBox volume = workingVolumeFromViews(input.views);
    const std::vector<CarvingView> views = viewsToCarve(input, volume, entry);
    const LeafLattice lattice = makeLattice(volume, entry.at("resolution").get<int>());
    const VisualHull hull = carveVisualHull(views, lattice, {.threads = 2, .progress = {}});
    ASSERT_GT(hull.stats.occupied_leaves, 1000u);

    // All views carve; only the good ones are held to the IoU tolerances.
    const ViewConsistency consistency =
        checkGoodViews(dataset, views, input, hull, entry, max_band_px);
    if (!consistency.set_aside.empty())
      std::printf("%-16s contradicted by the other views, IoU not checked:%s\n", name.c_str(),
                  consistency.set_aside.c_str());

    // Inside the tight box plus the margin, except on the side no view sees from outside.
    double excess = 0;
    if (entry.contains("tight_box")) {
      const modeling::AlignedBox tight = tightBoxOf(entry);
      const Eigen::Vector3d& tight_min = tight.min;
      const Eigen::Vector3d& tight_max = tight.max;
      const double margin = entry.at("box_margin_leaves").get<double>() * lattice.leaf_size +
                            entry.value("box_margin_m", 0.0) + 1e-9;
      const modeling::AlignedBox model = occupiedBox(hull.occupancy);
      for (int a = 0; a < 3; ++a)
        for (const bool low : {true, false}) {
          const double beyond = low ? tight_min[a] - model.min[a] : model.max[a] - tight_max[a];
          double allowed = margin;
          if (entry.contains("unseen_side")) {
            const auto& unseen = entry.at("unseen_side");
            if (unseen.at("axis").get<int>() == a &&
                (unseen.at("side").get<std::string>() == "min") == low)
              allowed = unseen.at("margin_m").get<double>();
          }
          excess = std::max(excess, beyond);
          EXPECT_LE(beyond, allowed) << "axis " << a << (low ? " min" : " max");
        }
    }

    // The B-Rep at a moderate resolution: closed, manifold, outward; and there the hierarchical
    // leaves are those of the dense loop on real cameras too.
    const LeafLattice coarse = makeLattice(volume, entry.at("mesh_resolution").get<int>());
    EXPECT_EQ(carveVisualHull(views, coarse).occupancy.occupied,
              denseVisualHull(views, coarse).occupied);
    modeling::OccupancyMeshOptions mesh_options;
    mesh_options.target_triangles = entry.at("mesh_faces").get<std::size_t>();
    modeling::OccupancyMeshReport report;
    const modeling::Mesh mesh = modeling::meshFromOccupancy(
        carveVisualHull(views, coarse).occupancy, mesh_options, &report);
    const modeling::MeshTopology topology = modeling::analyzeTopology(mesh);
    EXPECT_TRUE(topology.closed());
    EXPECT_TRUE(topology.consistentlyOriented());
    EXPECT_GT(modeling::signedVolume(mesh), 0);
    EXPECT_LE(mesh.triangleCount(), mesh_options.target_triangles);

    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%-16s %5zu %5zu %5d %9zu %8.4f %8.4f %9.4f %9.4f %9.4fm %7s %5.1fs\n",
                name.c_str(), views.size(), consistency.ious.size(),
                entry.at("resolution").get<int>(), hull.stats.occupied_leaves,
                minOf(consistency.ious), medianOf(consistency.ious), minOf(consistency.leaf_ious),
                medianOf(consistency.leaf_ious), excess, topology.closed() ? "yes" : "no", seconds);
  }
}

// Carved in the data set's own tight box (the `--bbox` a user gives from its README): the model,
// its leaves and its mesh, stays inside the box plus one leaf on every side, and the box cuts away
// nothing the good views' silhouettes show (the same IoU tolerances).
TEST(CarvingRegression, InTheDataSetsOwnBoxTheModelStaysInsideIt) {
  const auto data = srps::test::sharedDataDir();
  SRPS_REQUIRE_DATA(data, "the shared real data folder");
  const nlohmann::json about = manifest();
  const double max_band_px = about.at("good_view_max_uncovered_band_px").get<double>();
  std::size_t checked = 0;
  for (const auto& entry : about.at("datasets")) {
    const auto folder = *data / entry.at("folder").get<std::string>();
    if (!entry.contains("tight_box") || !std::filesystem::exists(folder)) continue;
    SCOPED_TRACE(entry.at("name").get<std::string>());
    const perception::MultiViewDataset dataset = perception::loadDataset(folder);
    const CarvingInput input = prepareCarvingInput(dataset);
    const modeling::AlignedBox tight = tightBoxOf(entry);
    const std::vector<CarvingView> views = viewsToCarve(input, tight, entry);
    const LeafLattice lattice = makeLattice(tight, entry.at("resolution").get<int>());
    const VisualHull hull = carveVisualHull(views, lattice, {.threads = 2, .progress = {}});
    const ViewConsistency consistency =
        checkGoodViews(dataset, views, input, hull, entry, max_band_px);
    std::printf(
        "%-16s in its own box: %zu leaves, min / median IoU %.4f / %.4f, leaves' %.4f / %.4f\n",
        entry.at("name").get<std::string>().c_str(), hull.stats.occupied_leaves,
        minOf(consistency.ious), medianOf(consistency.ious), minOf(consistency.leaf_ious),
        medianOf(consistency.leaf_ious));
    const modeling::AlignedBox leaves = occupiedBox(hull.occupancy);
    const double leaf = lattice.leaf_size + 1e-9;
    EXPECT_TRUE((leaves.min.array() >= tight.min.array() - leaf).all()) << leaves.min.transpose();
    EXPECT_TRUE((leaves.max.array() <= tight.max.array() + leaf).all()) << leaves.max.transpose();

    const LeafLattice coarse = makeLattice(tight, entry.at("mesh_resolution").get<int>());
    modeling::OccupancyMeshOptions mesh_options;
    mesh_options.target_triangles = entry.at("mesh_faces").get<std::size_t>();
    const modeling::Mesh mesh =
        modeling::meshFromOccupancy(carveVisualHull(views, coarse).occupancy, mesh_options);
    const modeling::AlignedBox surface = modeling::boundingBox(mesh);
    const double coarse_leaf = coarse.leaf_size + 1e-9;
    EXPECT_TRUE((surface.min.array() >= tight.min.array() - coarse_leaf).all())
        << surface.min.transpose();
    EXPECT_TRUE((surface.max.array() <= tight.max.array() + coarse_leaf).all())
        << surface.max.transpose();
    EXPECT_TRUE(modeling::analyzeTopology(mesh).closed());
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "no data set with a tight box is present";
}

}  // namespace
}  // namespace srps::carving
