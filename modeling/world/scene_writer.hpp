#pragma once

#include "modeling/world/scene.hpp"

#include <filesystem>

namespace srps::modeling {

// Writes `scene` as a scene file that loadScene reads back to the same scene: metres and
// degrees at full precision, every object's and mesh obstacle's mesh as a PLY file beside it
// (`<stem>_<name>.ply`, the mesh in its own frame), the robot, hand and camera files by their
// paths relative to the file's folder. Each file is written atomically.
void saveScene(const Scene& scene, const std::filesystem::path& file);

}  // namespace srps::modeling
