#include "apps/python/numpy_conversion.hpp"
#include "apps/python/python_bindings.hpp"

#include "modeling/geometry/mesh_io.hpp"
#include "modeling/geometry/mesh_measures.hpp"
#include "modeling/geometry/mesh_report.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <string>

namespace srps::python {
namespace {

// A mesh's triangles must index its vertices and its coordinates be ones srps holds: the
// library's algorithms assume it of every mesh.
modeling::Mesh meshFrom(const py::array_t<double, py::array::forcecast>& vertices,
                        const py::array_t<int, py::array::forcecast>& triangles) {
  modeling::Mesh mesh;
  mesh.vertices = pointsFrom(vertices, "vertices");
  mesh.triangles = trianglesFrom(triangles, "triangles");
  if (const std::string problem = modeling::meshDataProblem(mesh); !problem.empty())
    throw py::value_error(problem);
  return mesh;
}

py::dict reportDict(const modeling::MeshReport& report) {
  py::dict out;
  out["vertices"] = report.vertices;
  out["triangles"] = report.triangles;
  out["closed"] = report.closed;
  out["manifold"] = report.manifold;
  out["orientable"] = report.orientable;
  out["components"] = report.components;
  out["boundary_edges"] = report.boundary_edges;
  out["nonmanifold_edges"] = report.nonmanifold_edges;
  out["flipped_triangles"] = report.flipped_triangles;
  out["degenerate_triangles"] = report.degenerate_triangles;
  out["self_intersections"] = report.self_intersections;
  out["volume"] = report.volume ? py::object(py::float_(*report.volume)) : py::none();
  out["area"] = report.area;
  out["bounding_box"] = py::make_tuple(report.bbox.min, report.bbox.max);
  std::vector<Eigen::Vector3d> corners;
  for (const auto& corner : report.concave_corners) corners.push_back(corner.position);
  out["concave_corners"] = pointArray(corners);
  out["defects"] = report.defects;
  return out;
}

}  // namespace

void bindMeshes(py::module_& module) {
  py::class_<modeling::Mesh>(module, "Mesh", "A triangle mesh (metres): vertices and triangles")
      .def(py::init(&meshFrom), py::arg("vertices"), py::arg("triangles"),
           "From an (n, 3) float array of vertices and an (m, 3) int array of vertex indices")
      .def_property_readonly(
          "vertices", [](const modeling::Mesh& mesh) { return pointArray(mesh.vertices); },
          "(n, 3) float64 array (a copy)")
      .def_property_readonly(
          "triangles", [](const modeling::Mesh& mesh) { return triangleArray(mesh.triangles); },
          "(m, 3) int32 array of vertex indices (a copy)")
      .def_property_readonly("area", &modeling::surfaceArea, "surface area, m²")
      .def_property_readonly("volume", &modeling::signedVolume,
                             "signed enclosed volume, m³ (positive when wound outward)")
      .def_property_readonly(
          "bounding_box",
          [](const modeling::Mesh& mesh) {
            const modeling::AlignedBox box = modeling::boundingBox(mesh);
            return py::make_tuple(box.min, box.max);
          },
          "(min, max) corners")
      .def(
          "inspect",
          [](const modeling::Mesh& mesh) {
            modeling::Mesh oriented = mesh;
            return reportDict(modeling::inspectMesh(oriented));
          },
          "What `srps mesh-info` reports: closed, manifold, components, self-intersections, "
          "volume, concave corners and every defect")
      .def(
          "save",
          [](const modeling::Mesh& mesh, const std::filesystem::path& path) {
            modeling::saveMesh(mesh, path);
          },
          py::arg("path"), "Writes .ply or .obj (by the extension), atomically")
      .def("__repr__", [](const modeling::Mesh& mesh) {
        return "<srps.Mesh " + std::to_string(mesh.vertexCount()) + " vertices, " +
               std::to_string(mesh.triangleCount()) + " triangles>";
      });
  module.def("load_mesh", &modeling::loadMesh, py::arg("path"),
             "Reads OFF, PLY, OBJ or STL (by the extension); MeshFileError names what is wrong");
}

}  // namespace srps::python
