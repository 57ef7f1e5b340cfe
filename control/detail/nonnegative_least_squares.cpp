#include "control/detail/nonnegative_least_squares.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <limits>
#include <vector>

namespace srps::control {
namespace {

// The least-squares solution on the free columns, zero elsewhere.
Eigen::VectorXd freeSolution(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                             const std::vector<bool>& free) {
  std::vector<Eigen::Index> columns;
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    if (free[static_cast<std::size_t>(j)]) columns.push_back(j);
  Eigen::MatrixXd sub(a.rows(), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t k = 0; k < columns.size(); ++k)
    sub.col(static_cast<Eigen::Index>(k)) = a.col(columns[k]);
  const Eigen::VectorXd z = sub.completeOrthogonalDecomposition().solve(b);
  Eigen::VectorXd full = Eigen::VectorXd::Zero(a.cols());
  for (std::size_t k = 0; k < columns.size(); ++k)
    full[columns[k]] = z[static_cast<Eigen::Index>(k)];
  return full;
}

}  // namespace

NonnegativeLeastSquares solveNonnegativeLeastSquares(const Eigen::MatrixXd& a,
                                                     const Eigen::VectorXd& b) {
  const Eigen::Index n = a.cols();
  NonnegativeLeastSquares result;
  result.x = Eigen::VectorXd::Zero(n);
  std::vector<bool> free(static_cast<std::size_t>(n), false);
  // Gradients below this (relative to the problem's scale) count as zero.
  const double tolerance =
      1e-12 * std::max({a.cwiseAbs().maxCoeff() * std::max(b.norm(), 1.0), 1e-300});
  const int max_steps = 3 * static_cast<int>(n) + 10;
  int steps = 0;
  for (; steps < max_steps; ++steps) {
    const Eigen::VectorXd gradient = a.transpose() * (b - a * result.x);
    Eigen::Index entering = -1;
    double best = tolerance;
    for (Eigen::Index j = 0; j < n; ++j)
      if (!free[static_cast<std::size_t>(j)] && gradient[j] > best)
        best = gradient[j], entering = j;
    if (entering < 0) break;  // Kuhn-Tucker conditions hold
    free[static_cast<std::size_t>(entering)] = true;
    // Inner loop: step towards the free set's least-squares solution, dropping variables that
    // reach zero on the way, until that solution is positive.
    while (true) {
      const Eigen::VectorXd z = freeSolution(a, b, free);
      double alpha = 1.0;
      Eigen::Index blocking = -1;
      for (Eigen::Index j = 0; j < n; ++j)
        if (free[static_cast<std::size_t>(j)] && z[j] <= 0.0) {
          const double reach = result.x[j] / (result.x[j] - z[j]);
          if (reach < alpha) alpha = reach, blocking = j;
        }
      if (blocking < 0) {
        result.x = z;
        break;
      }
      result.x += alpha * (z - result.x);
      for (Eigen::Index j = 0; j < n; ++j)
        if (free[static_cast<std::size_t>(j)] &&
            result.x[j] <= 1e-15 * std::max(1.0, result.x.cwiseAbs().maxCoeff())) {
          free[static_cast<std::size_t>(j)] = false;
          result.x[j] = 0.0;
        }
      // The entering variable's own step can be blocked at once (a degenerate step): then it
      // leaves again and the outer loop picks another.
      if (std::none_of(free.begin(), free.end(), [](bool f) { return f; })) break;
    }
  }
  result.x = result.x.cwiseMax(0.0);
  result.residual = (a * result.x - b).norm();
  result.converged = steps < max_steps;
  return result;
}

}  // namespace srps::control
