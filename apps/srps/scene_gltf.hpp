#pragma once

#include "apps/srps/scene_drawing.hpp"

#include <string>
#include <vector>

namespace srps::app {

// A named group of meshes (the cell, a grasp, the robot at a key frame): one node of the file.
struct GltfGroup {
  std::string name;
  SceneDrawing drawing;
};

// The groups as one binary glTF 2.0 file (GLB): each mesh a node under its group's node, placed by
// its world_T_mesh, with a material of its colour (blended when it is not opaque); srps's world
// (z up, metres) turned into glTF's (y up, metres) at the root. Written with TinyGLTF, so that
// Blender and other glTF viewers open it.
std::string gltfBinary(const std::vector<GltfGroup>& groups);

}  // namespace srps::app
