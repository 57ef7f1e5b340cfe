#include "perception/detail/pose_consensus.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace srps::perception {
namespace {

Eigen::Isometry3d fit(const OrientedPoints& object, const OrientedPoints& input,
                      const std::vector<PointMatch>& matches,
                      const std::vector<std::size_t>& chosen) {
  Eigen::Matrix3Xd from(3, static_cast<Eigen::Index>(chosen.size())),
      to(3, static_cast<Eigen::Index>(chosen.size()));
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    from.col(static_cast<Eigen::Index>(k)) =
        object.points[static_cast<std::size_t>(matches[chosen[k]].object)];
    to.col(static_cast<Eigen::Index>(k)) =
        input.points[static_cast<std::size_t>(matches[chosen[k]].input)];
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.matrix() = Eigen::umeyama(from, to, false);
  return pose;
}

// The matches that agree with a pose, counted once per object point.
std::vector<std::size_t> agreeing(const OrientedPoints& object, const OrientedPoints& input,
                                  const std::vector<PointMatch>& matches,
                                  const Eigen::Isometry3d& pose, double distance,
                                  std::vector<std::uint32_t>& stamp, std::uint32_t& generation) {
  ++generation;
  std::vector<std::size_t> found;
  const double squared = distance * distance;
  for (std::size_t m = 0; m < matches.size(); ++m) {
    const auto o = static_cast<std::size_t>(matches[m].object);
    if (stamp[o] == generation) continue;
    if ((pose * object.points[o] - input.points[static_cast<std::size_t>(matches[m].input)])
            .squaredNorm() <= squared) {
      stamp[o] = generation;
      found.push_back(m);
    }
  }
  return found;
}

bool samePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, const Eigen::Vector3d& centre,
              double distance) {
  const double angle = Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
  return (a * centre - b * centre).norm() <= distance && angle <= 10.0 * std::numbers::pi / 180.0;
}

}  // namespace

std::vector<PoseHypothesis> consensusPoses(const OrientedPoints& object,
                                           const OrientedPoints& input,
                                           const std::vector<PointMatch>& matches,
                                           const PoseConsensusOptions& options) {
  std::vector<PoseHypothesis> kept;
  if (matches.size() < 3 || object.points.empty()) return kept;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : object.points) centre += p;
  centre /= static_cast<double>(object.points.size());

  std::mt19937 random(options.seed);
  std::uniform_int_distribution<std::size_t> pick(0, matches.size() - 1);
  std::vector<std::uint32_t> stamp(object.points.size(), 0);
  std::uint32_t generation = 0;
  std::vector<std::vector<std::size_t>> support;  // agreeing matches of each kept pose
  const auto consider = [&](const Eigen::Isometry3d& pose, std::vector<std::size_t> agree) {
    if (agree.size() < 3) return;
    for (std::size_t k = 0; k < kept.size(); ++k) {
      if (!samePose(kept[k].input_T_object, pose, centre, options.inlier_distance)) continue;
      if (agree.size() > kept[k].inliers) {
        kept[k] = {pose, agree.size()};
        support[k] = std::move(agree);
      }
      return;
    }
    if (kept.size() >= options.hypotheses && agree.size() <= kept.back().inliers) return;
    kept.push_back({pose, agree.size()});
    support.push_back(std::move(agree));
    // Best first; ties keep the earlier pose.
    for (std::size_t k = kept.size() - 1; k > 0 && kept[k].inliers > kept[k - 1].inliers; --k) {
      std::swap(kept[k], kept[k - 1]);
      std::swap(support[k], support[k - 1]);
    }
    if (kept.size() > options.hypotheses) {
      kept.pop_back();
      support.pop_back();
    }
  };

  // Two matches can both be right only if the object and the input agree on the pair's rigid
  // invariants: the distance between the points and the angles between the normals and the
  // edge (the point-pair feature of Drost et al. 2010).
  const auto compatible = [&](const PointMatch& a, const PointMatch& b) {
    const Eigen::Vector3d& oa = object.points[static_cast<std::size_t>(a.object)];
    const Eigen::Vector3d& ob = object.points[static_cast<std::size_t>(b.object)];
    const Eigen::Vector3d& ia = input.points[static_cast<std::size_t>(a.input)];
    const Eigen::Vector3d& ib = input.points[static_cast<std::size_t>(b.input)];
    const double on_object = (oa - ob).norm(), on_input = (ia - ib).norm();
    if (on_object < options.min_edge ||
        std::min(on_object, on_input) < options.edge_similarity * std::max(on_object, on_input))
      return false;
    const Eigen::Vector3d eo = (ob - oa) / on_object, ei = (ib - ia) / on_input;
    const Eigen::Vector3d& noa = object.normals[static_cast<std::size_t>(a.object)];
    const Eigen::Vector3d& nob = object.normals[static_cast<std::size_t>(b.object)];
    const Eigen::Vector3d& nia = input.normals[static_cast<std::size_t>(a.input)];
    const Eigen::Vector3d& nib = input.normals[static_cast<std::size_t>(b.input)];
    const double tolerance = 1.0 - options.normal_cos;
    return std::abs(noa.dot(nob) - nia.dot(nib)) <= tolerance &&
           std::abs(noa.dot(eo) - nia.dot(ei)) <= tolerance &&
           std::abs(nob.dot(eo) - nib.dot(ei)) <= tolerance;
  };
  // The second and third matches are drawn among those compatible with the ones before (up to
  // this many tries each): with a few per cent of right matches, three drawn blindly are all
  // right too rarely.
  constexpr int kTries = 100;
  // The draws stop early once the best pose's support makes it all but certain (99.9 %) that a
  // sample of three agreeing matches has been drawn: with a share w of agreeing matches, that
  // takes log(0.001) / log(1 - w³) blind draws, and the guided draws need fewer.
  int needed = options.iterations;
  for (int iteration = 0; iteration < needed; ++iteration) {
    std::vector<std::size_t> sample = {pick(random)};
    for (int tries = 0; sample.size() == 1 && tries < kTries; ++tries) {
      const std::size_t m = pick(random);
      if (compatible(matches[sample[0]], matches[m])) sample.push_back(m);
    }
    for (int tries = 0; sample.size() == 2 && tries < kTries; ++tries) {
      const std::size_t m = pick(random);
      if (compatible(matches[sample[0]], matches[m]) && compatible(matches[sample[1]], matches[m]))
        sample.push_back(m);
    }
    if (sample.size() < 3) continue;
    const Eigen::Isometry3d pose = fit(object, input, matches, sample);
    if (!pose.matrix().allFinite()) continue;
    bool normals_agree = true;
    for (const std::size_t m : sample)
      normals_agree = normals_agree &&
                      (pose.linear() * object.normals[static_cast<std::size_t>(matches[m].object)])
                              .dot(input.normals[static_cast<std::size_t>(matches[m].input)]) >=
                          options.normal_cos;
    if (!normals_agree) continue;
    consider(pose,
             agreeing(object, input, matches, pose, options.inlier_distance, stamp, generation));
    if (!kept.empty()) {
      const double share =
          static_cast<double>(kept.front().inliers) / static_cast<double>(matches.size());
      const double blind = std::log(0.001) / std::log1p(-std::min(0.999, share * share * share));
      // In double until it is known to fit: at a share of a few percent `blind` passes 2^31.
      if (blind < static_cast<double>(needed))
        needed = std::max(iteration + 1, static_cast<int>(std::ceil(blind)));
    }
  }
  // Each pose refitted to everything that agrees with it, kept when that does not lose support.
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const Eigen::Isometry3d refit = fit(object, input, matches, support[k]);
    if (!refit.matrix().allFinite()) continue;
    const std::size_t count =
        agreeing(object, input, matches, refit, options.inlier_distance, stamp, generation).size();
    if (count >= kept[k].inliers) kept[k] = {refit, count};
  }
  return kept;
}

namespace {

struct PrincipalFrame {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // columns, largest spread first
};

PrincipalFrame principalFrame(const std::vector<Eigen::Vector3d>& points) {
  PrincipalFrame frame;
  for (const Eigen::Vector3d& p : points) frame.centroid += p;
  frame.centroid /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points)
    covariance += (p - frame.centroid) * (p - frame.centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  // Eigen sorts the eigenvalues increasingly.
  for (int k = 0; k < 3; ++k) frame.axes.col(k) = solver.eigenvectors().col(2 - k);
  if (frame.axes.determinant() < 0) frame.axes.col(2) = -frame.axes.col(2);
  return frame;
}

}  // namespace

std::vector<PoseHypothesis> principalAxisPoses(const OrientedPoints& object,
                                               const OrientedPoints& input) {
  std::vector<PoseHypothesis> poses;
  if (object.points.size() < 3 || input.points.size() < 3) return poses;
  const PrincipalFrame from = principalFrame(object.points), to = principalFrame(input.points);
  for (const Eigen::Vector3d& signs : {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, -1, -1),
                                       Eigen::Vector3d(-1, 1, -1), Eigen::Vector3d(-1, -1, 1)}) {
    PoseHypothesis pose;
    pose.input_T_object.linear() = to.axes * signs.asDiagonal() * from.axes.transpose();
    pose.input_T_object.translation() = to.centroid - pose.input_T_object.linear() * from.centroid;
    poses.push_back(pose);
  }
  return poses;
}

}  // namespace srps::perception
