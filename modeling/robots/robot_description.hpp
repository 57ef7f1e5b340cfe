#pragma once

#include "modeling/error.hpp"

#include "modeling/robots/dh_chain.hpp"

#include <filesystem>
#include <stdexcept>
#include <vector>

namespace srps::modeling {

// A robot description file that cannot be read or does not describe a valid chain. The message
// names the file and the field, and the line and column where there is one:
//   "data/robots/puma560.yaml: joints[2].a: expected a number, got 'abc' (line 31, column 8)".
class RobotDescriptionError : public Error {
 public:
  using Error::Error;
};

// Reads a serial chain from a YAML robot description (the format is documented in
// data/robots/puma560.yaml): standard DH parameters with lengths in metres and angles in
// degrees, joint limits in degrees, the base pose in the world and the tool on the flange.
// Angles are converted to radians here, once. Unknown fields are errors, so that a misspelt
// key is not silently ignored. Throws RobotDescriptionError.
DhChain loadDhChain(const std::filesystem::path& path);

// Capsule radius of an arm link when the description has no collision section (m).
inline constexpr double kDefaultLinkRadius = 0.05;

// The chain and the collision geometry of its links: link i (1-based, from frame i−1 to
// frame i) is covered by capsules of radius link_radii[i−1] around the segments of its DH
// offsets, d_i along z_{i−1} and then a_i along x_i.
struct RobotDescription {
  DhChain chain;
  std::vector<double> link_radii;  // one per joint, m, > 0
};

// loadDhChain and the optional `collision: {link_radii: [...]}` section (one radius in metres
// per joint; kDefaultLinkRadius for every link when absent). Throws RobotDescriptionError.
RobotDescription loadRobotDescription(const std::filesystem::path& path);

}  // namespace srps::modeling
