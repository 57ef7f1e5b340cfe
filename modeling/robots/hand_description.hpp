#pragma once

#include "modeling/robots/hand_model.hpp"
#include "modeling/robots/robot_description.hpp"

#include <filesystem>
#include <string>

namespace srps::modeling {

// Reads a hand from its YAML description (the format is documented in data/robots/hand.yaml):
// lengths in metres, angles in degrees, converted to radians here once. Unknown fields are
// errors. Throws RobotDescriptionError naming the file, the field and the line.
HandModel loadHandModel(const std::filesystem::path& path);
// The same for a description held in memory (the hand built into the srps program); `source`
// names it in messages.
HandModel parseHandModel(const std::string& text, const std::string& source);

}  // namespace srps::modeling
