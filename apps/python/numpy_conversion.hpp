#pragma once

#include "modeling/geometry/mesh.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace srps::python {

namespace py = pybind11;

// Points as an (n, 3) float64 array, and back; `what` names the argument in the error that a
// wrongly shaped or non-finite array gets (ValueError).
py::array_t<double> pointArray(const std::vector<Eigen::Vector3d>& points);
std::vector<Eigen::Vector3d> pointsFrom(const py::array_t<double, py::array::forcecast>& array,
                                        const std::string& what);

// Triangles as an (m, 3) int32 array of vertex indices, and back.
py::array_t<int> triangleArray(const std::vector<Eigen::Vector3i>& triangles);
std::vector<Eigen::Vector3i> trianglesFrom(const py::array_t<int, py::array::forcecast>& array,
                                           const std::string& what);

// A rigid transform as a 4×4 float64 array, and back (ValueError unless rigid, as the library
// checks every pose it is given).
py::array_t<double> matrixArray(const Eigen::Isometry3d& pose);
Eigen::Isometry3d poseFrom(const py::array_t<double, py::array::forcecast>& array,
                           const std::string& what);

}  // namespace srps::python
