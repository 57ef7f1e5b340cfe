#include "perception/camera.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>

namespace srps::perception {

namespace {

// Middlebury's published rotations are orthonormal only to |RᵀR − I| ≈ 2e-6 (all 64 dino views),
// so 1e-6 would refuse real calibrations; 1e-5 still catches a mistyped digit. Accepted rotations
// are snapped to the nearest exact rotation so that the stored pose is a true isometry.
constexpr double kRotationTolerance = 1e-5;
constexpr double kSkewTolerance = 1e-9;

template <typename Derived>
std::string formatMatrix(const Eigen::MatrixBase<Derived>& m) {
  std::ostringstream s;
  s << std::setprecision(17) << '[';
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    if (r) s << "; ";
    for (Eigen::Index c = 0; c < m.cols(); ++c) s << (c ? " " : "") << m(r, c);
  }
  s << ']';
  return s.str();
}

std::string formatNumber(double value) {
  std::ostringstream s;
  s << std::setprecision(17) << value;
  return s.str();
}

[[noreturn]] void fail(const std::string& message) { throw CameraError(message); }

std::optional<Eigen::Vector3d> toCameraFrame(const Eigen::Isometry3d& camera_T_world,
                                             const Eigen::Vector3d& world_point) {
  const Eigen::Vector3d p = camera_T_world * world_point;
  if (!p.allFinite() || !(p.z() > 0)) return std::nullopt;
  return p;
}

}  // namespace

Eigen::Isometry3d Camera::cameraTWorld() const { return world_T_camera.inverse(Eigen::Isometry); }

ProjectionMatrix Camera::projectionMatrix() const {
  const Eigen::Isometry3d camera_T_world = cameraTWorld();
  ProjectionMatrix Rt;
  Rt << camera_T_world.linear(), camera_T_world.translation();
  return K * Rt;
}

std::optional<Eigen::Vector2d> Camera::projectUndistorted(
    const Eigen::Vector3d& world_point) const {
  return CameraProjector(*this).projectUndistorted(world_point);
}

std::optional<Eigen::Vector2d> Camera::project(const Eigen::Vector3d& world_point) const {
  return CameraProjector(*this).project(world_point);
}

CameraProjector::CameraProjector(const Camera& camera)
    : camera_(&camera), camera_T_world_(camera.cameraTWorld()) {}

std::optional<Eigen::Vector2d> CameraProjector::projectUndistorted(
    const Eigen::Vector3d& world_point) const {
  const auto p = toCameraFrame(camera_T_world_, world_point);
  if (!p) return std::nullopt;
  const Eigen::Vector3d h = camera_->K * (*p / p->z());
  return Eigen::Vector2d(h.x(), h.y());
}

std::optional<Eigen::Vector2d> CameraProjector::project(const Eigen::Vector3d& world_point) const {
  const auto p = toCameraFrame(camera_T_world_, world_point);
  if (!p) return std::nullopt;
  const double x = p->x() / p->z();
  const double y = p->y() / p->z();
  const Distortion& d = camera_->distortion;
  const double k1 = d[0], k2 = d[1], p1 = d[2], p2 = d[3], k3 = d[4];
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
  const double yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
  const Eigen::Vector3d h = camera_->K * Eigen::Vector3d(xd, yd, 1);
  return Eigen::Vector2d(h.x(), h.y());
}

bool Camera::inImage(const Eigen::Vector2d& pixel) const {
  return pixel.x() >= -0.5 && pixel.x() < width - 0.5 && pixel.y() >= -0.5 &&
         pixel.y() < height - 0.5;
}

void validateCamera(const Camera& camera, const CameraCheck& check) {
  const Eigen::Matrix3d& K = camera.K;
  if (!K.allFinite()) fail("camera matrix K has a non-finite entry: K = " + formatMatrix(K));
  if (!camera.distortion.allFinite())
    fail("distortion has a non-finite entry: " + formatMatrix(camera.distortion.transpose()));
  if (!camera.world_T_camera.matrix().allFinite())
    fail("camera pose has a non-finite entry: world_T_camera = " +
         formatMatrix(camera.world_T_camera.matrix()));
  if (K(1, 0) != 0 || K(2, 0) != 0 || K(2, 1) != 0)
    fail("camera matrix K is not upper triangular: K = " + formatMatrix(K));
  if (std::abs(K(2, 2) - 1) > 1e-12)
    fail("camera matrix K has K(2,2) = " + formatNumber(K(2, 2)) + ", expected 1");
  if (!(K(0, 0) > 0) || !(K(1, 1) > 0))
    fail("camera matrix K has a non-positive focal length: fx = " + formatNumber(K(0, 0)) +
         ", fy = " + formatNumber(K(1, 1)));
  if (!check.allow_skew && std::abs(K(0, 1)) > kSkewTolerance * K(0, 0))
    fail("camera matrix K has skew K(0,1) = " + formatNumber(K(0, 1)) + " (fx = " +
         formatNumber(K(0, 0)) + "); this format expects K = [fx 0 cx; 0 fy cy; 0 0 1]");

  // world_T_camera's linear part is Rᵀ: orthogonality and determinant are the same tests.
  const Eigen::Matrix3d R = camera.world_T_camera.linear().transpose();
  const double orthogonality = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
  const double det = R.determinant();
  if (!(orthogonality <= kRotationTolerance) || !(std::abs(det - 1) <= kRotationTolerance))
    fail("R is not a rotation: |R^T R - I| = " + formatNumber(orthogonality) +
         ", det R = " + formatNumber(det) + ", R = " + formatMatrix(R));
  const auto bottom = camera.world_T_camera.matrix().row(3);
  if (bottom(0) != 0 || bottom(1) != 0 || bottom(2) != 0 || bottom(3) != 1)
    fail("camera pose is not rigid: bottom row of world_T_camera = " + formatMatrix(bottom));
  if (check.require_size ? (camera.width <= 0 || camera.height <= 0)
                         : (camera.width < 0 || camera.height < 0))
    fail("image size " + std::to_string(camera.width) + "x" + std::to_string(camera.height) +
         " is not positive");
}

Camera cameraFromKRt(const Eigen::Matrix3d& K, const Eigen::Matrix3d& R, const Eigen::Vector3d& t,
                     int width, int height, const CameraCheck& check) {
  Camera camera;
  camera.K = K;
  camera.width = width;
  camera.height = height;
  // Validate R before inverting the motion so that the message shows the R that was given.
  const double orthogonality = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
  const double det = R.determinant();
  if (!R.allFinite() || !t.allFinite())
    fail("R or t has a non-finite entry: R = " + formatMatrix(R) +
         ", t = " + formatMatrix(t.transpose()));
  if (!(orthogonality <= kRotationTolerance) || !(std::abs(det - 1) <= kRotationTolerance))
    fail("R is not a rotation: |R^T R - I| = " + formatNumber(orthogonality) +
         ", det R = " + formatNumber(det) + ", R = " + formatMatrix(R));
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Isometry3d camera_T_world = Eigen::Isometry3d::Identity();
  camera_T_world.linear() = svd.matrixU() * svd.matrixV().transpose();
  camera_T_world.translation() = t;
  camera.world_T_camera = camera_T_world.inverse(Eigen::Isometry);
  validateCamera(camera, check);
  return camera;
}

ProjectionDecomposition decomposeProjection(const ProjectionMatrix& P) {
  if (!P.allFinite()) fail("projection matrix has a non-finite entry: P = " + formatMatrix(P));
  Eigen::Matrix3d M = P.leftCols<3>();
  const double det = M.determinant();
  // A relative test: P is defined up to scale, so compare against the size of its entries.
  const double size = M.cwiseAbs().maxCoeff();
  if (!(std::abs(det) > 1e-12 * size * size * size))
    fail("projection matrix has a singular left 3x3 block (camera at infinity): P = " +
         formatMatrix(P));
  // Choose the overall sign so that det(M) > 0: with a positive-diagonal K, det R is then +1.
  const double sign = det > 0 ? 1.0 : -1.0;
  M *= sign;

  // RQ from QR: with J the row-reversal permutation, (J M)ᵀ = Q U gives M = (J Uᵀ J)(J Qᵀ), where
  // J Uᵀ J is upper triangular and J Qᵀ orthogonal.
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  J(0, 2) = J(1, 1) = J(2, 0) = 1;
  const Eigen::HouseholderQR<Eigen::Matrix3d> qr((J * M).transpose());
  const Eigen::Matrix3d Q = qr.householderQ();
  const Eigen::Matrix3d U = qr.matrixQR().triangularView<Eigen::Upper>();
  Eigen::Matrix3d K = J * U.transpose() * J;
  Eigen::Matrix3d R = J * Q.transpose();
  // Move the signs of K's diagonal into R (D² = I keeps the product).
  const Eigen::Vector3d d(K(0, 0) < 0 ? -1 : 1, K(1, 1) < 0 ? -1 : 1, K(2, 2) < 0 ? -1 : 1);
  K = K * d.asDiagonal();
  R = d.asDiagonal() * R;

  ProjectionDecomposition result;
  result.t = K.triangularView<Eigen::Upper>().solve(sign * P.col(3));
  result.scale = sign * K(2, 2);
  result.K = K / K(2, 2);
  result.K(1, 0) = result.K(2, 0) = result.K(2, 1) = 0;
  result.K(2, 2) = 1;
  result.R = R;
  return result;
}

Camera cameraFromProjection(const ProjectionMatrix& P, int width, int height) {
  const ProjectionDecomposition d = decomposeProjection(P);
  CameraCheck check;
  check.allow_skew = true;
  return cameraFromKRt(d.K, d.R, d.t, width, height, check);
}

}  // namespace srps::perception
