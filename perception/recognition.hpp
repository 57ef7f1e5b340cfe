#pragma once

#include "modeling/error.hpp"

#include "modeling/world/object_library.hpp"
#include "perception/point_cloud.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace srps::perception {

// 3-D recognition of known objects in a point cloud (docs/recognition.md): both sides are
// thinned on a voxel grid, described by FPFH features (Rusu et al. 2009), registered by PCL's
// consensus over feature matches (perception/detail/pose_consensus.hpp), refined by point-to-plane
// ICP and verified by how much of the object's surface that the input could show lies on the input.
struct RecognitionOptions {
  double leaf = 0.0;  // voxel edge, m; 0: 1/64 of the median object's diameter
  double inlier_distance =
      0.0;  // an object sample this near the input's surface is on it, m; 0: leaf / 3
  double min_score = 0.35;  // a best score below this is unknown (Detection::score)
  int iterations = 20000;   // consensus draws per object
  int hypotheses = 5;       // poses per object refined and verified; the best is kept
  std::uint32_t seed = 1;
  int threads = 0;  // objects registered at once; 0: one per core
};

struct Detection {
  std::string name;        // the library object, or "unknown" when no object scores min_score
  std::string best_match;  // the object that came closest (the same as name unless unknown)
  Eigen::Isometry3d input_T_object = Eigen::Isometry3d::Identity();  // object frame to input frame
  // What the decision rests on. For a scan (an input with a viewpoint): surface_share. For an
  // input seen all round, such as a carved visual hull, the geometric mean of surface_share and
  // input_share: a hull is a superset of its object, so the object must both lie on it and
  // account for it; a smaller object inside a larger hull does the first only.
  double score = 0.0;
  double surface_share =
      0.0;  // of the object's visible surface samples, those within inlier_distance of the input
  double input_share =
      0.0;           // of the input points in the clusters the object lies on, those it explains
  double rms = 0.0;  // of the inlier samples' distances to the input, m
  std::size_t visible_samples =
      0;  // object samples facing the viewpoint and not hidden by the object
  std::size_t inlier_samples = 0;
};

struct RecognitionResult {
  std::vector<Detection> detections;  // best first; one "unknown" entry when nothing was recognised
  std::vector<Detection> candidates;  // every object's best pose, detected or not, best first
  double leaf = 0.0;
  double inlier_distance = 0.0;
  std::size_t input_points = 0;  // after thinning
  double seconds = 0.0;
};

// A cloud or library recognition cannot work with (no points, a leaf that would make millions of
// voxels or none); the message says which and why.
class RecognitionError : public Error {
 public:
  using Error::Error;
};

// A library made ready for recognition at one leaf: each object's surface samples, features and
// ray caster. Preparing takes about as long as registering the objects to one input, so a
// program that recognises many inputs prepares once. Holds a reference to `library`, which
// must outlive it. Copies share the prepared data.
class PreparedLibrary {
 public:
  // leaf 0: defaultRecognitionLeaf(library). Throws RecognitionError for an empty library or an
  // object too large for the leaf.
  explicit PreparedLibrary(const modeling::ObjectLibrary& library, double leaf = 0.0,
                           std::uint32_t seed = 1, int threads = 0);
  double leaf() const;
  const modeling::ObjectLibrary& library() const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
  friend RecognitionResult recognizeObjects(const PointCloud&, const PreparedLibrary&,
                                            const RecognitionOptions&);
};

// Each library object registered to `input` on its own; an object is detected when its score
// reaches min_score, and of two detections that explain the same input points (more than half
// of the weaker one's) only the better stays. The input should be in metres, like the library.
// Deterministic for a given seed.
RecognitionResult recognizeObjects(const PointCloud& input, const modeling::ObjectLibrary& library,
                                   const RecognitionOptions& options = {});
// The same with a prepared library, whose leaf is used (options.leaf is not).
RecognitionResult recognizeObjects(const PointCloud& input, const PreparedLibrary& library,
                                   const RecognitionOptions& options = {});

// The leaf recognizeObjects uses when options.leaf is 0.
double defaultRecognitionLeaf(const modeling::ObjectLibrary& library);

}  // namespace srps::perception
