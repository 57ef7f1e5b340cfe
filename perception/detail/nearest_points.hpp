#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace srps::perception {

// The nearest of a fixed set of points of any dimension (3-D positions, 33-bin FPFH histograms),
// one query at a time, on FLANN's single k-d tree: the tree PCL's KdTreeFLANN builds, searched
// directly. KdTreeFLANN answers every query through FLANN's batch search, which opens an OpenMP
// parallel region per query; from the recognizer's own worker threads each region costs futex
// system calls (measured: 4.3 million in one run of the ten-object recognition benchmark, and
// half of its samples inside GOMP_parallel). Rows with a value that is not finite are left out,
// as KdTreeFLANN leaves them out; indices are those of the rows given.
class NearestPoints {
 public:
  NearestPoints();
  // `values` holds the points row by row, `dimensions` floats each. `epsilon` allows a
  // neighbour up to (1 + epsilon) times farther than the true one (FLANN's approximation).
  NearestPoints(const std::vector<float>& values, std::size_t dimensions, float epsilon = 0.0f);
  NearestPoints(NearestPoints&&) noexcept;
  NearestPoints& operator=(NearestPoints&&) noexcept;
  ~NearestPoints();

  // Up to `k` nearest rows to `query` (`dimensions` floats), nearest first: their indices and
  // squared distances, written to the first entries of `indices` and `squared` (k each). Returns
  // how many were found (fewer than k only when the set holds fewer).
  int nearest(const float* query, int k, int* indices, float* squared) const;

  // Every row within `radius` of `query`, nearest first, into `indices` and `squared` (resized).
  void within(const float* query, float radius, std::vector<int>& indices,
              std::vector<float>& squared) const;

  std::size_t size() const { return rows_.size(); }

 private:
  struct Tree;
  std::vector<float> values_;      // the finite rows, copied
  std::vector<std::size_t> rows_;  // the given row of each kept one
  std::unique_ptr<Tree> tree_;
  float epsilon_ = 0.0f;
};

}  // namespace srps::perception
