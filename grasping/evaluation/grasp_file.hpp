#pragma once

#include "modeling/error.hpp"

#include "grasping/evaluation/contact.hpp"

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace srps::grasping {

// A grasp file that cannot be used; the message names the file and the line:column or the
// field: "g.json: contacts[1].n: expected an array of 3 numbers".
class GraspFileError : public Error {
 public:
  using Error::Error;
};

// The grasp file of DESIGN.md: {"contacts": [{"p": [x,y,z], "n": [nx,ny,nz], "mu": 0.5}],
// "com": [x,y,z], "lambda": 10.0}, "lambda" and "star_centre" optional. Normals are normalised;
// a zero normal is kept as it is so that the evaluator reports the grasp as degenerate.
//
// A grasps file of the planner ({"grasps": [...]}, `srps plan`, `srps pipeline`) gives its grasp
// `index` (the best, 0, when not given); an index beyond the plan, an empty plan (with its
// reason) or an index into a single-grasp file is a GraspFileError.
Grasp readGraspFile(const std::filesystem::path& path,
                    std::optional<std::size_t> index = std::nullopt);
Grasp graspFromJson(const nlohmann::json& json, const std::string& source);
nlohmann::json graspToJson(const Grasp& grasp);

}  // namespace srps::grasping
