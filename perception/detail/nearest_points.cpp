#include "perception/detail/nearest_points.hpp"

#include <flann/algorithms/dist.h>
#include <flann/algorithms/kdtree_single_index.h>
#include <flann/util/result_set.h>

#include <algorithm>
#include <cmath>

namespace srps::perception {

// At most 15 points to a leaf, as KdTreeFLANN builds it. Built in place: FLANN's copy of an
// index not yet built copies data it does not have.
struct NearestPoints::Tree {
  Tree(float* values, std::size_t rows, std::size_t dimensions)
      : index(flann::Matrix<float>(values, rows, dimensions), flann::KDTreeSingleIndexParams(15)) {
    index.buildIndex();
  }
  flann::KDTreeSingleIndex<flann::L2_Simple<float>> index;
};

NearestPoints::NearestPoints() = default;
NearestPoints::NearestPoints(NearestPoints&&) noexcept = default;
NearestPoints& NearestPoints::operator=(NearestPoints&&) noexcept = default;
NearestPoints::~NearestPoints() = default;

NearestPoints::NearestPoints(const std::vector<float>& values, std::size_t dimensions,
                             float epsilon)
    : epsilon_(epsilon) {
  if (dimensions == 0) return;
  const std::size_t count = values.size() / dimensions;
  for (std::size_t r = 0; r < count; ++r) {
    const auto row = values.begin() + static_cast<std::ptrdiff_t>(r * dimensions);
    if (!std::all_of(row, row + static_cast<std::ptrdiff_t>(dimensions),
                     [](float v) { return std::isfinite(v); }))
      continue;
    values_.insert(values_.end(), row, row + static_cast<std::ptrdiff_t>(dimensions));
    rows_.push_back(r);
  }
  if (rows_.empty()) return;
  tree_ = std::make_unique<Tree>(values_.data(), rows_.size(), dimensions);
}

int NearestPoints::nearest(const float* query, int k, int* indices, float* squared) const {
  if (!tree_ || k <= 0) return 0;
  flann::KNNSimpleResultSet<float> found(static_cast<std::size_t>(k));
  flann::SearchParams params(-1, epsilon_);
  tree_->index.findNeighbors(found, query, params);
  const std::size_t n = std::min(found.size(), static_cast<std::size_t>(k));
  std::vector<std::size_t> kept(n);
  found.copy(kept.data(), squared, n);
  for (std::size_t i = 0; i < n; ++i) indices[i] = static_cast<int>(rows_[kept[i]]);
  return static_cast<int>(n);
}

void NearestPoints::within(const float* query, float radius, std::vector<int>& indices,
                           std::vector<float>& squared) const {
  indices.clear();
  squared.clear();
  if (!tree_) return;
  flann::RadiusResultSet<float> found(radius * radius);  // FLANN's L2 is squared
  tree_->index.findNeighbors(found, query, flann::SearchParams(-1, epsilon_));
  std::vector<std::size_t> kept(found.size());
  squared.resize(found.size());
  if (!kept.empty()) found.copy(kept.data(), squared.data(), kept.size(), true);
  indices.reserve(kept.size());
  for (const std::size_t k : kept) indices.push_back(static_cast<int>(rows_[k]));
}

}  // namespace srps::perception
