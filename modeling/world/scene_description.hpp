#pragma once

#include "modeling/world/scene.hpp"

#include <filesystem>
#include <string>

namespace srps::modeling {

// Reads a scene from YAML (the format is documented in docs/simulation.md and
// data/scenes/table_block.yaml): lengths in metres, angles in degrees, mesh and camera paths
// relative to the scene file. Unknown fields, missing required ones, bad values, duplicate
// names and unreadable meshes are RobotDescriptionError with the file, the field and the line.
Scene loadScene(const std::filesystem::path& path);
// The same for text held in memory; `source` names it, relative paths resolve against `base`.
Scene parseScene(const std::string& text, const std::string& source,
                 const std::filesystem::path& base);

}  // namespace srps::modeling
