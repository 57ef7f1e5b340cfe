#include "perception/recognition.hpp"

#include "modeling/parallel_jobs.hpp"

#include "perception/detail/nearest_points.hpp"
#include "perception/detail/pose_consensus.hpp"

#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/ray_caster.hpp"

#include <pcl/common/centroid.h>
#include <pcl/common/common.h>
#include <pcl/console/print.h>
#include <pcl/features/fpfh_omp.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>
#include <stdexcept>

namespace srps::perception {
namespace {

using Point = pcl::PointNormal;
using Cloud = pcl::PointCloud<Point>;
using Feature = pcl::FPFHSignature33;
using Features = pcl::PointCloud<Feature>;

// Neighbourhoods in leaves: normals over a few leaves are smooth but still local; FPFH needs the
// neighbours' normals' neighbours, so its radius is larger. 4 leaves rather than PCL's tutorial's
// 5: measured the same on the scans (every leaf 4.5-6.5 mm, seeds 1-2) and on the carved YCB study
// (type 100 %, ADD-S within 3 mm 96 %), in two thirds of the time.
constexpr double kNormalRadius = 2.5;
constexpr double kFeatureRadius = 4.0;
// PCL's voxel grid indexes its cells with 32-bit integers and, past that, returns the cloud
// unthinned with only a console warning; a leaf that small for the cloud is refused instead.
constexpr double kMaxVoxels = static_cast<double>(std::numeric_limits<std::int32_t>::max());
// Poses per object that ICP refines, best verified first.
constexpr std::size_t kRefinedHypotheses = 2;

Point toPoint(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  Point point;
  point.getVector3fMap() = p.cast<float>();
  point.getNormalVector3fMap() = n.cast<float>();
  point.curvature = 0.0f;
  return point;
}

Cloud::Ptr toCloud(const PointCloud& cloud) {
  Cloud::Ptr out(new Cloud);
  out->reserve(cloud.points.size());
  for (std::size_t i = 0; i < cloud.points.size(); ++i)
    out->push_back(toPoint(cloud.points[i],
                           cloud.normals.empty() ? Eigen::Vector3d::Zero() : cloud.normals[i]));
  return out;
}

void checkLeaf(const Cloud& cloud, double leaf, const std::string& what) {
  Eigen::Vector4f low, high;
  pcl::getMinMax3D(cloud, low, high);
  const Eigen::Vector3d cells = ((high - low).head<3>().cast<double>() / leaf).array() + 1.0;
  if (!(cells.prod() <= kMaxVoxels))
    throw RecognitionError(what + " spans " + std::to_string(cells.prod()) + " voxels of " +
                           std::to_string(leaf) +
                           " m, more than the grid's 2147483647: the leaf is too small for it (or "
                           "the units are wrong)");
}

// One point per occupied voxel at the voxel's centroid; averaged normals are made unit again.
Cloud::Ptr thin(const Cloud::Ptr& cloud, double leaf) {
  Cloud::Ptr out(new Cloud);
  pcl::VoxelGrid<Point> grid;
  grid.setLeafSize(static_cast<float>(leaf), static_cast<float>(leaf), static_cast<float>(leaf));
  grid.setInputCloud(cloud);
  grid.filter(*out);
  for (Point& p : out->points) {
    const Eigen::Vector3f n = p.getNormalVector3fMap();
    p.getNormalVector3fMap() =
        n.norm() > 1e-6f ? Eigen::Vector3f(n.normalized()) : Eigen::Vector3f::Zero();
  }
  return out;
}

// The positions of a cloud's points, for the nearest-point queries.
NearestPoints positionsOf(const Cloud& cloud) {
  std::vector<float> values;
  values.reserve(3 * cloud.size());
  for (const Point& p : cloud.points) values.insert(values.end(), {p.x, p.y, p.z});
  return NearestPoints(values, 3);
}

// The point of `tree` nearest to `p`: its index and squared distance, or nullopt for an empty
// tree.
std::optional<std::pair<int, float>> nearestTo(const NearestPoints& tree, const Point& p) {
  const float query[3] = {p.x, p.y, p.z};
  int index = 0;
  float squared = 0.0f;
  if (tree.nearest(query, 1, &index, &squared) < 1) return std::nullopt;
  return std::pair<int, float>{index, squared};
}

// PCL's search interface over NearestPoints, for PCL's normals, features, clustering and ICP to
// search with; its queries are const, so one serves several threads.
class NearestPointSearch : public pcl::search::KdTree<Point> {
 public:
  explicit NearestPointSearch(const Cloud::ConstPtr& cloud) { setInputCloud(cloud); }
  // With `indices`, among those points only (PCL's clustering passes every index, in order: the
  // same as none; PCL reads them back, so they are kept).
  void setInputCloud(const Cloud::ConstPtr& cloud,
                     const pcl::IndicesConstPtr& indices = pcl::IndicesConstPtr()) override {
    input_ = cloud;
    indices_ = indices;
    bool every_point = !indices || indices->size() == cloud->size();
    for (std::size_t k = 0; every_point && indices && k < indices->size(); ++k)
      every_point = (*indices)[k] == static_cast<pcl::index_t>(k);
    if (every_point) {
      points_ = positionsOf(*cloud);
      return;
    }
    Cloud subset;
    for (const pcl::index_t i : *indices) subset.push_back((*cloud)[static_cast<std::size_t>(i)]);
    points_ = positionsOf(subset);
  }
  int nearestKSearch(const Point& point, int k, pcl::Indices& indices,
                     std::vector<float>& squared) const override {
    indices.resize(static_cast<std::size_t>(std::max(k, 0)));
    squared.resize(indices.size());
    const float query[3] = {point.x, point.y, point.z};
    const int found = points_.nearest(query, k, indices.data(), squared.data());
    indices.resize(static_cast<std::size_t>(found));
    squared.resize(indices.size());
    toCloudIndices(indices);
    return found;
  }
  // Nearest first; at most `max_nn` of them unless it is 0.
  int radiusSearch(const Point& point, double radius, pcl::Indices& indices,
                   std::vector<float>& squared, unsigned int max_nn = 0) const override {
    const float query[3] = {point.x, point.y, point.z};
    points_.within(query, static_cast<float>(radius), indices, squared);
    if (max_nn > 0 && indices.size() > max_nn) {
      indices.resize(max_nn);
      squared.resize(max_nn);
    }
    toCloudIndices(indices);
    return static_cast<int>(indices.size());
  }
  // The searched points, for queries of srps's own: their indices are the cloud's when the
  // search is of every point.
  const NearestPoints& points() const { return points_; }

 private:
  // Positions in the searched subset to indices of the cloud.
  void toCloudIndices(pcl::Indices& found) const {
    if (indices_)
      for (pcl::index_t& i : found) i = (*indices_)[static_cast<std::size_t>(i)];
  }

  NearestPoints points_;
};

// Normals from the neighbourhood, turned towards the viewpoint (a scan) or away from the
// cloud's centroid (samples around a whole object).
void estimateNormals(Cloud& cloud, double leaf, const std::optional<Eigen::Vector3d>& viewpoint) {
  Cloud::Ptr input(new Cloud(cloud));
  pcl::NormalEstimationOMP<Point, Point> estimation;
  estimation.setSearchMethod(std::make_shared<NearestPointSearch>(input));
  estimation.setRadiusSearch(kNormalRadius * leaf);
  estimation.setInputCloud(input);
  Eigen::Vector4f centre;
  pcl::compute3DCentroid(*input, centre);
  if (viewpoint)
    estimation.setViewPoint(static_cast<float>(viewpoint->x()), static_cast<float>(viewpoint->y()),
                            static_cast<float>(viewpoint->z()));
  estimation.compute(cloud);
  for (Point& p : cloud.points) {
    Eigen::Vector3f n = p.getNormalVector3fMap();
    if (!n.allFinite()) {
      p.getNormalVector3fMap() = Eigen::Vector3f::Zero();
      continue;
    }
    if (!viewpoint && n.dot(p.getVector3fMap() - centre.head<3>()) < 0.0f)
      p.getNormalVector3fMap() = -n;
  }
}

// Points without a usable normal cannot be described: dropped.
Cloud::Ptr withNormals(const Cloud::Ptr& cloud) {
  Cloud::Ptr out(new Cloud);
  for (const Point& p : cloud->points)
    if (p.getNormalVector3fMap().norm() > 0.5f) out->push_back(p);
  return out;
}

Features::Ptr describe(const Cloud::Ptr& cloud, double leaf, unsigned threads) {
  Features::Ptr features(new Features);
  pcl::FPFHEstimationOMP<Point, Point, Feature> estimation;
  estimation.setSearchMethod(std::make_shared<NearestPointSearch>(cloud));
  estimation.setNumberOfThreads(threads);
  estimation.setRadiusSearch(kFeatureRadius * leaf);
  estimation.setInputCloud(cloud);
  estimation.setInputNormals(cloud);
  estimation.compute(*features);
  return features;
}

// An object's surface as the recognizer sees it: samples three to a leaf, one kept per voxel.
Cloud::Ptr surfaceCloud(const modeling::Mesh& mesh, double leaf, std::uint32_t seed,
                        const std::string& name) {
  Cloud::Ptr dense;
  try {
    dense = toCloud(cloudFromMesh(mesh, leaf / 3.0, seed));
  } catch (const std::invalid_argument& error) {
    throw RecognitionError(name + ": a leaf of " + std::to_string(leaf) +
                           " m is too small for it: " + error.what());
  }
  checkLeaf(*dense, leaf, name);
  return withNormals(thin(dense, leaf));
}

// The input on a grid of `leaf`, with its own normals averaged per voxel or, when it has none,
// normals estimated from the neighbourhood.
Cloud::Ptr inputCloud(const Cloud::Ptr& raw, double leaf, bool has_normals,
                      const std::optional<Eigen::Vector3d>& viewpoint) {
  Cloud::Ptr cloud = thin(raw, leaf);
  if (!has_normals) estimateNormals(*cloud, leaf, viewpoint);
  return withNormals(cloud);
}

struct PreparedObject {
  const modeling::LibraryObject* entry = nullptr;
  Cloud::Ptr cloud;  // thinned surface samples, object frame
  Features::Ptr features;
  std::shared_ptr<const modeling::RayCaster> caster;  // the object's mesh, for what hides what
};

struct PreparedInput {
  Cloud::Ptr cloud;
  OrientedPoints oriented;  // the same points for the consensus
  Features::Ptr features;
  NearestPoints feature_tree;                  // of the features' histograms
  std::shared_ptr<NearestPointSearch> search;  // of the points' positions
  std::optional<Eigen::Vector3d> viewpoint;
  std::vector<std::size_t> cluster_of;     // per point
  std::vector<std::size_t> cluster_sizes;  // points per cluster
};

struct Candidate {
  Detection detection;
  std::vector<char> explained;  // per thinned input point: within inlier_distance of the object
};

// Which object samples the input could show at this pose: all of them for a cloud around the
// object, else those facing the viewpoint that the object itself does not hide.
std::vector<int> visibleSamples(const PreparedObject& object,
                                const Eigen::Isometry3d& input_T_object,
                                const std::optional<Eigen::Vector3d>& viewpoint, double leaf) {
  std::vector<int> visible;
  const Cloud& samples = *object.cloud;
  if (!viewpoint) {
    visible.resize(samples.size());
    std::iota(visible.begin(), visible.end(), 0);
    return visible;
  }
  const Eigen::Vector3d eye = input_T_object.inverse() * *viewpoint;  // object frame
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Eigen::Vector3d p = samples[i].getVector3fMap().cast<double>();
    const Eigen::Vector3d n = samples[i].getNormalVector3fMap().cast<double>();
    const Eigen::Vector3d towards = eye - p;
    if (n.dot(towards) <= 0.0) continue;
    // Leave the surface by a fraction of a leaf so that the sample's own triangle is not hit.
    const Eigen::Vector3d start = p + 0.05 * leaf * n;
    if (object.caster->firstHit(start, eye - start, (eye - start).norm())) continue;
    visible.push_back(static_cast<int>(i));
  }
  return visible;
}

// Whether a placed object sample lies on an input point's surface: the point is within a leaf
// (the grid's spacing, so a neighbour always exists on a matched surface), the sample is within
// `surface_distance` of the point's tangent plane, and the two normals agree to within 45°.
// Clutter near a wrong pose passes the first test easily and the other two rarely.
std::optional<double> surfaceGap(const Point& sample, const Point& point, double leaf,
                                 double surface_distance) {
  const Eigen::Vector3d q = sample.getVector3fMap().cast<double>(),
                        s = point.getVector3fMap().cast<double>();
  const Eigen::Vector3d nq = sample.getNormalVector3fMap().cast<double>(),
                        ns = point.getNormalVector3fMap().cast<double>();
  if ((q - s).norm() > leaf || nq.dot(ns) < std::cos(std::numbers::pi / 4)) return std::nullopt;
  const double gap = std::abs(ns.dot(q - s));
  if (gap > surface_distance) return std::nullopt;
  return gap;
}

// The object's samples, points and normals, in the input frame.
Cloud::Ptr placedSamples(const PreparedObject& object, const Eigen::Isometry3d& input_T_object) {
  Cloud::Ptr placed(new Cloud);
  const Eigen::Matrix3f rotation = input_T_object.linear().cast<float>();
  for (const Point& sample : object.cloud->points) {
    Point q = sample;
    q.getVector3fMap() = (input_T_object * sample.getVector3fMap().cast<double>()).cast<float>();
    q.getNormalVector3fMap() = rotation * sample.getNormalVector3fMap();
    placed->push_back(q);
  }
  return placed;
}

// Scores a pose: the share of visible object samples on the input's surface and their RMS
// distance from it.
Candidate verify(const PreparedObject& object, const PreparedInput& input,
                 const Eigen::Isometry3d& input_T_object, double leaf, double surface_distance) {
  Candidate candidate;
  Detection& d = candidate.detection;
  d.name = d.best_match = object.entry->object.name;
  d.input_T_object = input_T_object;
  const std::vector<int> visible = visibleSamples(object, input_T_object, input.viewpoint, leaf);
  d.visible_samples = visible.size();
  double sum = 0.0;
  const Cloud::Ptr placed = placedSamples(object, input_T_object);
  for (const int i : visible) {
    const Point& q = (*placed)[static_cast<std::size_t>(i)];
    const auto nearest = nearestTo(input.search->points(), q);
    if (!nearest) continue;
    if (const auto gap = surfaceGap(q, (*input.cloud)[static_cast<std::size_t>(nearest->first)],
                                    leaf, surface_distance)) {
      ++d.inlier_samples;
      sum += *gap * *gap;
    }
  }
  d.surface_share =
      visible.empty() ? 0.0
                      : static_cast<double>(d.inlier_samples) / static_cast<double>(visible.size());
  d.score = d.surface_share;
  d.rms = d.inlier_samples == 0 ? 0.0 : std::sqrt(sum / static_cast<double>(d.inlier_samples));
  return candidate;
}

// Which input points lie on the placed object's surface, and their share of the clusters they
// belong to (a cluster counts when the object explains at least a twentieth of it). For an input
// seen all round this also completes the score (Detection::score).
void explainInput(Candidate& candidate, const PreparedObject& object, const PreparedInput& input,
                  double leaf, double surface_distance) {
  Cloud::Ptr placed = placedSamples(object, candidate.detection.input_T_object);
  const NearestPoints object_tree = positionsOf(*placed);
  candidate.explained.assign(input.cloud->size(), 0);
  std::vector<std::size_t> explained_in(input.cluster_sizes.size(), 0);
  for (std::size_t i = 0; i < input.cloud->size(); ++i) {
    const auto nearest = nearestTo(object_tree, (*input.cloud)[i]);
    if (nearest && surfaceGap((*placed)[static_cast<std::size_t>(nearest->first)],
                              (*input.cloud)[i], leaf, surface_distance)) {
      candidate.explained[i] = 1;
      ++explained_in[input.cluster_of[i]];
    }
  }
  std::size_t explained = 0, touched = 0;
  for (std::size_t c = 0; c < explained_in.size(); ++c)
    if (20 * explained_in[c] >= input.cluster_sizes[c]) {
      explained += explained_in[c];
      touched += input.cluster_sizes[c];
    }
  Detection& d = candidate.detection;
  d.input_share =
      touched == 0 ? 0.0 : static_cast<double>(explained) / static_cast<double>(touched);
  if (!input.viewpoint) d.score = std::sqrt(d.surface_share * d.input_share);
}

// Each input point's cluster: points closer than `tolerance` are in one (PCL's Euclidean
// clustering); the cloud's separate objects, when nothing joins them.
void clusterInput(PreparedInput& input, double tolerance) {
  pcl::EuclideanClusterExtraction<Point> extraction;
  extraction.setClusterTolerance(tolerance);
  extraction.setMinClusterSize(1);
  extraction.setMaxClusterSize(std::numeric_limits<int>::max());
  extraction.setSearchMethod(input.search);
  extraction.setInputCloud(input.cloud);
  std::vector<pcl::PointIndices> clusters;
  extraction.extract(clusters);
  input.cluster_of.assign(input.cloud->size(), 0);
  input.cluster_sizes.clear();
  for (const pcl::PointIndices& cluster : clusters) {
    for (const int i : cluster.indices)
      input.cluster_of[static_cast<std::size_t>(i)] = input.cluster_sizes.size();
    input.cluster_sizes.push_back(cluster.indices.size());
  }
}

Eigen::Isometry3d toIsometry(const Eigen::Matrix4f& matrix) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const Eigen::Matrix3d r = matrix.block<3, 3>(0, 0).cast<double>();
  // Re-orthonormalise: the float matrix is a rotation only to about 1e-7.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  pose.linear() = svd.matrixU() * svd.matrixV().transpose();
  pose.translation() = matrix.block<3, 1>(0, 3).cast<double>();
  return pose;
}

// Point-to-plane ICP of the object's samples that the input can show (the far side of a scanned
// object has no partner) onto `target`, reaching out `reaches` in turn.
Eigen::Isometry3d refine(const PreparedObject& object, const PreparedInput& input,
                         const Eigen::Isometry3d& guess, double leaf,
                         std::initializer_list<double> reaches) {
  const std::vector<int> visible = visibleSamples(object, guess, input.viewpoint, leaf);
  if (visible.size() < 10) return guess;
  // Every step of ICP searches the input once per source point; an even subset of at most this
  // many constrains the six degrees of freedom as well.
  constexpr std::size_t kMaxSource = 1500;
  const std::size_t stride = (visible.size() + kMaxSource - 1) / kMaxSource;
  Cloud::Ptr source(new Cloud);
  for (std::size_t k = 0; k < visible.size(); k += stride)
    source->push_back((*object.cloud)[static_cast<std::size_t>(visible[k])]);
  Eigen::Matrix4f pose = guess.matrix().cast<float>();
  for (const double reach : reaches) {
    pcl::IterativeClosestPointWithNormals<Point, Point> icp;
    icp.setInputSource(source);
    icp.setInputTarget(input.cloud);
    icp.setSearchMethodTarget(input.search, true);
    icp.setMaxCorrespondenceDistance(reach);
    icp.setMaximumIterations(15);
    icp.setTransformationEpsilon(1e-8);
    Cloud aligned;
    icp.align(aligned, pose);
    if (!icp.hasConverged() || !icp.getFinalTransformation().allFinite()) break;
    pose = icp.getFinalTransformation();
  }
  return toIsometry(pose);
}

// ICP for an input that encloses its object (a visual hull): the object must lie inside the
// input's surface and touch it, but need not fill it. Point-to-plane Gauss-Newton steps in which
// a sample outside the surface is pushed in, one within half a leaf inside it is drawn to it, and
// one deeper inside is left alone (the hull stands off the object there: a roof over a box, a
// bridged concavity), so that the hull's excess does not pull the object off its true place.
Eigen::Isometry3d refineInside(const PreparedObject& object, const PreparedInput& input,
                               const Eigen::Isometry3d& guess, double leaf) {
  constexpr std::size_t kMaxSamples = 1500;
  const std::size_t stride = (object.cloud->size() + kMaxSamples - 1) / kMaxSamples;
  Eigen::Isometry3d pose = guess;
  for (int iteration = 0; iteration < 30; ++iteration) {
    Eigen::Matrix<double, 6, 6> normal_matrix = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> gradient = Eigen::Matrix<double, 6, 1>::Zero();
    std::size_t used = 0;
    for (std::size_t k = 0; k < object.cloud->size(); k += stride) {
      const Point& sample = (*object.cloud)[k];
      const Eigen::Vector3d q = pose * sample.getVector3fMap().cast<double>();
      Point query;
      query.getVector3fMap() = q.cast<float>();
      const auto nearest = nearestTo(input.search->points(), query);
      if (!nearest || nearest->second > 4.0 * leaf * leaf) continue;
      const Point& wall = (*input.cloud)[static_cast<std::size_t>(nearest->first)];
      const Eigen::Vector3d n = wall.getNormalVector3fMap().cast<double>();
      if ((pose.linear() * sample.getNormalVector3fMap().cast<double>()).dot(n) < 0.5) continue;
      const double gap = n.dot(q - wall.getVector3fMap().cast<double>());
      if (gap < -0.5 * leaf) continue;
      Eigen::Matrix<double, 6, 1> row;
      row << q.cross(n), n;
      normal_matrix += row * row.transpose();
      gradient += row * gap;
      ++used;
    }
    if (used < 10) break;
    const Eigen::Matrix<double, 6, 1> step = normal_matrix.ldlt().solve(-gradient);
    if (!step.allFinite()) break;
    Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
    const double angle = step.head<3>().norm();
    if (angle > 0.0)
      delta.linear() = Eigen::AngleAxisd(angle, step.head<3>() / angle).toRotationMatrix();
    delta.translation() = step.tail<3>();
    pose = delta * pose;
    if (step.tail<3>().norm() < 1e-6 && angle < 1e-6) break;
  }
  return pose;
}

OrientedPoints orientedPoints(const Cloud& cloud) {
  OrientedPoints out;
  for (const Point& p : cloud.points) {
    out.points.push_back(p.getVector3fMap().cast<double>());
    out.normals.push_back(p.getNormalVector3fMap().cast<double>());
  }
  return out;
}

// Each object point matched to the input points of the `per_point` most similar features
// (FPFH histograms compared by Euclidean distance, as PCL's own registration does).
std::vector<PointMatch> featureMatches(const Features& object, const NearestPoints& input_features,
                                       int per_point) {
  std::vector<PointMatch> matches;
  std::vector<int> index(static_cast<std::size_t>(per_point));
  std::vector<float> squared(static_cast<std::size_t>(per_point));
  for (std::size_t i = 0; i < object.size(); ++i) {
    if (!std::isfinite(object[i].histogram[0])) continue;  // too few neighbours to describe
    const int found =
        input_features.nearest(object[i].histogram, per_point, index.data(), squared.data());
    for (int k = 0; k < found; ++k)
      matches.push_back({static_cast<int>(i), index[static_cast<std::size_t>(k)]});
  }
  return matches;
}

// An object's consensus and principal-axis poses, each verified as it stands, best first.
std::vector<Candidate> poseCandidates(const PreparedObject& object, const PreparedInput& input,
                                      const RecognitionOptions& options, double leaf,
                                      double inlier_distance, std::size_t object_index) {
  PoseConsensusOptions consensus;
  consensus.iterations = options.iterations;
  consensus.inlier_distance = 1.5 * leaf;
  consensus.min_edge = 2.0 * leaf;
  consensus.hypotheses = static_cast<std::size_t>(options.hypotheses);
  consensus.seed = options.seed + 104729u * static_cast<std::uint32_t>(object_index);
  const std::vector<PointMatch> matches = featureMatches(*object.features, input.feature_tree, 2);
  const OrientedPoints object_points = orientedPoints(*object.cloud);
  std::vector<PoseHypothesis> hypotheses =
      consensusPoses(object_points, input.oriented, matches, consensus);
  if (!input.viewpoint)
    for (const PoseHypothesis& pose : principalAxisPoses(object_points, input.oriented))
      hypotheses.push_back(pose);
  std::vector<Candidate> scored;
  for (const PoseHypothesis& hypothesis : hypotheses)
    scored.push_back(verify(object, input, hypothesis.input_T_object, leaf, inlier_distance));
  std::stable_sort(scored.begin(), scored.end(), [](const Candidate& a, const Candidate& b) {
    return a.detection.score > b.detection.score;
  });
  if (scored.empty()) {
    Candidate none;
    none.detection.name = none.detection.best_match = object.entry->object.name;
    scored.push_back(std::move(none));
  }
  return scored;
}

// The object's best pose: with `refined`, the best verified poses after ICP (kept only where ICP
// does not lower the score), else the best as it stands; then what it explains of the input.
Candidate bestPose(const PreparedObject& object, const PreparedInput& input,
                   std::vector<Candidate> scored, bool refined, double leaf,
                   double inlier_distance) {
  Candidate best = scored.front();
  for (std::size_t k = 0; refined && k < scored.size() && k < kRefinedHypotheses; ++k) {
    Eigen::Isometry3d pose =
        refine(object, input, scored[k].detection.input_T_object, leaf, {2.0 * leaf, leaf});
    if (!input.viewpoint) pose = refineInside(object, input, pose, leaf);
    Candidate candidate = verify(object, input, pose, leaf, inlier_distance);
    if (candidate.detection.score < scored[k].detection.score) candidate = std::move(scored[k]);
    if (candidate.detection.score > best.detection.score || k == 0) best = std::move(candidate);
  }
  explainInput(best, object, input, leaf, inlier_distance);
  return best;
}

double diameter(const modeling::Mesh& mesh) {
  const modeling::AlignedBox box = modeling::boundingBox(mesh);
  return (box.max - box.min).norm();
}

}  // namespace

struct PreparedLibrary::Impl {
  const modeling::ObjectLibrary* library = nullptr;
  double leaf = 0.0;
  std::vector<PreparedObject>
      objects;  // one per library object; an empty cloud: too small to tell apart
};

PreparedLibrary::PreparedLibrary(const modeling::ObjectLibrary& library, double leaf,
                                 std::uint32_t seed, int threads) {
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  if (library.objects.empty()) throw RecognitionError("the library holds no objects");
  if (leaf <= 0.0) leaf = defaultRecognitionLeaf(library);
  if (!(leaf > 0.0) || !std::isfinite(leaf))
    throw RecognitionError("the voxel leaf must be a positive length");
  auto impl = std::make_shared<Impl>();
  impl->library = &library;
  impl->leaf = leaf;
  impl->objects.resize(library.objects.size());
  forEachParallel(library.objects.size(), threadCount(threads), [&](std::size_t k) {
    const modeling::LibraryObject& entry = library.objects[k];
    PreparedObject& object = impl->objects[k];
    object.entry = &entry;
    object.cloud = surfaceCloud(entry.object.mesh, leaf, seed, entry.object.name);
    if (object.cloud->size() < 10) return;  // smaller than a few leaves: it cannot be told apart
    object.caster = std::make_shared<modeling::RayCaster>(entry.object.mesh);
    object.features = describe(object.cloud, leaf, 1);
  });
  impl_ = std::move(impl);
}

double PreparedLibrary::leaf() const { return impl_->leaf; }

const modeling::ObjectLibrary& PreparedLibrary::library() const { return *impl_->library; }

double defaultRecognitionLeaf(const modeling::ObjectLibrary& library) {
  std::vector<double> sizes;
  for (const modeling::LibraryObject& entry : library.objects)
    sizes.push_back(diameter(entry.object.mesh));
  if (sizes.empty()) return 0.0;
  std::nth_element(sizes.begin(), sizes.begin() + static_cast<std::ptrdiff_t>(sizes.size() / 2),
                   sizes.end());
  return sizes[sizes.size() / 2] / 64.0;
}

RecognitionResult recognizeObjects(const PointCloud& input, const modeling::ObjectLibrary& library,
                                   const RecognitionOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const PreparedLibrary prepared(library, options.leaf, options.seed, options.threads);
  RecognitionResult result = recognizeObjects(input, prepared, options);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

RecognitionResult recognizeObjects(const PointCloud& input, const PreparedLibrary& prepared_library,
                                   const RecognitionOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  if (input.points.empty()) throw RecognitionError("the input has no points");
  if (!input.normals.empty() && input.normals.size() != input.points.size())
    throw RecognitionError("the input has " + std::to_string(input.normals.size()) +
                           " normals for " + std::to_string(input.points.size()) + " points");
  if (!(options.min_score >= 0.0 && options.min_score <= 1.0))
    throw RecognitionError("the minimum score must lie in [0, 1]");
  if (options.iterations < 1 || options.iterations > 10'000'000)
    throw RecognitionError("the consensus iterations must lie in [1, 10000000]");
  const double leaf = prepared_library.leaf();
  // A scan lies on the object's surface to within its noise; a carved visual hull is a superset
  // whose surface stands up to about a leaf off the object even where the views touch it.
  const double inlier_distance = options.inlier_distance > 0.0
                                     ? options.inlier_distance
                                     : (input.viewpoint ? leaf / 3.0 : leaf);

  PreparedInput prepared;
  const Cloud::Ptr raw = toCloud(input);
  checkLeaf(*raw, leaf, "the input");
  prepared.viewpoint = input.viewpoint;
  prepared.cloud = inputCloud(raw, leaf, !input.normals.empty(), input.viewpoint);
  if (prepared.cloud->size() < 10)
    throw RecognitionError(
        "the input has " + std::to_string(prepared.cloud->size()) + " points on a " +
        std::to_string(leaf) +
        " m grid; recognition needs at least 10 (is the leaf or the unit right?)");
  const unsigned threads = threadCount(options.threads);
  prepared.features = describe(prepared.cloud, leaf, threads);
  prepared.search = std::make_shared<NearestPointSearch>(prepared.cloud);
  prepared.oriented = orientedPoints(*prepared.cloud);
  clusterInput(prepared, 2.0 * leaf);
  // Matching in the 33-dimensional feature space is the costliest search; a neighbour within
  // twice the true nearest distance serves as well (measured: the same detections and poses on
  // the surface-matching scans, half the matching time).
  std::vector<float> histograms;
  histograms.reserve(33 * prepared.features->size());
  for (const Feature& f : prepared.features->points)
    histograms.insert(histograms.end(), std::begin(f.histogram), std::end(f.histogram));
  prepared.feature_tree = NearestPoints(histograms, 33, 1.0f);

  // The objects are registered in parallel, one per thread (each with its own seed, so the
  // outcome does not depend on the order); the input is shared read-only. ICP, the costliest
  // step, refines only the objects that can matter: the three best before it and any within
  // 60 % of the best (the others would stay far below; their unrefined score is reported).
  const auto& objects = prepared_library.impl_->objects;
  std::vector<std::vector<Candidate>> poses(objects.size());
  forEachParallel(objects.size(), threads, [&](std::size_t k) {
    if (objects[k].features)
      poses[k] = poseCandidates(objects[k], prepared, options, leaf, inlier_distance, k);
  });
  std::vector<std::pair<double, std::size_t>> ranking;
  for (std::size_t k = 0; k < objects.size(); ++k)
    if (!poses[k].empty()) ranking.emplace_back(poses[k].front().detection.score, k);
  std::stable_sort(ranking.begin(), ranking.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<char> refined(objects.size(), 0);
  for (std::size_t r = 0; r < ranking.size(); ++r)
    refined[ranking[r].second] = r < 3 || ranking[r].first >= 0.6 * ranking.front().first;
  std::vector<std::optional<Candidate>> found(objects.size());
  forEachParallel(objects.size(), threads, [&](std::size_t k) {
    if (!poses[k].empty())
      found[k] =
          bestPose(objects[k], prepared, std::move(poses[k]), refined[k], leaf, inlier_distance);
  });
  std::vector<Candidate> candidates;
  for (std::optional<Candidate>& candidate : found)
    if (candidate) candidates.push_back(std::move(*candidate));
  std::stable_sort(
      candidates.begin(), candidates.end(),
      [](const Candidate& a, const Candidate& b) { return a.detection.score > b.detection.score; });

  RecognitionResult result;
  result.leaf = leaf;
  result.inlier_distance = inlier_distance;
  result.input_points = prepared.cloud->size();
  for (const Candidate& candidate : candidates) result.candidates.push_back(candidate.detection);
  std::vector<const Candidate*> accepted;
  for (const Candidate& candidate : candidates) {
    if (candidate.detection.score < options.min_score) break;
    const std::size_t own = static_cast<std::size_t>(
        std::count(candidate.explained.begin(), candidate.explained.end(), 1));
    bool duplicate = false;
    for (const Candidate* better : accepted) {
      std::size_t shared = 0;
      for (std::size_t i = 0; i < candidate.explained.size(); ++i)
        shared += candidate.explained[i] && better->explained[i];
      duplicate = duplicate || 2 * shared > own;
    }
    if (duplicate) continue;
    accepted.push_back(&candidate);
  }
  for (const Candidate* candidate : accepted) result.detections.push_back(candidate->detection);
  if (result.detections.empty()) {
    Detection unknown = candidates.empty() ? Detection{} : candidates.front().detection;
    if (candidates.empty()) unknown.best_match = "";
    unknown.name = "unknown";
    result.detections.push_back(unknown);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace srps::perception
