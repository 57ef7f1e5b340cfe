#include "apps/python/python_bindings.hpp"

#include "grasping/planning/grasp_plan_file.hpp"
#include "grasping/planning/scene_grasp_planning.hpp"
#include "modeling/robots/built_in_hand.hpp"
#include "modeling/robots/hand_description.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <optional>
#include <string>

namespace srps::python {

namespace py = pybind11;

void bindGraspPlanning(py::module_& module) {
  module.def(
      "plan_grasps",
      [](const modeling::Mesh& mesh, double mu, std::size_t count, std::uint64_t seed,
         std::optional<double> support_z, const std::optional<std::filesystem::path>& hand_file,
         const std::string& source) {
        const modeling::HandModel hand =
            hand_file ? modeling::loadHandModel(*hand_file) : modeling::builtInHand();
        grasping::GraspPlanningOptions options;
        options.mu = mu;
        options.count = count;
        options.seed = seed;
        options.support_z = support_z;
        grasping::MeshGraspPlan planned = [&] {
          // The planner runs for seconds: other Python threads may run meanwhile.
          py::gil_scoped_release release;
          return grasping::planGraspsOnWorldMesh(mesh, source, hand, options);
        }();
        grasping::GraspPlanSource about;
        about.mesh = source;
        about.mu = mu;
        about.seed = seed;
        about.support_z = planned.options.support_z;
        about.no_grasps_reason = planned.no_grasps_reason;
        const std::string text =
            grasping::graspPlanJson(planned.plan, hand, planned.centre_of_gravity, about).dump();
        return py::module_::import("json").attr("loads")(text);
      },
      py::arg("mesh"), py::arg("mu") = 0.5, py::arg("count") = 10, py::arg("seed") = 1,
      py::arg("support_z") = py::none(), py::arg("hand") = py::none(), py::arg("source") = "mesh",
      "Plans grasps of the three-fingered hand on a closed mesh in metres (world frame), on an "
      "optional table z = support_z, with the built-in hand or the hand YAML `hand`. Returns the "
      "grasps file of `srps plan` as a dict (docs/formats.md); the same seed gives the same "
      "grasps. `source` names the mesh in errors.");
}

}  // namespace srps::python
