#include "carving/carve_model.hpp"

#include "carving/detail/model_silhouette.hpp"
#include "carving/detail/octree_export.hpp"
#include "carving/detail/silhouette_coverage.hpp"
#include "modeling/atomic_file.hpp"
#include "modeling/available_memory.hpp"
#include "modeling/geometry/mesh_io.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>
#include <sstream>

namespace srps::carving {
namespace {

// A camera corrected by more than this is named: beyond calibration error, more likely a wrong
// camera or a silhouette of something else.
constexpr double kLargeCameraCorrectionPx = 10.0;

class StageClock {
 public:
  StageClock(CarvedModel& model, const CarveModelOptions& options)
      : model_(model), options_(options) {}
  // Closes the running stage (if any) and opens `name`.
  void start(const std::string& name) {
    stop();
    name_ = name;
    started_ = std::chrono::steady_clock::now();
    if (options_.progress) options_.progress(name, 0.0);
  }
  void stop() {
    if (name_.empty()) return;
    model_.timings.emplace_back(
        name_, std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count());
    name_.clear();
  }

 private:
  CarvedModel& model_;
  const CarveModelOptions& options_;
  std::string name_;
  std::chrono::steady_clock::time_point started_;
};

// The least the carving of `lattice` allocates per leaf at once, from its dense structures alone:
// while meshing, the model's and the mesher's occupancy bits and, for the largest component, a
// 4-byte label per leaf; while writing the octrees, the model's bits and a byte per leaf with an
// seventh more for the coarser levels (octree_export's block states). The surface's mesh and
// colours come on top.
std::uint64_t leastCarvingBytes(const LeafLattice& lattice, const CarveModelOptions& options) {
  const double meshing = 2.0 / 8.0 + (options.mesh.largest_component_only ? 4.0 : 0.0);
  const double exporting = 1.0 / 8.0 + 8.0 / 7.0;
  return static_cast<std::uint64_t>(static_cast<double>(lattice.leafCount()) *
                                    std::max(meshing, exporting));
}

// Refuses a lattice whose dense structures alone exceed the memory the process may still use,
// before any of it is allocated.
void checkCarvingMemory(const LeafLattice& lattice, const CarveModelOptions& options) {
  const std::optional<std::uint64_t> available = modeling::availableMemoryBytes();
  const std::uint64_t needed = leastCarvingBytes(lattice, options);
  if (!available || needed <= *available) return;
  std::ostringstream why;
  why << "resolution " << options.resolution << " makes a lattice of " << lattice.count.x() << " x "
      << lattice.count.y() << " x " << lattice.count.z() << " leaves, which needs at least "
      << modeling::formatBytes(needed) << " to carve; " << modeling::formatBytes(*available)
      << " of memory is available (lower --resolution)";
  throw CarvingError(why.str());
}

// What meshing allocates per triangle of the voxel surface at its peak: the surface and its
// corner map, the smoothing's neighbour lists, and the decimation's halfedge mesh with its edge
// queue and crossing grid. Measured as the peak resident set over the voxel grid's: 216 to 228
// bytes per triangle for balls with a pit of 64 k to 1.02 M voxel triangles (10 Taubin
// iterations, decimated to 20,000) with the decimation of before, OpenMesh's; CGAL's with the
// crossing test takes 16 bytes per triangle more (the demo at 512, 577 k triangles to 4,000: 134
// against 125 MB). The bound takes a little less, so that it refuses only what cannot fit.
constexpr std::uint64_t kMeshingBytesPerVoxelTriangle = 220;

// The model's mesh, its voxel surface bounded by the memory the process may still use (and by
// options.mesh.max_voxel_triangles when that is lower), refused before the surface is built.
modeling::Mesh meshWithinMemory(const modeling::VoxelGrid& occupancy,
                                const CarveModelOptions& options,
                                modeling::OccupancyMeshReport* report) {
  modeling::OccupancyMeshOptions mesh_options = options.mesh;
  const std::optional<std::uint64_t> available = modeling::availableMemoryBytes();
  std::size_t memory_limit = 0;
  if (available) {
    memory_limit = static_cast<std::size_t>(
        std::max<std::uint64_t>(1, *available / kMeshingBytesPerVoxelTriangle));
    if (mesh_options.max_voxel_triangles == 0 || memory_limit < mesh_options.max_voxel_triangles)
      mesh_options.max_voxel_triangles = memory_limit;
  }
  try {
    return modeling::meshFromOccupancy(occupancy, mesh_options, report);
  } catch (const modeling::VoxelSurfaceTooLarge& too_large) {
    std::ostringstream why;
    why << "the model's voxel surface has " << too_large.triangles << " triangles";
    if (too_large.limit == memory_limit)
      why << ", which need at least "
          << modeling::formatBytes(too_large.triangles * kMeshingBytesPerVoxelTriangle)
          << " to mesh; " << modeling::formatBytes(*available)
          << " of memory is available (lower --resolution)";
    else
      why << ", more than the " << too_large.limit << " allowed (lower --resolution)";
    throw CarvingError(why.str());
  }
}

}  // namespace

std::size_t CarvedModel::occupiedLeaves() const { return countOccupied(occupancy); }

double CarvedModel::volumeM3() const {
  return static_cast<double>(occupiedLeaves()) * std::pow(lattice.leaf_size, 3);
}

namespace {

CarvedModel carveViews(const perception::MultiViewDataset& dataset,
                       const CarveModelOptions& options) {
  CarvedModel model;
  StageClock clock(model, options);

  clock.start("load_and_silhouettes");
  CarvingInputOptions input_options;
  input_options.good_views_only = !options.all_views;
  input_options.load_colour = true;
  input_options.silhouette.clear_contour_backdrop = !options.raw_contours;
  CarvingInput input = prepareCarvingInput(dataset, input_options);
  model.views_used = input.views.size();
  model.views_total = dataset.views.size();

  clock.start("working_volume");
  model.volume_from_views = !options.volume;
  model.volume = options.volume ? *options.volume : workingVolumeFromViews(input.views);
  model.lattice = makeLattice(model.volume, options.resolution);
  checkCarvingMemory(model.lattice, options);

  std::vector<ViewCorrection> corrections;
  if (options.refine_cameras) {
    clock.start("camera_refinement");
    CameraRefinementOptions refine_options;
    refine_options.threads = options.threads;
    CameraRefinement refined = refineCameras(input.views, model.volume, refine_options);
    input.views = std::move(refined.views);
    corrections = std::move(refined.corrections);
    for (std::size_t v = 0; v < corrections.size(); ++v)
      if (corrections[v].largest_motion_px > kLargeCameraCorrectionPx) {
        std::ostringstream warning;
        warning << "the camera of "
                << dataset.views[input.dataset_index[v]].image.filename().string()
                << " disagrees with the other views by " << corrections[v].largest_motion_px
                << " px";
        model.warnings.push_back(warning.str());
      }
  }

  clock.start("visual_hull");
  VisualHullOptions hull_options;
  hull_options.threads = options.threads;
  if (options.progress)
    hull_options.progress = [&options](double f) { options.progress("visual_hull", f); };
  VisualHull hull = carveVisualHull(input.views, model.lattice, hull_options);
  model.hull = hull.stats;
  if (hull.stats.occupied_leaves == 0)
    throw CarvingError(
        "the visual hull is empty: the silhouettes' cones do not meet inside the working volume "
        "(check the "
        "cameras, the silhouettes or the working volume)");
  model.unseen_leaves = countUnseenLeaves(hull.occupancy, model.lattice, input.views);
  if (model.unseen_leaves > 0)
    model.warnings.push_back(std::to_string(model.unseen_leaves) + " of " +
                             std::to_string(hull.stats.occupied_leaves) +
                             " leaves are seen by no view and kept; the working volume reaches "
                             "beyond the cameras' views");
  model.occupancy = std::move(hull.occupancy);

  if (options.photo && options.photo_method == PhotoMethod::stereo) {
    clock.start("depth_maps");
    DepthMapOptions map_options = options.depth_maps;
    map_options.threads = options.threads;
    const std::vector<DepthMap> maps = planeSweepDepthMaps(
        input.views, input.colours, model.occupancy, model.lattice, map_options);
    clock.start("depth_fusion");
    DepthFusionOptions fusion_options = options.depth_fusion;
    fusion_options.threads = options.threads;
    DepthFusion fused =
        fuseDepthMaps(model.occupancy, model.lattice, input.views, maps, fusion_options);
    model.stereo = fused.stats;
    model.occupancy = std::move(fused.occupancy);
    if (countOccupied(model.occupancy) == 0)
      throw CarvingError("the depth maps carved the whole visual hull away");
  } else if (options.photo) {
    clock.start("photo_hull");
    PhotoHull photo = carvePhotoHull(model.occupancy, model.lattice, input.views, input.colours,
                                     options.photo_hull);
    model.photo = photo.stats;
    model.occupancy = std::move(photo.occupancy);
    if (countOccupied(model.occupancy) == 0) {
      std::ostringstream why;
      why << "the photo hull is empty: no leaf is photo-consistent at a colour deviation of "
          << options.photo_hull.max_std_dev;
      throw CarvingError(why.str());
    }
  }

  clock.start("octree_colours");
  model.colours = surfaceColours(model.occupancy, model.lattice, input.views, input.colours);
  model.leaf_states = decideLeafStates(model.occupancy, model.colours);

  clock.start("mesh");
  model.mesh = meshWithinMemory(model.occupancy, options, &model.mesh_report);
  std::vector<Eigen::Vector3d> camera_centres;
  for (const CarvingView& view : input.views)
    camera_centres.push_back(view.camera.world_T_camera.translation());
  model.observed_faces =
      observedFaces(model.mesh, model.occupancy, model.lattice, model.colours, camera_centres);

  clock.start("sections");
  model.sections = crossSections(model.occupancy);

  clock.start("silhouette_consistency");
  const OccupancySilhouette occupancy_silhouette(model.occupancy);
  for (std::size_t v = 0; v < input.views.size(); ++v) {
    const perception::Mask& silhouette = input.views[v].silhouette;
    const perception::Mask leaves = occupancy_silhouette.inView(input.views[v].camera);
    ViewAgreement view;
    view.image = dataset.views[input.dataset_index[v]].image.filename().string();
    view.photograph = dataset.views[input.dataset_index[v]].image;
    view.mask = silhouette;
    view.silhouette = input.silhouette_source[v];
    view.backdrop_cleared_px = input.backdrop_cleared_px[v];
    view.mesh_iou = maskIoU(projectMesh(model.mesh, input.views[v].camera), silhouette);
    view.leaf_iou = maskIoU(leaves, silhouette);
    view.uncovered_band_px = silhouetteCoverage(silhouette, leaves).uncoveredBandPx();
    if (!corrections.empty()) view.correction = corrections[v];
    model.min_mesh_iou = std::min(model.min_mesh_iou, view.mesh_iou);
    model.views.push_back(std::move(view));
  }
  clock.stop();
  return model;
}

}  // namespace

CarvedModel carveModel(const perception::MultiViewDataset& dataset,
                       const CarveModelOptions& options) {
  // The carving names views by number; the data set is named here, once for every caller.
  try {
    return carveViews(dataset, options);
  } catch (const CarvingError& e) {
    throw CarvingError(dataset.folder.string() + ": " + e.what());
  }
}

void writeCarvedModelFiles(const CarvedModel& model, const std::filesystem::path& folder) {
  modeling::writeFileAtomically(folder / "model.bt",
                                octreeBinary(model.leaf_states, model.lattice));
  modeling::writeFileAtomically(folder / "model.ot",
                                colorOctree(model.occupancy, model.lattice, model.colours));
  modeling::saveMesh(model.mesh, folder / "model.ply");
}

}  // namespace srps::carving
