#pragma once

#include "modeling/error.hpp"

#include "modeling/world/scene.hpp"

#include <Eigen/Geometry>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace srps::modeling {

// The known objects that recognition looks for and that a scene is built from: a folder of
// meshes (each named by its file stem) plus an optional index `library.yaml` that sets the
// meshes' units and each object's properties with the keys of a scene file's objects[] (mu, mass,
// centre_of_gravity, stiffness, damping, touchable, orientation_constraint; docs/recognition.md).

// A rotational symmetry of an object: turning it by 360°/order about `axis` through `point`
// (object frame) maps it onto itself; order 0 is a continuous symmetry (a cylinder).
struct ObjectSymmetry {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  int order = 0;
};

// A photograph of one flat face of the object, for 2-D recognition: the image spans `width`
// metres on the face; object_T_image places its top-left corner (x along the image's rows, y down
// its columns, z into the object) in the object frame.
struct ReferenceImage {
  std::filesystem::path file;
  double width = 0.0;
  Eigen::Isometry3d object_T_image = Eigen::Isometry3d::Identity();
};

struct LibraryObject {
  SceneObject object;  // mesh in metres in the object's own frame; world_T_object is identity
  std::optional<ObjectSymmetry> symmetry;
  std::optional<ReferenceImage> image;
  std::filesystem::path file;  // the mesh file
};

struct ObjectLibrary {
  std::filesystem::path folder;
  std::filesystem::path index;         // library.yaml, empty when the folder has none
  std::vector<LibraryObject> objects;  // index entries first, then the other meshes by name
};

// A library that cannot be used: the folder is missing or holds no mesh, a mesh cannot be read
// or has no area, two objects share a name, or the index is malformed. The message names the
// file and, for the index, the field and line.
class ObjectLibraryError : public Error {
 public:
  using Error::Error;
};

ObjectLibrary loadObjectLibrary(const std::filesystem::path& folder);

// The length of the unit "m", "cm" or "mm" in metres (library.yaml's units, srps recognize
// --units); nullopt for any other name.
std::optional<double> metresPerUnit(const std::string& unit);

}  // namespace srps::modeling
