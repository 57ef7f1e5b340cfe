#pragma once

#include "modeling/robots/dh_chain.hpp"

#include <filesystem>
#include <stdexcept>

namespace srps::modeling {

// A robot description file that cannot be read or does not describe a valid chain. The message
// names the file and the field, and the line and column where there is one:
//   "data/robots/puma560.yaml: joints[2].a: expected a number, got 'abc' (line 31, column 8)".
class RobotDescriptionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads a serial chain from a YAML robot description (the format is documented in
// data/robots/puma560.yaml): standard DH parameters with lengths in metres and angles in
// degrees, joint limits in degrees, the base pose in the world and the tool on the flange.
// Angles are converted to radians here, once. Unknown fields are errors, so that a misspelt
// key is not silently ignored. Throws RobotDescriptionError.
DhChain loadDhChain(const std::filesystem::path& path);

}  // namespace srps::modeling
