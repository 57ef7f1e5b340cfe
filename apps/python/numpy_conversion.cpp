#include "apps/python/numpy_conversion.hpp"

#include "modeling/robots/dh_chain.hpp"

#include <cmath>
#include <stdexcept>

namespace srps::python {
namespace {

void requireRows(const py::buffer_info& info, py::ssize_t columns, const std::string& what) {
  if (info.ndim != 2 || info.shape[1] != columns)
    throw py::value_error(what + " must be an (n, " + std::to_string(columns) + ") array");
}

}  // namespace

py::array_t<double> pointArray(const std::vector<Eigen::Vector3d>& points) {
  py::array_t<double> array({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto out = array.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < out.shape(0); ++i)
    for (py::ssize_t j = 0; j < 3; ++j) out(i, j) = points[static_cast<std::size_t>(i)][j];
  return array;
}

std::vector<Eigen::Vector3d> pointsFrom(const py::array_t<double, py::array::forcecast>& array,
                                        const std::string& what) {
  requireRows(array.request(), 3, what);
  const auto in = array.unchecked<2>();
  std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(in.shape(0)));
  for (py::ssize_t i = 0; i < in.shape(0); ++i) {
    for (py::ssize_t j = 0; j < 3; ++j) {
      if (!std::isfinite(in(i, j)))
        throw py::value_error(what + " row " + std::to_string(i) + " is not finite");
      points[static_cast<std::size_t>(i)][j] = in(i, j);
    }
  }
  return points;
}

py::array_t<int> triangleArray(const std::vector<Eigen::Vector3i>& triangles) {
  py::array_t<int> array({static_cast<py::ssize_t>(triangles.size()), py::ssize_t{3}});
  auto out = array.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < out.shape(0); ++i)
    for (py::ssize_t j = 0; j < 3; ++j) out(i, j) = triangles[static_cast<std::size_t>(i)][j];
  return array;
}

std::vector<Eigen::Vector3i> trianglesFrom(const py::array_t<int, py::array::forcecast>& array,
                                           const std::string& what) {
  requireRows(array.request(), 3, what);
  const auto in = array.unchecked<2>();
  std::vector<Eigen::Vector3i> triangles(static_cast<std::size_t>(in.shape(0)));
  for (py::ssize_t i = 0; i < in.shape(0); ++i)
    for (py::ssize_t j = 0; j < 3; ++j) triangles[static_cast<std::size_t>(i)][j] = in(i, j);
  return triangles;
}

py::array_t<double> matrixArray(const Eigen::Isometry3d& pose) {
  py::array_t<double> array({py::ssize_t{4}, py::ssize_t{4}});
  auto out = array.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < 4; ++i)
    for (py::ssize_t j = 0; j < 4; ++j) out(i, j) = pose.matrix()(i, j);
  return array;
}

Eigen::Isometry3d poseFrom(const py::array_t<double, py::array::forcecast>& array,
                           const std::string& what) {
  const py::buffer_info info = array.request();
  if (info.ndim != 2 || info.shape[0] != 4 || info.shape[1] != 4)
    throw py::value_error(what + " must be a 4×4 array");
  const auto in = array.unchecked<2>();
  Eigen::Matrix4d m;
  for (py::ssize_t i = 0; i < 4; ++i)
    for (py::ssize_t j = 0; j < 4; ++j) m(i, j) = in(i, j);
  if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-12)
    throw py::value_error(what + ": the last row of a rigid transform is (0, 0, 0, 1)");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.matrix() = m;
  modeling::requireRigidTransform(pose, what);
  return pose;
}

}  // namespace srps::python
