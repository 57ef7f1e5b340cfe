#include "apps/python/numpy_conversion.hpp"
#include "apps/python/python_bindings.hpp"

#include "modeling/robots/puma560.hpp"
#include "modeling/robots/robot_description.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <string>

namespace srps::python {
namespace {

py::dict solutionDict(const modeling::IkSolution& solution) {
  py::dict out;
  out["q"] = solution.q;
  out["within_limits"] = solution.within_limits;
  out["shoulder"] =
      solution.configuration.shoulder == modeling::ShoulderConfig::Left ? "left" : "right";
  out["elbow"] = solution.configuration.elbow == modeling::ElbowConfig::Up ? "up" : "down";
  out["wrist"] = solution.configuration.wrist == modeling::WristConfig::NoFlip ? "no_flip" : "flip";
  out["singular"] = solution.singularity.any();
  return out;
}

}  // namespace

void bindRobot(py::module_& module) {
  py::class_<modeling::Puma560>(module, "Puma560",
                                "The PUMA 560's closed-form kinematics (flange poses in the base "
                                "frame, metres; joints in radians)")
      .def(py::init<>(), "The built-in PUMA 560 (Corke's standard DH parameters)")
      .def_static(
          "load",
          [](const std::filesystem::path& path) {
            return modeling::Puma560(modeling::loadRobotDescription(path).chain);
          },
          py::arg("path"), "A robot description YAML with the PUMA's structure")
      .def_property_readonly(
          "joint_limits",
          [](const modeling::Puma560& puma) {
            Eigen::Matrix<double, 6, 2> limits;
            for (std::size_t i = 0; i < 6; ++i)
              limits.row(static_cast<Eigen::Index>(i)) << puma.chain().joint(i).q_min,
                  puma.chain().joint(i).q_max;
            return limits;
          },
          "(6, 2) array of [q_min, q_max] per joint, rad")
      .def(
          "forward",
          [](const modeling::Puma560& puma, const modeling::PumaJoints& q) {
            return matrixArray(puma.base_T_flange(q));
          },
          py::arg("q"), "The flange pose (4×4) at joint values q (6,)")
      .def(
          "inverse",
          [](const modeling::Puma560& puma,
             const py::array_t<double, py::array::forcecast>& base_T_flange) {
            const modeling::IkResult result =
                puma.inverseKinematics(poseFrom(base_T_flange, "base_T_flange"));
            py::dict out;
            out["status"] = std::string(modeling::describe(result.status));
            py::list solutions;
            for (const auto& solution : result.solutions) solutions.append(solutionDict(solution));
            out["solutions"] = solutions;
            out["workspace_violation"] = result.workspace_violation;
            return out;
          },
          py::arg("base_T_flange"),
          "All eight arm solutions of a flange pose (left/right, up/down, flip), or the reason "
          "it is out of reach")
      .def(
          "nearest",
          [](const modeling::Puma560& puma,
             const py::array_t<double, py::array::forcecast>& base_T_flange,
             const modeling::PumaJoints& q_reference) {
            const modeling::NearestIkResult result =
                puma.nearestSolution(poseFrom(base_T_flange, "base_T_flange"), q_reference);
            py::dict out;
            out["status"] = std::string(modeling::describe(result.status));
            out["q"] = result.solution ? py::cast(result.solution->q) : py::none();
            out["weighted_distance"] = result.weighted_distance;
            return out;
          },
          py::arg("base_T_flange"), py::arg("q_reference"),
          "The within-limits solution nearest q_reference (wrist joints weigh a quarter)");
}

}  // namespace srps::python
