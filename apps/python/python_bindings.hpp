#pragma once

#include <pybind11/pybind11.h>

namespace srps::python {

// Each part of the srps Python module, added to it by the module's initialiser.
void bindMeshes(pybind11::module_& module);
void bindGraspEvaluation(pybind11::module_& module);
void bindGraspPlanning(pybind11::module_& module);
void bindRobot(pybind11::module_& module);
void bindCarving(pybind11::module_& module);
void bindPrograms(pybind11::module_& module);

}  // namespace srps::python
