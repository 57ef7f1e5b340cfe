#pragma once

#include <Eigen/Core>

namespace srps::control {

struct NonnegativeLeastSquares {
  Eigen::VectorXd x;       // ≥ 0, minimising |A x − b|
  double residual = 0.0;   // |A x − b|
  bool converged = false;  // false only when the iteration bound was reached
};

// min |A x − b| subject to x ≥ 0, by Lawson and Hanson's active-set method (Solving Least
// Squares Problems, 1974, ch. 23): variables leave the zero set one at a time, the one whose
// gradient promises most, and the unconstrained least-squares step on the free set is cut back
// where it would make a free variable negative. Finite: at most 3·columns outer steps here.
NonnegativeLeastSquares solveNonnegativeLeastSquares(const Eigen::MatrixXd& a,
                                                     const Eigen::VectorXd& b);

}  // namespace srps::control
