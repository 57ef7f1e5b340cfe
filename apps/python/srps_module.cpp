// The srps Python module: meshes, grasp evaluation and planning, the PUMA 560's kinematics,
// carving of a data set and SRPS programs, with NumPy arrays in and out (docs/python.md).
#include "apps/python/python_bindings.hpp"

#include "modeling/geometry/mesh_io.hpp"
#include "perception/multiview_dataset.hpp"

PYBIND11_MODULE(srps, module) {
  module.doc() = "srps: images in, verified dextrous grasp and robot program out";
  module.attr("__version__") = SRPS_VERSION;
  // The library's errors of bad input are srps.Error (a ValueError); those a caller may want to
  // tell apart are its subclasses.
  pybind11::register_exception<srps::Error>(module, "Error", PyExc_ValueError);
  pybind11::register_exception<srps::modeling::MeshFileError>(module, "MeshFileError",
                                                              module.attr("Error"));
  pybind11::register_exception<srps::perception::DatasetError>(module, "DatasetError",
                                                               module.attr("Error"));
  srps::python::bindMeshes(module);
  srps::python::bindGraspEvaluation(module);
  srps::python::bindGraspPlanning(module);
  srps::python::bindRobot(module);
  srps::python::bindCarving(module);
  srps::python::bindPrograms(module);
}
