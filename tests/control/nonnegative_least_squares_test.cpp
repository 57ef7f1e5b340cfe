// Lawson-Hanson against the definition: the optimum over x ≥ 0 is the best of the unconstrained
// least-squares solutions on each support that come out non-negative (enumerated here), and it
// satisfies the Kuhn-Tucker conditions.
#include "control/detail/nonnegative_least_squares.hpp"

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include <limits>
#include <random>

namespace srps::control {
namespace {

double bruteForceResidual(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  const auto n = static_cast<int>(a.cols());
  double best = b.norm();  // x = 0
  for (int mask = 1; mask < (1 << n); ++mask) {
    std::vector<Eigen::Index> columns;
    for (int j = 0; j < n; ++j)
      if (mask & (1 << j)) columns.push_back(j);
    Eigen::MatrixXd sub(a.rows(), static_cast<Eigen::Index>(columns.size()));
    for (std::size_t k = 0; k < columns.size(); ++k)
      sub.col(static_cast<Eigen::Index>(k)) = a.col(columns[k]);
    const Eigen::VectorXd z = sub.completeOrthogonalDecomposition().solve(b);
    if (z.minCoeff() < 0.0) continue;
    best = std::min(best, (sub * z - b).norm());
  }
  return best;
}

TEST(NonnegativeLeastSquares, ClipsWhatTheIdentityCannotReach) {
  const NonnegativeLeastSquares s = solveNonnegativeLeastSquares(Eigen::MatrixXd::Identity(3, 3),
                                                                 Eigen::Vector3d(1.0, -2.0, 3.0));
  EXPECT_TRUE(s.converged);
  EXPECT_NEAR(s.x[0], 1.0, 1e-12);
  EXPECT_EQ(s.x[1], 0.0);
  EXPECT_NEAR(s.x[2], 3.0, 1e-12);
  EXPECT_NEAR(s.residual, 2.0, 1e-12);
}

TEST(NonnegativeLeastSquares, MatchesTheEnumeratedOptimumOnAThousandRandomProblems) {
  std::mt19937 rng(4);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 1000; ++trial) {
    const int rows = 2 + static_cast<int>(rng() % 6), columns = 1 + static_cast<int>(rng() % 7);
    Eigen::MatrixXd a(rows, columns);
    Eigen::VectorXd b(rows);
    for (int i = 0; i < rows; ++i) {
      b[i] = g(rng);
      for (int j = 0; j < columns; ++j) a(i, j) = g(rng);
    }
    const NonnegativeLeastSquares s = solveNonnegativeLeastSquares(a, b);
    ASSERT_TRUE(s.converged) << "trial " << trial;
    EXPECT_GE(s.x.minCoeff(), 0.0) << "trial " << trial;
    EXPECT_NEAR(s.residual, bruteForceResidual(a, b), 1e-9) << "trial " << trial;
    // Kuhn-Tucker: no zero variable could lower the residual, the free ones are stationary.
    const Eigen::VectorXd gradient = a.transpose() * (b - a * s.x);
    for (int j = 0; j < columns; ++j) {
      if (s.x[j] > 0.0) {
        EXPECT_NEAR(gradient[j], 0.0, 1e-9) << "trial " << trial;
      } else {
        EXPECT_LE(gradient[j], 1e-9) << "trial " << trial;
      }
    }
  }
}

TEST(NonnegativeLeastSquares, FindsAnExactNonnegativeSolutionWhenThereIsOne) {
  // Six wrench-like rows, forty columns, b a positive combination of them: residual 0.
  std::mt19937 rng(8);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::MatrixXd a(6, 40);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 40; ++j) a(i, j) = g(rng);
  Eigen::VectorXd weights(40);
  for (int j = 0; j < 40; ++j) weights[j] = u(rng);
  const NonnegativeLeastSquares s = solveNonnegativeLeastSquares(a, a * weights);
  EXPECT_TRUE(s.converged);
  EXPECT_LT(s.residual, 1e-9);
}

}  // namespace
}  // namespace srps::control
