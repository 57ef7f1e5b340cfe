#pragma once

#include "carving/camera_refinement.hpp"
#include "carving/carving_input.hpp"
#include "carving/cross_sections.hpp"
#include "carving/depth_fusion.hpp"
#include "carving/depth_maps.hpp"
#include "carving/face_observation.hpp"
#include "carving/leaf_states.hpp"
#include "carving/photo_hull.hpp"
#include "carving/surface_colours.hpp"
#include "carving/visual_hull.hpp"
#include "carving/working_volume.hpp"
#include "modeling/geometry/mesh.hpp"
#include "modeling/geometry/mesh_from_occupancy.hpp"
#include "perception/multiview_dataset.hpp"
#include "perception/silhouette.hpp"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace srps::carving {

// How the photo-consistent model is carved inside the visual hull: multi-view stereo's depth maps
// fused as free space (planeSweepDepthMaps, fuseDepthMaps), or Kutulakos–Seitz space carving by
// colour variance (carvePhotoHull). docs/carving.md compares them.
enum class PhotoMethod { stereo, colour_variance };

// The carving job of `srps carve` and `srps pipeline`: a data set's views in, the model out.
struct CarveModelOptions {
  int resolution = 128;  // leaves along the working volume's longest side
  // The working volume (data set frame, m); nullopt: from the views (workingVolumeFromViews).
  std::optional<modeling::AlignedBox> volume;
  bool photo = false;  // also carve the photo-consistent model inside the visual hull
  PhotoMethod photo_method = PhotoMethod::stereo;
  PhotoHullOptions photo_hull;
  DepthMapOptions depth_maps;
  DepthFusionOptions depth_fusion;
  bool all_views = false;       // also carve with views the data set marks as bad silhouettes
  bool refine_cameras = false;  // silhouette coherence before carving (refineCameras)
  bool raw_contours =
      false;  // polygon contours as drawn, not cleared where the photo shows the backdrop
  modeling::OccupancyMeshOptions mesh;
  int threads = 0;  // 0: one per core
  // Called with each stage's name as it starts and the share of it done (0..1) where the stage
  // reports one (the visual hull); may be empty.
  std::function<void(const std::string& stage, double fraction)> progress;
};

// How one view's silhouette agrees with the model.
struct ViewAgreement {
  std::string image;  // file name of the view's photograph
  std::filesystem::path photograph;
  perception::Mask mask;   // the silhouette the carving used
  std::string silhouette;  // "mask", "contour", "threshold"
  std::size_t backdrop_cleared_px = 0;
  double mesh_iou = 0.0;  // of model.ply's projection with the silhouette
  double leaf_iou = 0.0;  // of the model's leaves' projection
  double uncovered_band_px = 0.0;
  std::optional<ViewCorrection> correction;  // with refine_cameras
};

struct CarvedModel {
  std::size_t views_used = 0;
  std::size_t views_total = 0;
  modeling::AlignedBox volume;
  bool volume_from_views = true;
  LeafLattice lattice;
  VisualHullStats hull;
  std::size_t unseen_leaves = 0;           // of the hull: seen by no view, kept
  std::optional<PhotoHullStats> photo;     // colour variance
  std::optional<DepthFusionStats> stereo;  // depth maps fused
  // The model's leaves: the photo-consistent model when carved, else the visual hull.
  modeling::VoxelGrid occupancy{1, 1, 1, 1.0, Eigen::Vector3d::Zero()};
  std::vector<LeafColour> colours;
  // Per leaf of the lattice: free, occupied (seen on the surface by two views) or unknown
  // (model.bt).
  LeafStates leaf_states;
  modeling::Mesh mesh;  // B-Rep of the occupancy, data set frame, m
  // Per triangle of `mesh`: seen by at least two views (observedFaces); the others were never
  // measured.
  std::vector<bool> observed_faces;
  modeling::OccupancyMeshReport mesh_report;
  std::vector<CrossSection> sections;
  std::vector<ViewAgreement> views;
  double min_mesh_iou = 1.0;
  // Seconds per stage, in the order they ran.
  std::vector<std::pair<std::string, double>> timings;
  // What a user should know and the carving went on regardless (cameras that disagree with the
  // others, leaves no view sees).
  std::vector<std::string> warnings;

  std::size_t occupiedLeaves() const;
  double volumeM3() const;
};

// Silhouettes, working volume, optional camera refinement, visual hull, optional photo hull,
// surface colours, mesh, cross-sections and each view's agreement with the model. Throws
// CarvingError, its message starting with the data set's folder, when the views cannot be carved
// (no working volume, cameras that disagree, an empty hull or photo hull); DatasetError /
// SilhouetteError for unreadable views.
CarvedModel carveModel(const perception::MultiViewDataset& dataset,
                       const CarveModelOptions& options = {});

// model.bt (OctoMap binary occupancy), model.ot (colour octree) and model.ply, each written
// atomically into `folder`.
void writeCarvedModelFiles(const CarvedModel& model, const std::filesystem::path& folder);

}  // namespace srps::carving
