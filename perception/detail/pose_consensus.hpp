#pragma once

#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace srps::perception {

// A putative correspondence between an object point and an input point (from similar features).
struct PointMatch {
  int object = 0;
  int input = 0;
};

// Points with unit normals, object or input side.
struct OrientedPoints {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> normals;
};

struct PoseConsensusOptions {
  int iterations = 20000;
  double inlier_distance =
      0.0;                // a match whose object point lands this near its input point agrees, m
  double min_edge = 0.0;  // the three sampled object points lie at least this far apart, m
  double edge_similarity =
      0.9;  // each sampled edge keeps at least this share of its length in the input
  double normal_cos = 0.7071;  // sampled normals agree to within 45° once the object is turned;
                               // 1 - normal_cos is also the tolerance on the pairs' angle cosines
  std::size_t hypotheses = 5;  // distinct poses kept, best first
  std::uint32_t seed = 1;
};

struct PoseHypothesis {
  Eigen::Isometry3d input_T_object = Eigen::Isometry3d::Identity();
  std::size_t inliers = 0;  // object points with an agreeing match
};

// RANSAC over the matches (Fischler & Bolles 1981) with cheap rejections in the manner of Buch et
// al. (2013): three matches are drawn that agree pairwise on edge lengths and normal angles, and
// their normals must agree under the fitted pose (Umeyama 1991) before its agreeing matches are
// counted. The poses with
// the most agreeing object points are kept, each refitted to all its agreeing matches; two poses
// that place the object within `inlier_distance` and 10° of each other count once. Unlike PCL's
// SampleConsensusPrerejective, which keeps the one pose of least error among those past an inlier
// share, this keeps several by support, for a verification that looks at visibility to choose
// from. Deterministic for a given seed.
std::vector<PoseHypothesis> consensusPoses(const OrientedPoints& object,
                                           const OrientedPoints& input,
                                           const std::vector<PointMatch>& matches,
                                           const PoseConsensusOptions& options);

// The four poses that lay the object's principal axes (of its points' covariance) onto the
// input's, centroid onto centroid: one per choice of axis directions that keeps a rotation. For
// an input that is the object alone seen all round (a carved model), one of them is close to the
// truth whatever the surface looks like; flat faces, which give features nothing to tell apart,
// need it most. Inliers are left 0.
std::vector<PoseHypothesis> principalAxisPoses(const OrientedPoints& object,
                                               const OrientedPoints& input);

}  // namespace srps::perception
