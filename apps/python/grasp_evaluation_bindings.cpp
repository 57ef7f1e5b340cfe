#include "apps/python/numpy_conversion.hpp"
#include "apps/python/python_bindings.hpp"

#include "grasping/evaluation/cone_refinement.hpp"
#include "grasping/evaluation/grasp_evaluator.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

namespace srps::python {
namespace {

// Contacts from arrays: positions and inward normals (the direction the finger pushes), (k, 3)
// each, μ one value for all or one per contact. Normals are made unit length.
grasping::Grasp graspFrom(const py::array_t<double, py::array::forcecast>& positions,
                          const py::array_t<double, py::array::forcecast>& normals,
                          const std::vector<double>& mu, const Eigen::Vector3d& centre_of_mass,
                          std::optional<double> torque_scale) {
  const std::vector<Eigen::Vector3d> p = pointsFrom(positions, "positions");
  const std::vector<Eigen::Vector3d> n = pointsFrom(normals, "normals");
  if (n.size() != p.size())
    throw py::value_error("positions has " + std::to_string(p.size()) + " rows but normals " +
                          std::to_string(n.size()));
  if (mu.size() != 1 && mu.size() != p.size())
    throw py::value_error("mu must be one value or one per contact (" + std::to_string(p.size()) +
                          "), got " + std::to_string(mu.size()));
  grasping::Grasp grasp;
  for (std::size_t i = 0; i < p.size(); ++i)
    grasp.contacts.push_back({p[i], n[i], mu.size() == 1 ? mu[0] : mu[i]});
  grasp.centre_of_mass = centre_of_mass;
  grasp.lambda = torque_scale;
  return grasping::normalizedGrasp(grasp);
}

std::vector<double> muFrom(const py::object& mu) {
  if (py::isinstance<py::float_>(mu) || py::isinstance<py::int_>(mu)) return {mu.cast<double>()};
  return mu.cast<std::vector<double>>();
}

grasping::WrenchSpaceKind spaceFrom(const std::string& space) {
  if (space == "l1") return grasping::WrenchSpaceKind::l1;
  if (space == "linf") return grasping::WrenchSpaceKind::linf;
  throw py::value_error("space must be 'l1' or 'linf', not '" + space + "'");
}

// The arguments every evaluation takes, documented once.
constexpr const char* kContactsDoc =
    "positions, normals: (k, 3) arrays, normals pointing into the object (the pushing "
    "direction); mu: one friction coefficient or one per contact; centre_of_mass: the torque "
    "reference point; torque_scale: λ of eq. (6), default 1 / max |p_i − c|.";

}  // namespace

void bindGraspEvaluation(py::module_& module) {
  module.def(
      "evaluate_grasp",
      [](const py::array_t<double, py::array::forcecast>& positions,
         const py::array_t<double, py::array::forcecast>& normals, const py::object& mu,
         const Eigen::Vector3d& centre_of_mass, std::optional<double> torque_scale, int edges,
         const std::string& space, bool hull_measures) {
        grasping::EvaluationOptions options;
        options.edges = edges;
        options.space = spaceFrom(space);
        options.hull_measures = hull_measures;
        if (edges < 3 || edges > 256) throw py::value_error("edges must be in [3, 256]");
        const grasping::GraspQuality q = grasping::evaluateGrasp(
            graspFrom(positions, normals, muFrom(mu), centre_of_mass, torque_scale), options);
        py::dict out;
        out["force_closure"] = q.force_closure;
        out["epsilon"] = q.epsilon;
        out["volume"] = q.volume;
        out["facets"] = q.facets;
        out["weakest_contacts"] = q.weakest_contacts;
        out["torque_scale"] = q.lambda;
        out["degenerate"] = q.degenerate;
        return out;
      },
      py::arg("positions"), py::arg("normals"), py::arg("mu") = 0.5,
      py::arg("centre_of_mass") = Eigen::Vector3d::Zero(), py::arg("torque_scale") = py::none(),
      py::arg("edges") = 8, py::arg("space") = "l1", py::arg("hull_measures") = true,
      (std::string("§5's quality of a grasp with `edges` primitive forces per friction cone in "
                   "the 'l1' or 'linf' wrench space: force closure, ε, and with hull_measures "
                   "the hull's volume and facet count. ") +
       kContactsDoc)
          .c_str());

  module.def(
      "exact_cone_epsilon",
      [](const py::array_t<double, py::array::forcecast>& positions,
         const py::array_t<double, py::array::forcecast>& normals, const py::object& mu,
         const Eigen::Vector3d& centre_of_mass, std::optional<double> torque_scale,
         const std::string& space, double tolerance) {
        if (!(tolerance > 0.0)) throw py::value_error("tolerance must be positive");
        const grasping::ExactConeResult r = grasping::exactConeEpsilon(
            graspFrom(positions, normals, muFrom(mu), centre_of_mass, torque_scale),
            spaceFrom(space), tolerance);
        py::dict out;
        out["status"] = std::string(grasping::statusName(r.status));
        out["force_closure"] = r.force_closure;
        out["lower"] = r.lower;
        out["upper"] = r.upper;
        out["epsilon"] = r.epsilon;
        out["primitives"] = r.primitives;
        out["iterations"] = r.iterations;
        out["torque_scale"] = r.lambda;
        out["reason"] = r.reason;
        return out;
      },
      py::arg("positions"), py::arg("normals"), py::arg("mu") = 0.5,
      py::arg("centre_of_mass") = Eigen::Vector3d::Zero(), py::arg("torque_scale") = py::none(),
      py::arg("space") = "l1", py::arg("tolerance") = 1e-6,
      (std::string("ε of the true circular friction cones, certified between `lower` and "
                   "`upper` to `tolerance`. ") +
       kContactsDoc)
          .c_str());

  module.def(
      "epsilon_bracket",
      [](const py::array_t<double, py::array::forcecast>& positions,
         const py::array_t<double, py::array::forcecast>& normals, const py::object& mu,
         const Eigen::Vector3d& centre_of_mass, std::optional<double> torque_scale, int edges,
         const std::string& space) {
        if (edges < 3 || edges > 256) throw py::value_error("edges must be in [3, 256]");
        const grasping::EpsilonBracket b = grasping::epsilonBracket(
            graspFrom(positions, normals, muFrom(mu), centre_of_mass, torque_scale), edges,
            spaceFrom(space));
        py::dict out;
        out["lower"] = b.lower;
        out["upper"] = b.upper;
        out["lower_force_closure"] = b.lower_force_closure;
        out["upper_force_closure"] = b.upper_force_closure;
        out["edges"] = b.edges;
        out["torque_scale"] = b.lambda;
        out["reason"] = b.reason;
        return out;
      },
      py::arg("positions"), py::arg("normals"), py::arg("mu") = 0.5,
      py::arg("centre_of_mass") = Eigen::Vector3d::Zero(), py::arg("torque_scale") = py::none(),
      py::arg("edges") = 8, py::arg("space") = "l1",
      (std::string("The certified interval of the true-cone ε at `edges` primitives per cone: "
                   "inscribed (lower) and circumscribed (upper) pyramids. ") +
       kContactsDoc)
          .c_str());
}

}  // namespace srps::python
